// The ship down to zero speed (docs/stopping.md section 4), its propeller (section 2) and
// its shaft (section 3).
#include "shipman/stopping/stopping_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/root_finding.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/state.hpp"

namespace shipman {

namespace {
constexpr double kPi = std::numbers::pi;

/// Cross-flow drag of a uniform section drag along x in [-L/2, L/2] with local lateral
/// velocity s(x) = v + x r: Y = -k int |s| s dx, N = -k int x |s| s dx, k = 1/2 rho T C_D.
/// The integrand is a polynomial on each side of the zero of s, so two-point Gauss on
/// each piece is exact.
std::array<double, 2> cross_flow(double k, double half_length, double v, double r) {
  double cuts[3] = {-half_length, half_length, half_length};
  int pieces = 1;
  if (r != 0) {
    const double zero = -v / r;
    if (zero > -half_length && zero < half_length) {
      cuts[1] = zero;
      pieces = 2;
    }
  }
  const double g = 1.0 / std::sqrt(3.0);
  double y = 0, n = 0;
  for (int p = 0; p < pieces; ++p) {
    const double a = cuts[p], b = cuts[p + 1];
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (double xi : {-g, g}) {
      const double x = mid + half * xi;
      const double s = v + x * r;
      const double f = std::abs(s) * s * half;
      y += f;
      n += f * x;
    }
  }
  return {-k * y, -k * n};
}
}  // namespace

double self_propulsion_revolutions(const std::function<double(double)>& net_thrust, double resistance) {
  // A scan by factors of 1.5 for the first n with T(n) >= R, then TOMS 748 between it and
  // the n before (core/root_finding.hpp).
  auto excess = [&](double n) { return net_thrust(n) - resistance; };
  double lo = 0, hi = 1e-3, above = excess(hi);
  while (hi < 1e4 && !(above >= 0)) {
    lo = hi;
    hi *= 1.5;
    above = excess(hi);
  }
  if (hi >= 1e4) return 0;
  const double below = excess(lo);
  if (!(below < 0)) return 0;  // T(0) >= R already: no n > 0 balances R
  const auto root = bracketed_root(excess, lo, hi, below, above);
  return root ? root->mid() : 0;
}

StoppingModel::StoppingModel(const HullModel& hull, const StoppingData& data)
    : hull_(hull), data_(data), length_(hull.length()), u0_(hull.approach_speed()), rho_(data.water_density) {
  using enum Coef;
  const Coefficients c = hull.linear_derivatives();
  const double q3 = 0.5 * rho_ * std::pow(length_, 3);
  surge_mass_ = q3 * c[XUDOT];
  sway_mass_ = q3 * c[YVDOT];
  m_vv_ = q3 * c[YVDOT];
  m_vr_ = q3 * length_ * c[YRDOT];
  m_rv_ = q3 * length_ * c[NVDOT];
  m_rr_ = q3 * length_ * length_ * c[NRDOT];
  det_ = m_vv_ * m_rr_ - m_vr_ * m_rv_;
  const double q2 = 0.5 * rho_ * length_ * length_;
  y_v_ = q2 * c[YV];
  y_r_ = q2 * length_ * c[YR];
  y_d_ = q2 * c[YD];
  n_v_ = q2 * length_ * c[NV];
  n_r_ = q2 * length_ * length_ * c[NR];
  n_d_ = q2 * length_ * c[ND];
  if (data_.propeller.form == StoppingPropellerForm::FourQuadrant)
    four_quadrant_.emplace(data_.propeller.coefficients, data_.propeller.diameter);

  const auto& p = data_.propeller;
  const double r0 = resistance(u0_);
  const double n0 = self_propulsion_revolutions(
      [&](double n) { return p.count * (1 - p.thrust_deduction) * propeller_thrust(u0_, n); }, r0);
  if (!(n0 > 0))
    throw InputError({{"", 0, "stopping.propeller",
                       "no self-propulsion point: the propeller's net thrust at the approach speed does not reach the "
                       "resistance R(u0) = " + std::to_string(r0) + " N at any revolutions (is the propeller or the "
                       "resistance wrong?)"}});
  approach_.revolutions = n0;
  approach_.torque = propeller_torque(u0_, n0);
  const auto& engine = data_.engine;
  approach_.rated_power = engine.rated_power.value_or(approach_.power());
  approach_.rated_revolutions =
      engine.rated_revolutions.value_or(n0 * std::cbrt(approach_.rated_power / approach_.power()));
  if (!(approach_.torque > 0) && data_.engine.kind != EngineKind::Revolutions)
    throw InputError({{"", 0, "stopping.propeller",
                       "the propeller torque on the approach course is not positive; the engine's fractions need it"}});
}

double StoppingModel::resistance(double u) const {
  const auto& h = data_.hull;
  const auto& s = h.resistance_speeds;
  const double speed = std::abs(u);
  double coefficient = 0;  // R / u^2
  if (speed <= s.front()) {
    coefficient = h.resistance.front() / (s.front() * s.front());
  } else if (speed >= s.back()) {
    coefficient = h.resistance.back() / (s.back() * s.back());
  } else {
    std::size_t i = 0;
    while (speed > s[i + 1]) ++i;
    const double c0 = h.resistance[i] / (s[i] * s[i]), c1 = h.resistance[i + 1] / (s[i + 1] * s[i + 1]);
    coefficient = c0 + (c1 - c0) * (speed - s[i]) / (s[i + 1] - s[i]);
  }
  return coefficient * u * speed;
}

double StoppingModel::propeller_thrust(double u, double n) const {
  const auto& p = data_.propeller;
  const double va = (1 - p.wake_fraction) * u;
  if (four_quadrant_) return four_quadrant_->thrust(rho_, va, n);
  const auto& poly = p.polynomial;
  const auto& k = poly.thrust.coefficients;
  const double l = poly.length;
  const double net = 0.5 * poly.water_density *
                     (k[0] * l * l * u * std::abs(u) + k[1] * l * l * l * u * n + k[2] * l * l * l * l * n * std::abs(n));
  return net / (p.count * (1 - p.thrust_deduction));
}

double StoppingModel::propeller_torque(double u, double n) const {
  const auto& p = data_.propeller;
  const double va = (1 - p.wake_fraction) * u;
  if (four_quadrant_) return four_quadrant_->torque(rho_, va, n);
  if (!p.polynomial.torque) return 0;
  const auto& k = p.polynomial.torque->coefficients;
  const double l = p.polynomial.length;
  return 0.5 * p.polynomial.water_density *
         (k[0] * l * l * l * u * std::abs(u) + k[1] * l * l * l * l * u * n + k[2] * std::pow(l, 5) * n * std::abs(n));
}

double StoppingModel::blend(double u) const {
  const double lo = data_.hull.blend_low, hi = data_.hull.blend_high;
  const double ratio = u / u0_;
  if (ratio >= hi) return 1;
  if (ratio <= lo) return 0;
  const double s = (ratio - lo) / (hi - lo);
  return s * s * (3 - 2 * s);
}

std::array<double, 2> StoppingModel::low_speed_forces(double u, double v, double r, double delta) const {
  const auto drag = cross_flow(0.5 * rho_ * data_.hull.draft * data_.hull.cross_flow_drag, 0.5 * length_, v, r);
  const double uu = u * std::abs(u);
  return {y_v_ * u * v + y_r_ * u * r + y_d_ * uu * delta + drag[0],
          n_v_ * u * v + n_r_ * u * r + n_d_ * uu * delta + drag[1]};
}

StoppingState StoppingModel::rates(double t, const StoppingState& x, double delta, EnginePhase phase,
                                   StoppingForces* out) const {
  const double u = x[kStopU], v = x[kStopV], r = x[kStopR], psi = x[kStopPsi];
  const auto& p = data_.propeller;
  const auto& e = data_.engine;
  // Commanded revolutions without a lag are imposed: n is the command, not the state.
  const bool imposed = e.kind == EngineKind::Revolutions && !(e.revolutions.time_constant > 0);
  const double n = imposed ? commanded_revolutions(e.revolutions, approach_.revolutions, t).n : x[kStopN];
  // The four-quadrant screw reads thrust and torque at one pitch angle.
  const auto screw = four_quadrant_ ? four_quadrant_->load(rho_, (1 - p.wake_fraction) * u, n)
                                    : FourQuadrantPropeller::Load{propeller_thrust(u, n), propeller_torque(u, n), 0.0};
  const double thrust = screw.thrust, torque = screw.torque;
  const double drag = resistance(u);
  const double w = blend(u);

  // Sway and yaw: the manoeuvring model's accelerations, weighted by w, and the low-speed
  // model's, by 1 - w; the manoeuvring model is not evaluated where its weight is 0.
  double vdot = 0, rdot = 0, x_coupling = 0;
  if (w > 0) {
    const auto a = hull_.accelerations(u, v, r, delta);
    const auto straight = hull_.accelerations(u, 0, 0, 0);
    vdot += w * a[1];
    rdot += w * a[2];
    x_coupling += w * surge_mass_ * (a[0] - straight[0]);
  }
  double side_y = 0, side_n = 0;
  if (n < 0 && p.count > 0 && data_.hull.propeller_side_force != 0) {
    side_y = -data_.hull.propeller_side_force * std::abs(thrust) * p.count;  // stern to port
    side_n = side_y * (-0.5 * length_);
  }
  {
    auto f = low_speed_forces(u, v, r, delta);
    const double weight = 1 - w;
    f[0] *= weight;
    f[1] *= weight;
    f[0] += side_y;
    f[1] += side_n;
    vdot += (m_rr_ * f[0] - m_vr_ * f[1]) / det_;
    rdot += (m_vv_ * f[1] - m_rv_ * f[0]) / det_;
    x_coupling += weight * sway_mass_ * v * r;
  }
  const double net_thrust = p.count * (1 - p.thrust_deduction) * thrust;
  const double udot = (net_thrust - drag + x_coupling) / surge_mass_;

  double ndot = 0, engine = torque;
  if (e.kind == EngineKind::Revolutions) {
    const auto cmd = commanded_revolutions(e.revolutions, approach_.revolutions, t);
    ndot = e.revolutions.time_constant > 0 ? (cmd.n - n) / e.revolutions.time_constant : cmd.rate;
  } else {
    engine = engine_torque(e, approach_, phase, t, n);
    ndot = (engine - torque) / (2 * kPi * e.shaft_inertia);
  }
  const auto pose = pose_rates(u, v, r, psi);
  if (out) *out = {thrust, torque, engine, drag, w, screw.pitch_angle};
  return {udot, vdot, rdot, pose[0], pose[1], pose[2], ndot, std::hypot(u, v)};
}

}  // namespace shipman
