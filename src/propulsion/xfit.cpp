// The X coefficients from resistance and propeller data (docs/model.md sections 6.1-6.4, the
// report's (20)-(23)).
#include "shipman/propulsion/xfit.hpp"

#include <Eigen/Dense>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <fmt/format.h>
#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>

#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"

namespace shipman {
namespace {

/// The root of a continuous g on [a, b] (an advance ratio J) by Boost.Math's bisection to
/// 1e-15 in J (about 5 ulps at J = 0.85), the midpoint of the last bracket; nothing when g
/// does not change sign there. An InputError (open_water.J, in `source_file`) when 200
/// halvings do not reach the tolerance (only a bracket far wider than a table's J can).
/// Bisection, not TOMS 748: the X fit's J0 as bisection gives it, bit for bit, keeps every
/// adaptive run as it was (one ulp of J0 moves their histories by more than 1e-9).
std::optional<double> root_in(const std::function<double(double)>& g, double a, double b,
                              const std::string& source_file) {
  const double ga = g(a), gb = g(b);
  if (ga == 0) return a;
  if (gb == 0) return b;
  if ((ga > 0) == (gb > 0)) return std::nullopt;
  auto close = [](double lo, double hi) { return hi - lo <= 1e-15; };
  std::uintmax_t evaluations = 203;  // Boost counts 3 before its first halving: 200 halvings
  const auto [lo, hi] = boost::math::tools::bisect(g, a, b, close, evaluations);
  if (close(lo, hi)) return 0.5 * (lo + hi);
  throw InputError({{source_file, 0, "open_water.J",
                     fmt::format("the bisection for an operating point between J = {:.4f} and {:.4f} did not reach "
                                 "1e-15 in 200 halvings (are the open-water curves finite there?)",
                                 a, b)}});
}

}  // namespace

XFitResult fit_x_coefficients(const PropulsionData& data, double length, double u0,
                              double diameter, Interpolation interpolation,
                              const std::string& source_file, int propellers) {
  const OpenWaterModel ow(data.open_water, interpolation);
  const double rho = data.water_density, D = diameter, w = data.wake_fraction,
               t = data.thrust_deduction;
  const std::size_t n = data.speeds.size();
  auto problem = [&](std::string key, std::string message) {
    return InputError({{source_file, 0, std::move(key), std::move(message)}});
  };

  // What to do when the table cannot give the fit, said the same way in every message.
  const std::string give_directly =
      "or remove [resistance], [open_water] and [power_plant] and give X0, XU, XUU and XUUU in "
      "[coefficients] (docs/ship-file.md section 4)";

  // Resistance at the approach speed: the EHP table read linearly (u0 is normally a
  // listed speed).
  if (u0 < data.speeds.front() * (1 - 1e-9) || u0 > data.speeds.back() * (1 + 1e-9))
    throw problem("resistance.speed",
                  fmt::format("the EHP table ({:.2f} to {:.2f} kn) must include the approach "
                              "speed, found {:.2f} kn; extend the table {} to {:.2f} kn, {}",
                              data.speeds.front() / units::kKnot, data.speeds.back() / units::kKnot,
                              u0 / units::kKnot, u0 > data.speeds.back() ? "up" : "down",
                              u0 / units::kKnot, give_directly));
  const TabulatedCurve ehp(data.speeds, data.effective_power, Interpolation::Linear);
  const double r0 = ehp(std::clamp(u0, data.speeds.front(), data.speeds.back())) / u0;

  XFitResult out;
  out.interpolation = interpolation;
  const double j_low = ow.kt.min_x() - data.max_extrapolation;
  const double j_high = ow.kt.max_x() + data.max_extrapolation;
  const std::string hint =
      data.max_extrapolation > 0
          ? fmt::format(" even with open_water.max_extrapolation = {}", data.max_extrapolation)
          : std::string("; extend the table, or allow reading beyond it with open_water.max_extrapolation");
  auto note_extrapolation = [&](double J, double speed) {
    if (J < ow.kt.min_x() || J > ow.kt.max_x())
      out.warnings.push_back(fmt::format(
          "open-water curves extrapolated to J = {:.4f} at {:.2f} kn (table J {} to {})", J,
          speed / units::kKnot, ow.kt.min_x(), ow.kt.max_x()));
  };
  const double screws = propellers;  // identical propellers share the thrust
  out.thrust0 = r0 / (1 - t) / screws;
  const double ua0 = u0 * (1 - w);
  // KT(J) rho n^2 D^4 = T0 with n = ua/(J D):  KT(J) rho ua^2 D^2 / J^2 - T0 = 0.
  auto thrust_gap = [&](double J) { return ow.kt(J) * rho * ua0 * ua0 * D * D / (J * J) - out.thrust0; };
  const auto J0 = root_in(thrust_gap, j_low, j_high, source_file);
  if (!J0)
    throw problem("open_water.J",
                  fmt::format("the open-water table (J {} to {}) does not reach the approach "
                              "operating point: thrust {:.0f} N is not met for any J{}; {}",
                              ow.kt.min_x(), ow.kt.max_x(), out.thrust0, hint, give_directly));
  out.J0 = *J0;
  note_extrapolation(out.J0, u0);
  out.n0 = ua0 / (out.J0 * D);
  out.torque0 = ow.kq(out.J0) * rho * out.n0 * out.n0 * std::pow(D, 5);

  // The operating point at one speed of the table, or why there is none.
  auto operating_row = [&](std::size_t i, std::string& why) -> std::optional<XFitRow> {
    XFitRow row;
    row.speed = data.speeds[i];
    row.effective_power = data.effective_power[i];
    row.resistance = row.effective_power / row.speed;
    const double ua = row.speed * (1 - w);
    double J;
    if (data.plant.constant_rpm) {
      J = ua / (out.n0 * D);
      if (J < j_low || J > j_high) {
        why = fmt::format("with constant rpm the advance ratio is J = {:.4f}, outside the open-water table (J {} to {})",
                          J, ow.kq.min_x(), ow.kq.max_x());
        return std::nullopt;
      }
    } else {
      // Q(n, u)/Q0 = (n/n0)^TYPE, in terms of J (n = ua/(J D)).
      const double type = data.plant.torque_exponent;
      auto torque_gap = [&](double j) {
        const double nn = ua / (j * D);
        return ow.kq(j) * rho * nn * nn * std::pow(D, 5) / out.torque0 - std::pow(nn / out.n0, type);
      };
      const auto root = root_in(torque_gap, j_low, j_high, source_file);
      if (!root) {
        why = fmt::format("the power-plant law (TYPE = {}) has no operating point inside the open-water table (J {} to {})",
                          type, ow.kq.min_x(), ow.kq.max_x());
        return std::nullopt;
      }
      J = *root;
    }
    row.advance_ratio = J;
    row.revolutions = ua / (J * D);
    row.thrust = ow.kt(J) * rho * row.revolutions * row.revolutions * std::pow(D, 4);
    row.torque = ow.kq(J) * rho * row.revolutions * row.revolutions * std::pow(D, 5);
    row.x_force = screws * row.thrust * (1 - t) - row.resistance;
    row.du = (row.speed - u0) / row.speed;
    row.x_prime = row.x_force / (0.5 * rho * length * length * row.speed * row.speed);
    return row;
  };

  // The speeds the fit needs (docs/model.md section 6.4): no maneuver goes faster than the
  // approach speed (every one starts there and only adds resistance), so the fit runs up
  // to u0, and to the first speed of the table at or above it, which keeps u0 inside the
  // fitted range. Faster rows are left out, unless the cubic needs them to have 4 speeds.
  // Rows without a propeller operating point are left out too: the fit cannot know X
  // there. Each row left out is named in a warning.
  constexpr std::size_t kNeeded = 4;  // X0, XU, XUU, XUUU
  std::size_t top = 0;
  while (top + 1 < n && data.speeds[top] < u0 * (1 - 1e-9)) ++top;
  std::vector<std::pair<double, std::string>> no_point;  // rows without an operating point, and why
  std::vector<double> faster;         // rows above the needed range, left out
  auto kn = [](double speed) { return fmt::format("{:.2f} kn", speed / units::kKnot); };
  for (std::size_t i = 0; i < n; ++i) {
    if (i > top && out.rows.size() >= kNeeded) {
      faster.push_back(data.speeds[i]);
      continue;
    }
    std::string why;
    if (auto row = operating_row(i, why)) {
      note_extrapolation(row->advance_ratio, row->speed);
      out.rows.push_back(*row);
    } else {
      no_point.emplace_back(data.speeds[i], why);
    }
  }
  // The rows without an operating point, grouped by reason: "at 7.00, 8.00 kn the ...".
  std::vector<std::string> groups;
  for (std::size_t i = 0; i < no_point.size();) {
    std::size_t k = i;
    std::string speeds;
    for (; k < no_point.size() && no_point[k].second == no_point[i].second; ++k)
      speeds += fmt::format("{}{:.2f}", k == i ? "" : ", ", no_point[k].first / units::kKnot);
    groups.push_back(fmt::format("at {} kn {}", speeds, no_point[i].second));
    i = k;
  }
  if (out.rows.size() < kNeeded) {
    std::string where;
    for (const auto& g : groups) where += (where.empty() ? "" : "; ") + g;
    throw problem("open_water.J",
                  fmt::format("the X fit needs at least {} speeds of the EHP table with a propeller operating "
                              "point, found {}: {}{}; {}",
                              kNeeded, out.rows.size(), where, hint, give_directly));
  }
  for (const auto& g : groups)
    out.warnings.push_back(fmt::format("resistance: EHP rows left out of the X fit: {}{}; the fit covers {} to {}", g,
                                       hint, kn(out.rows.front().speed), kn(out.rows.back().speed)));
  if (!faster.empty()) {
    std::string list;
    for (const double v : faster) list += (list.empty() ? "" : ", ") + kn(v);
    out.warnings.push_back(fmt::format(
        "resistance: the EHP rows at {} are left out of the X fit: the maneuvers do not go faster than the "
        "approach speed {}, and the fit covers {} to {}",
        list, kn(u0), kn(out.rows.front().speed), kn(out.rows.back().speed)));
  }
  const auto m = static_cast<Eigen::Index>(out.rows.size());
  Eigen::MatrixXd A(m, 4);
  Eigen::VectorXd b(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const XFitRow& row = out.rows[static_cast<std::size_t>(k)];
    A(k, 0) = 1;
    A(k, 1) = row.du;
    A(k, 2) = row.du * row.du;
    A(k, 3) = row.du * row.du * row.du;
    b(k) = row.x_prime;
  }
  const Eigen::Vector4d coef = A.colPivHouseholderQr().solve(b);
  out.X0 = coef(0);
  out.XU = coef(1);
  out.XUU = coef(2);
  out.XUUU = coef(3);
  for (auto& row : out.rows)
    row.x_prime_faired = out.X0 + row.du * (out.XU + row.du * (out.XUU + row.du * out.XUUU));
  return out;
}

}  // namespace shipman
