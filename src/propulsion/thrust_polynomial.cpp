// Thrust-polynomial propulsion: docs/propulsion-forms.md sections 1.1 and 1.2, docs/model.md
// section 6.6.
#include "shipman/propulsion/thrust_polynomial.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "shipman/core/units.hpp"

namespace shipman {
namespace {

bool finite(double x) { return std::isfinite(x); }

/// x^k for a small k >= 0, by multiplication (std::pow costs as much as the rest of a solve).
double ipow(double x, int k) {
  double out = 1;
  for (int i = 0; i < k; ++i) out *= x;
  return out;
}

/// sum_i k[i] x^i by Horner.
double horner(const std::vector<double>& k, double x) {
  double s = 0;
  for (auto it = k.rbegin(); it != k.rend(); ++it) s = s * x + *it;
  return s;
}

/// A polynomial of `poly.kind` at (u, n). `length_power` is the power of L on the u^2
/// term (2 thrust, 3 torque); `scale` multiplies the AdvanceRatio form (N_p (1 - t) D^4
/// for thrust, D^5 for torque).
double evaluate(const PropellerPolynomial& poly, const ThrustPolynomialPropulsion& p, double u, double n,
                int length_power, double scale) {
  const double half_rho = 0.5 * p.water_density, L = p.length;
  if (poly.kind == PropellerPolynomialKind::SpeedRevolutions) {
    if (poly.coefficients.size() != 3) return 0;
    const double Lk = ipow(L, length_power);
    const auto& k = poly.coefficients;
    return half_rho * Lk * (k[0] * u * u + k[1] * L * u * n + k[2] * L * L * n * n);
  }
  if (!(n > 0) || poly.coefficients.empty()) return 0;
  const double J = (1 - p.wake_fraction) * u / (n * p.diameter);
  return scale * p.water_density * n * n * horner(poly.coefficients, J);
}

/// d/dn of evaluate() at (u, n), for Newton's method.
double slope_in_n(const PropellerPolynomial& poly, const ThrustPolynomialPropulsion& p, double u, double n,
                  int length_power, double scale) {
  const double L = p.length;
  if (poly.kind == PropellerPolynomialKind::SpeedRevolutions) {
    if (poly.coefficients.size() != 3) return 0;
    const auto& k = poly.coefficients;
    return 0.5 * p.water_density * ipow(L, length_power) * (k[1] * L * u + 2 * k[2] * L * L * n);
  }
  if (!(n > 0) || poly.coefficients.empty()) return 0;
  // d/dn [n^2 K(J)] with dJ/dn = -J/n: n (2 K(J) - J K'(J)).
  const double J = (1 - p.wake_fraction) * u / (n * p.diameter);
  double K = 0, dK = 0;  // Horner for the value and the derivative together
  const auto& k = poly.coefficients;
  for (auto it = k.rbegin(); it != k.rend(); ++it) {
    dK = dK * J + K;
    K = K * J + *it;
  }
  return scale * p.water_density * n * (2 * K - J * dK);
}

/// x^type, without pow for the common laws (TYPE = -1 constant power, 0 constant torque).
double power_of(double x, double type) {
  if (type == -1) return 1 / x;
  if (type == 0) return 1;
  return std::pow(x, type);
}

/// A root of g in [a, b], where g(a) and g(b) have opposite signs (neither zero), by
/// bisection with Illinois secant steps: the bracket halves at least every other step.
double illinois(const auto& g, double a, double b, double ga, double gb) {
  int side = 0;
  for (int i = 0; i < 200; ++i) {
    double m = (a * gb - b * ga) / (gb - ga);
    if (!(m > std::min(a, b) && m < std::max(a, b))) m = 0.5 * (a + b);
    const double gm = g(m);
    if (gm == 0 || !finite(gm)) return m;
    if ((gm > 0) == (gb > 0)) {
      b = m;
      gb = gm;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = m;
      ga = gm;
      if (side == +1) gb *= 0.5;
      side = +1;
    }
    if (std::abs(b - a) <= 1e-14 * std::max(std::abs(a), std::abs(b))) break;
  }
  return std::abs(ga) < std::abs(gb) ? a : b;
}

std::string kn(double speed) { return fmt::format("{:.4g} kn", speed / units::kKnot); }

const char* thrust_key(const ThrustPolynomialPropulsion& p) {
  return p.thrust.kind == PropellerPolynomialKind::SpeedRevolutions ? "propulsion.thrust" : "propulsion.thrust_kt";
}
const char* torque_key(const ThrustPolynomialPropulsion& p) {
  return p.torque && p.torque->kind == PropellerPolynomialKind::AdvanceRatio ? "propulsion.torque_kq"
                                                                              : "propulsion.torque";
}

bool needs_torque(const RevolutionsLaw& law) { return law.kind != RevolutionsLawKind::Constant; }
double exponent_of(const RevolutionsLaw& law) {
  return law.kind == RevolutionsLawKind::ConstantPower ? -1.0 : law.torque_exponent;
}

}  // namespace

double denny_mumford_wetted_surface(double length, double draft, double beam, double block_coefficient) {
  return length * (1.7 * draft + beam * block_coefficient);
}

double net_thrust(const ThrustPolynomialPropulsion& p, double u, double n) {
  const double D = p.diameter;
  return evaluate(p.thrust, p, u, n, 2, p.propellers * (1 - p.thrust_deduction) * D * D * D * D);
}

double resistance(const ThrustPolynomialPropulsion& p, double u) {
  const double froude = std::abs(u) / std::sqrt(kStandardGravity * p.length);
  return 0.5 * p.water_density * p.resistance.area * horner(p.resistance.coefficients, froude) * u * std::abs(u);
}

double propeller_torque(const ThrustPolynomialPropulsion& p, double u, double n) {
  if (!p.torque) return 0;
  const double D = p.diameter;
  return evaluate(*p.torque, p, u, n, 3, D * D * D * D * D);
}

double thrust_polynomial_x_prime(const ThrustPolynomialPropulsion& p, double u, double n, double V) {
  const double L = p.length;
  return (net_thrust(p, u, n) - resistance(p, u)) / (0.5 * p.water_density * L * L * V * V);
}

RevolutionsResult equilibrium_revolutions(const ThrustPolynomialPropulsion& p, double u0) {
  const double R0 = resistance(p, u0);
  auto g = [&](double n) { return net_thrust(p, u0, n) - R0; };
  // Log-spaced scan, 8 points per factor 2, for the first crossing from T < R to T >= R.
  const double step = std::exp2(0.125);
  double a = kMinRevolutions, ga = g(a);
  if (finite(ga) && ga >= 0)
    return {0, fmt::format("the net thrust at {} exceeds the resistance ({:.4g} N) already at n = {:g} rev/s: "
                           "no revolutions balance it (check the signs of the thrust coefficients)",
                           kn(u0), R0, kMinRevolutions)};
  double lowest = ga, highest = ga;
  for (double b = a * step; b <= kMaxRevolutions * (1 + 1e-12); b *= step) {
    const double gb = g(b);
    if (finite(gb)) {
      lowest = std::min(lowest, gb);
      highest = std::max(highest, gb);
    }
    if (finite(ga) && finite(gb) && ga < 0 && gb >= 0) {
      if (gb == 0) return {b, ""};
      return {illinois(g, a, b, ga, gb), ""};
    }
    a = b;
    ga = gb;
  }
  return {0, fmt::format("no revolutions from {:g} to {:g} rev/s give a net thrust equal to the resistance at {} "
                         "({:.4g} N): T - R stays between {:.4g} and {:.4g} N; give propulsion.revolutions, or check "
                         "the thrust and resistance coefficients",
                         kMinRevolutions, kMaxRevolutions, kn(u0), R0, lowest, highest)};
}

RevolutionsResult approach_revolutions(const ThrustPolynomialPropulsion& p, double u0) {
  if (p.approach_revolutions) {
    const double n0 = *p.approach_revolutions;
    if (n0 > 0 && finite(n0)) return {n0, ""};
    return {0, fmt::format("must be a positive finite number of revolutions, found {:g} rev/s", n0)};
  }
  return equilibrium_revolutions(p, u0);
}

RevolutionsResult revolutions_at_speed(const ThrustPolynomialPropulsion& p, const RevolutionsLaw& law, double u,
                                       double u0, double n0, double guess) {
  if (!(n0 > 0 && finite(n0))) return {0, fmt::format("the approach revolutions n0 = {:g} rev/s are not positive", n0)};
  if (law.kind == RevolutionsLawKind::Constant) return {n0, ""};
  if (!p.torque)
    return {0, fmt::format("revolutions_law = \"{}\" needs the torque form Q(u, n) (propulsion.torque)", name_of(law.kind))};
  const double type = exponent_of(law);
  if (!finite(type)) return {0, fmt::format("the torque exponent TYPE must be finite, found {:g}", type)};
  const double Q0 = propeller_torque(p, u0, n0);
  if (!(Q0 > 0 && finite(Q0)))
    return {0, fmt::format("the torque at the approach ({}, n0 = {:.6g} rev/s) must be positive, found {:.4g} N m",
                           kn(u0), n0, Q0)};
  // Residual in x = n / n0: Q(u, n0 x) / Q0 - x^TYPE.
  auto h = [&](double x) { return propeller_torque(p, u, n0 * x) / Q0 - power_of(x, type); };
  const double x0 = guess > 0 && finite(guess) ? guess / n0 : 1.0;
  // Newton from the guess while its steps stay within a factor 2 and converge (a few
  // steps from the previous n); otherwise the bracket below decides.
  {
    const double D5 = ipow(p.diameter, 5);
    double x = x0;
    for (int i = 0; i < 12; ++i) {
      const double hx = h(x);
      if (hx == 0) return {n0 * x, ""};
      const double dh = n0 * slope_in_n(*p.torque, p, u, n0 * x, 3, D5) / Q0 - type * power_of(x, type) / x;
      if (!(dh != 0 && finite(dh) && finite(hx))) break;
      const double next = x - hx / dh;
      if (!(next > 0.5 * x && next < 2 * x && n0 * next >= kMinRevolutions && n0 * next <= kMaxRevolutions)) break;
      if (std::abs(next - x) <= 1e-13 * next) return {n0 * next, ""};
      x = next;
    }
  }
  const double h0 = h(x0);
  if (h0 == 0) return {n0 * x0, ""};
  const double x_min = kMinRevolutions / n0, x_max = kMaxRevolutions / n0;
  // Widen [x0 / s, x0 s]; s starts small when a guess is given (the previous step's n).
  double s = guess > 0 ? 1.001 : 1.25;
  double lo = x0, hlo = h0, hi = x0, hhi = h0;
  for (int i = 0; i < 64; ++i) {
    const double down = std::max(x0 / s, x_min), up = std::min(x0 * s, x_max);
    const double hd = h(down), hu = h(up);
    // Nearest sign change on either side: [down, lo] below, [hi, up] above.
    if (finite(hd) && finite(hlo) && (hd > 0) != (hlo > 0)) {
      if (hd == 0) return {n0 * down, ""};
      return {n0 * illinois(h, down, lo, hd, hlo), ""};
    }
    if (finite(hu) && finite(hhi) && (hu > 0) != (hhi > 0)) {
      if (hu == 0) return {n0 * up, ""};
      return {n0 * illinois(h, hi, up, hhi, hu), ""};
    }
    lo = down;
    hlo = hd;
    hi = up;
    hhi = hu;
    if (down <= x_min && up >= x_max) break;
    s *= s;
  }
  return {0, fmt::format("no revolutions from {:g} to {:g} rev/s satisfy Q(u, n) / Q0 = (n / n0)^{:g} at u = {} "
                         "(n0 = {:.6g} rev/s, Q0 = {:.4g} N m)",
                         kMinRevolutions, kMaxRevolutions, type, kn(u), n0, Q0)};
}

std::vector<InputProblem> validate(const ThrustPolynomialPropulsion& p, const RevolutionsLaw& law, double u0) {
  std::vector<InputProblem> out;
  auto add = [&](std::string key, std::string message) { out.push_back({"", 0, std::move(key), std::move(message)}); };
  bool usable = true;  // the evaluations below make sense
  auto fail = [&](std::string key, std::string message) {
    add(std::move(key), std::move(message));
    usable = false;
  };
  const bool advance_ratio = p.thrust.kind == PropellerPolynomialKind::AdvanceRatio ||
                             (p.torque && p.torque->kind == PropellerPolynomialKind::AdvanceRatio);
  if (!(p.length > 0 && finite(p.length)))
    fail("particulars.length_between_perpendiculars", fmt::format("must be positive, found {:g} m", p.length));
  if (!(p.water_density > 0 && finite(p.water_density)))
    fail("particulars.water_density", fmt::format("must be positive, found {:g} kg/m^3", p.water_density));
  if (!(u0 > 0 && finite(u0))) fail("approach.speed", fmt::format("must be positive, found {:g} m/s", u0));
  if (advance_ratio) {
    if (!(p.diameter > 0 && finite(p.diameter)))
      fail("propeller.diameter", fmt::format("must be positive for a polynomial in J, found {:g} m", p.diameter));
    if (!(p.wake_fraction >= 0 && p.wake_fraction < 1))
      fail("propeller.wake_fraction", fmt::format("must be in [0, 1), found {:g}", p.wake_fraction));
    if (!(p.thrust_deduction >= 0 && p.thrust_deduction < 1))
      fail("propeller.thrust_deduction", fmt::format("must be in [0, 1), found {:g}", p.thrust_deduction));
    if (p.propellers < 1) fail("propeller.count", fmt::format("must be at least 1, found {}", p.propellers));
  }
  // A polynomial: its count, finite values, and a positive n^2 term (k0 for J: thrust
  // or torque of the propeller at rest, J = 0).
  auto polynomial = [&](const PropellerPolynomial& poly, const std::string& key, const char* what) {
    const auto& k = poly.coefficients;
    if (poly.kind == PropellerPolynomialKind::SpeedRevolutions && k.size() != 3) {
      add(key, fmt::format("expected 3 coefficients (of u^2, u n, n^2), found {}", k.size()));
      return false;
    }
    if (poly.kind == PropellerPolynomialKind::AdvanceRatio && k.empty()) {
      add(key, "expected at least 1 coefficient (k0, k1 J, k2 J^2, ...), found none");
      return false;
    }
    for (std::size_t i = 0; i < k.size(); ++i)
      if (!finite(k[i])) {
        add(fmt::format("{}[{}]", key, i), fmt::format("expected a finite number, found {:g}", k[i]));
        return false;
      }
    const bool speed_revs = poly.kind == PropellerPolynomialKind::SpeedRevolutions;
    const double grows = speed_revs ? k[2] : k[0];
    if (!(grows > 0)) {
      add(fmt::format("{}[{}]", key, speed_revs ? 2 : 0),
          fmt::format("the {} must grow with the revolutions: the {} coefficient must be positive, found {:g}", what,
                      speed_revs ? "n^2" : "J^0", grows));
      return false;
    }
    return true;
  };
  usable = polynomial(p.thrust, thrust_key(p), "thrust") && usable;
  // The resistance law.
  const auto& cr = p.resistance.coefficients;
  if (!(p.resistance.area > 0 && finite(p.resistance.area)))
    fail("propulsion.resistance_area", fmt::format("must be positive, found {:g} m^2", p.resistance.area));
  if (cr.empty()) {
    add("propulsion.resistance_coefficient", "missing; expected CR, or its coefficients in the Froude number");
    usable = false;
  } else {
    bool all_finite = true;
    for (std::size_t i = 0; i < cr.size(); ++i)
      if (!finite(cr[i])) {
        add(cr.size() == 1 ? std::string("propulsion.resistance_coefficient")
                           : fmt::format("propulsion.resistance_coefficient[{}]", i),
            fmt::format("expected a finite number, found {:g}", cr[i]));
        all_finite = false;
        break;
      }
    if (all_finite && p.length > 0 && u0 > 0 && finite(u0)) {
      const double fn0 = u0 / std::sqrt(kStandardGravity * p.length);
      const double cr0 = horner(cr, fn0);
      if (!(cr0 > 0))
        fail("propulsion.resistance_coefficient",
            fmt::format("the resistance coefficient at the approach speed (Fn = {:.4g}) must be positive, found {:g}",
                        fn0, cr0));
    }
    usable = usable && all_finite;
  }
  // The approach revolutions.
  RevolutionsResult n0{0, "not computed"};
  if (p.approach_revolutions) {
    n0 = approach_revolutions(p, u0);
    if (!n0.ok()) add("propulsion.revolutions", n0.problem);
  } else if (usable) {
    n0 = equilibrium_revolutions(p, u0);
    if (!n0.ok()) add(thrust_key(p), n0.problem);
  }
  // The law.
  if (law.kind == RevolutionsLawKind::TorqueExponent && !finite(law.torque_exponent))
    fail("propulsion.torque_exponent", fmt::format("expected a finite TYPE, found {:g}", law.torque_exponent));
  if (needs_torque(law)) {
    if (!p.torque) {
      add("propulsion.torque", fmt::format("missing; revolutions_law = \"{}\" needs the torque form Q(u, n) of the "
                                           "propeller (or use revolutions_law = \"constant\")",
                                           name_of(law.kind)));
    } else if (polynomial(*p.torque, torque_key(p), "torque") && usable && n0.ok()) {
      const double Q0 = propeller_torque(p, u0, n0.n);
      if (!(Q0 > 0 && finite(Q0))) {
        add(torque_key(p), fmt::format("the torque at the approach ({}, n0 = {:.6g} rev/s) must be positive, found "
                                       "{:.4g} N m",
                                       kn(u0), n0.n, Q0));
      } else {
        // A maneuver only slows the ship: the law must give revolutions down to 0.2 u0.
        double guess = n0.n;
        for (int i = 12; i >= 2; --i) {
          const double u = 0.1 * i * u0;
          const RevolutionsResult n = revolutions_at_speed(p, law, u, u0, n0.n, guess);
          if (!n.ok()) {
            add(torque_key(p), n.problem + " (the law must hold from 0.2 u0 to 1.2 u0)");
            break;
          }
          guess = n.n;
        }
      }
    }
  }
  return out;
}

std::string approach_balance_warning(const ThrustPolynomialPropulsion& p, double u0) {
  if (!p.approach_revolutions) return "";
  const double n0 = *p.approach_revolutions;
  const double T = net_thrust(p, u0, n0), R = resistance(p, u0);
  if (!(R > 0) || !finite(T) || std::abs(T - R) <= 0.01 * R) return "";
  const RevolutionsResult balance = equilibrium_revolutions(p, u0);
  return fmt::format("the approach course is not an equilibrium: at {} and n0 = {:.6g} rev/s the net thrust is {:.4g} "
                     "N and the resistance {:.4g} N ({:+.1f} %), so the ship {} before the rudder is put over{}",
                     kn(u0), n0, T, R, 100 * (T - R) / R, T > R ? "speeds up" : "slows down",
                     balance.ok() ? fmt::format("; n0 = {:.6g} rev/s would balance it", balance.n) : std::string());
}

}  // namespace shipman
