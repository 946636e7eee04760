#pragma once
/// Interpolation of tabulated open-water propeller curves KT(J), KQ(J) (docs/model.md section 6.5).

#include <string_view>
#include <vector>

#include "shipman/core/enum_names.hpp"
#include "shipman/propulsion/propulsion_data.hpp"

namespace shipman {

/// How a tabulated curve is read between its points. The 1965 report does not say which
/// it used; docs/propulsion.md compares them against the report's page 2.
enum class Interpolation {
  Linear,        ///< piecewise linear
  Lagrange3,     ///< parabola through the three nearest points
  Lagrange4,     ///< cubic through the four nearest points (two either side)
  NaturalSpline, ///< natural cubic spline through all points
  QuarticInJ2,   ///< least-squares quartic in J^2 over all points (smoothing; default)
};
/// The names of Interpolation in files, on the command line and in results.json (name_of, parse_name).
template <>
struct EnumNames<Interpolation> {
  static constexpr std::array<EnumName<Interpolation>, 5> table{{{Interpolation::QuarticInJ2, "quartic-in-J2"},
                                                                 {Interpolation::Linear, "linear"},
                                                                 {Interpolation::Lagrange3, "lagrange3"},
                                                                 {Interpolation::Lagrange4, "lagrange4"},
                                                                 {Interpolation::NaturalSpline, "natural-spline"}}};
};

/// name_of(m): the name in ship files and results.json ("quartic-in-J2").
inline std::string_view interpolation_name(Interpolation m) { return name_of(m); }

/// One tabulated curve y(x), x strictly increasing, read by `method`. Evaluation outside
/// [x.front(), x.back()] is not allowed (callers check `covers`).
class TabulatedCurve {
 public:
  TabulatedCurve(std::vector<double> x, std::vector<double> y, Interpolation method);
  double operator()(double x) const;
  bool covers(double x) const { return x >= x_.front() && x <= x_.back(); }
  double min_x() const { return x_.front(); }
  double max_x() const { return x_.back(); }

 private:
  std::vector<double> x_, y_, second_;  // second_: spline second derivatives
  std::vector<double> poly_;            // QuarticInJ2: coefficients of x^0, x^2, ... x^8
  Interpolation method_;
};

/// KT and KQ curves read by the same method.
struct OpenWaterModel {
  OpenWaterModel(const OpenWaterCurves& curves, Interpolation method);
  TabulatedCurve kt, kq;
};

}  // namespace shipman
