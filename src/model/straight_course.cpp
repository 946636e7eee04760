// The straight course and the linear derivatives (docs/model.md sections 7 and 8.3): the
// neutral rudder, the straight-course equilibrium, the derivatives by central differences.
#include "shipman/model/straight_course.hpp"

#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <utility>

namespace shipman {

double solve_neutral_rudder(const std::function<double(double)>& yaw_moment, double start) {
  // Newton's method as Boost.Math iterates it (newton_raphson_iterate: steps kept within
  // the bracket it narrows), the slope by central differences, within a quarter turn of
  // `start`, to 50 bits (a last step below 1.8e-15 relative), at most 50 steps.
  constexpr double kStep = 1e-7;  // [rad], of the central difference
  constexpr double kQuarterTurn = 1.5707963267948966;
  double last = start;
  auto moment_and_slope = [&](double d) {
    last = d;
    return std::pair{yaw_moment(d), (yaw_moment(d + kStep) - yaw_moment(d - kStep)) / (2 * kStep)};
  };
  std::uintmax_t steps = 50;
  try {
    return boost::math::tools::newton_raphson_iterate(moment_and_slope, start, start - kQuarterTurn,
                                                      start + kQuarterTurn, 50, steps);
  } catch (const boost::math::evaluation_error&) {
    return last;  // no sign change found within the quarter turn: the last iterate, as documented
  }
}

std::optional<std::pair<double, double>> solve_straight_equilibrium(
    const std::function<std::array<double, 3>(double, double)>& accelerations, double speed, double neutral) {
  double v = 0, d = neutral;
  auto residual = [&](double vv, double dd) {
    const auto a = accelerations(vv, dd);
    return std::array<double, 2>{a[1], a[2]};
  };
  for (int i = 0; i < 60; ++i) {
    const auto g = residual(v, d);
    const double hv = 1e-7 * speed, hd = 1e-7;
    const auto gv = residual(v + hv, d), gd = residual(v, d + hd);
    const double a11 = (gv[0] - g[0]) / hv, a12 = (gd[0] - g[0]) / hd;
    const double a21 = (gv[1] - g[1]) / hv, a22 = (gd[1] - g[1]) / hd;
    const double det = a11 * a22 - a12 * a21;
    if (det == 0 || !std::isfinite(det)) return std::nullopt;
    const double dv = (g[0] * a22 - a12 * g[1]) / det, ddelta = (a11 * g[1] - a21 * g[0]) / det;
    v -= dv;
    d -= ddelta;
    if (std::abs(dv) < 1e-14 * speed && std::abs(ddelta) < 1e-14) return std::pair{v, d};
  }
  const auto g = residual(v, d);
  if (std::abs(g[0]) < 1e-12 && std::abs(g[1]) < 1e-12) return std::pair{v, d};
  return std::nullopt;
}

void set_linear_derivatives(Coefficients& c, const std::function<Forces(double, double, double, double)>& forces,
                            double u0, double length) {
  using enum Coef;
  const double h = 1e-6, L = length;
  auto d = [&](auto state) {
    const Forces p = state(h), m = state(-h);
    return Forces{(p.X - m.X) / (2 * h), (p.Y - m.Y) / (2 * h), (p.N - m.N) / (2 * h)};
  };
  const Forces fu = d([&](double x) { return forces(u0 / (1 - x), 0, 0, 0); });
  const Forces fv = d([&](double x) { return forces(u0, x * u0, 0, 0); });
  const Forces fr = d([&](double x) { return forces(u0, 0, x * u0 / L, 0); });
  const Forces fd = d([&](double x) { return forces(u0, 0, 0, x); });
  c[XU] = fu.X;
  c[YV] = fv.Y;
  c[NV] = fv.N;
  c[YR] = fr.Y;
  c[NR] = fr.N;
  c[YD] = fd.Y;
  c[ND] = fd.N;
}

}  // namespace shipman
