// The MMG standard method (docs/mmg.md sections 2-8): equation numbers are those of Yasukawa & Yoshimura
// (2015), J. Mar. Sci. Technol. 20:37-52, as the open transcriptions cite them (docs/mmg.md).

#include "shipman/model/mmg.hpp"

#include <cmath>
#include <fmt/format.h>

#include "shipman/core/units.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/model/straight_course.hpp"

namespace shipman {
namespace {

double kt_of(const MmgPropeller& p, double J) { return p.kt[0] + J * (p.kt[1] + J * p.kt[2]); }

/// (1 - w_P) / (1 - w_P0) = 1 + (1 - exp(-C_1 |beta_P|)) (C_2 - 1), eq. (16).
double wake_ratio(const MmgPropeller& p, double beta_p) {
  const double c2 = beta_p > 0 ? p.wake_c2_plus : p.wake_c2_minus;
  return 1 + (1 - std::exp(-p.wake_c1 * std::abs(beta_p))) * (c2 - 1);
}

}  // namespace

std::optional<double> mmg_self_propulsion_revolutions(const MmgParameters& p, double length, double speed) {
  // (1 - t_P) rho D^4 (k0 n^2 + k1 n uA/D + k2 (uA/D)^2) = R_0 with uA = U (1 - w_P0): a
  // quadratic in n, eqs. (7), (8)-(15) on the straight course.
  const MmgPropeller& pr = p.propeller;
  const double rho = p.water_density, D = pr.diameter;
  const double resistance = 0.5 * rho * length * p.draft * speed * speed * p.hull.R0;
  const double ua = speed * (1 - pr.wake_fraction);
  const double a = (1 - pr.thrust_deduction) * rho * std::pow(D, 4) * pr.kt[0];
  const double b = (1 - pr.thrust_deduction) * rho * std::pow(D, 3) * ua * pr.kt[1];
  const double c = (1 - pr.thrust_deduction) * rho * D * D * ua * ua * pr.kt[2] - resistance;
  if (!(a > 0)) return std::nullopt;
  const double disc = b * b - 4 * a * c;
  if (!(disc >= 0)) return std::nullopt;
  const double n = (-b + std::sqrt(disc)) / (2 * a);
  if (!(n > 0) || !std::isfinite(n)) return std::nullopt;
  return n;
}

MmgModel make_model(const MmgParameters& data, const ShipData& ship, const Coefficients&) {
  return MmgModel(data, ship.particulars.length_between_perpendiculars, ship.approach_speed);
}

MmgModel::MmgModel(const MmgParameters& parameters, double length, double approach_speed)
    : p_(parameters), length_(length), u0_(approach_speed) {
  const double rho = p_.water_density, L = length_, d = p_.draft;
  half_rho_ld_ = 0.5 * rho * L * d;
  thrust_scale_ = rho * std::pow(p_.propeller.diameter, 4);
  mass_ = rho * p_.displacement_volume;
  m_x_ = p_.added_mass_x * half_rho_ld_ * L;
  m_y_ = p_.added_mass_y * half_rho_ld_ * L;
  j_z_ = p_.added_inertia * half_rho_ld_ * L * L * L;
  inertia_ = mass_ * p_.yaw_gyradius * p_.yaw_gyradius + p_.xg * p_.xg * mass_ + j_z_;
  n_ = p_.propeller.revolutions ? *p_.propeller.revolutions
                                : mmg_self_propulsion_revolutions(p_, length_, u0_).value_or(NAN);
}

MmgFlow MmgModel::flow(double u, double v, double r, double delta) const {
  const double U = std::hypot(u, v);
  return flow_at(u, U, std::atan2(-v, u), r * length_ / U, delta);
}

MmgFlow MmgModel::flow_at(double u, double U, double beta, double r_prime, double delta) const {
  const MmgPropeller& pr = p_.propeller;
  const MmgRudder& ru = p_.rudder;
  MmgFlow f;
  // Propeller, eqs. (8)-(16).
  const double beta_p = beta - pr.position * r_prime;
  f.wake = (1 - pr.wake_fraction) * wake_ratio(pr, beta_p);
  f.advance = u * f.wake / (n_ * pr.diameter);
  f.kt = kt_of(pr, f.advance);
  f.thrust = thrust_scale_ * n_ * n_ * f.kt;
  // Rudder inflow, eqs. (18)-(25); the paper's delta is + to starboard.
  const double eta = pr.diameter / ru.height;
  const double race = 1 + ru.propeller_race * (std::sqrt(1 + 8 * f.kt / (units::kPi * f.advance * f.advance)) - 1);
  f.rudder_inflow_u = ru.flow_straightening_propeller * u * f.wake * std::sqrt(eta * race * race + (1 - eta));
  const double beta_r = beta - ru.lateral_position * r_prime;
  const double gamma = beta_r > 0 ? ru.straightening_plus : ru.straightening_minus;
  f.rudder_inflow_v = U * gamma * beta_r;
  const double delta_paper = -delta;
  f.rudder_incidence = delta_paper - std::atan2(f.rudder_inflow_v, f.rudder_inflow_u);
  const double inflow2 = f.rudder_inflow_u * f.rudder_inflow_u + f.rudder_inflow_v * f.rudder_inflow_v;
  f.normal_force = 0.5 * p_.water_density * ru.area * inflow2 * ru.lift_gradient * std::sin(f.rudder_incidence);
  return f;
}

MmgForceParts MmgModel::force_parts(double u, double v, double r, double delta) const {
  const MmgHullDerivatives& h = p_.hull;
  const MmgRudder& ru = p_.rudder;
  const double L = length_;
  const double U = std::hypot(u, v);
  const double vp = v / U, rp = r * L / U;  // eq. (7)
  const double q = half_rho_ld_ * U * U;    // 1/2 rho L d U^2
  MmgForceParts f;
  // Hull, eq. (7).
  const double v2 = vp * vp, r2 = rp * rp;
  f.hull.X = q * (-h.R0 + h.X_vv * v2 + h.X_vr * vp * rp + h.X_rr * r2 + h.X_vvvv * v2 * v2);
  f.hull.Y = q * (h.Y_v * vp + h.Y_r * rp + h.Y_vvv * v2 * vp + h.Y_vvr * v2 * rp + h.Y_vrr * vp * r2 + h.Y_rrr * r2 * rp);
  f.hull.N = q * L * (h.N_v * vp + h.N_r * rp + h.N_vvv * v2 * vp + h.N_vvr * v2 * rp + h.N_vrr * vp * r2 + h.N_rrr * r2 * rp);
  const MmgFlow fl = flow_at(u, U, std::atan2(-v, u), rp, delta);  // beta, eq. (2)
  // Propeller, eq. (8).
  f.propeller.X = (1 - p_.propeller.thrust_deduction) * fl.thrust;
  // Rudder, eq. (18), with the paper's delta.
  const double delta_paper = -delta;
  const double s = std::sin(delta_paper), c = std::cos(delta_paper);
  f.rudder.X = -(1 - ru.thrust_deduction) * fl.normal_force * s;
  f.rudder.Y = -(1 + ru.force_increase) * fl.normal_force * c;
  f.rudder.N = -(ru.position + ru.force_increase * ru.force_position) * L * fl.normal_force * c;
  return f;
}

Forces MmgModel::right_hand_side(double u, double v, double r, double delta) const {
  const Forces f = forces(u, v, r, delta);
  const double mxg = mass_ * p_.xg;
  return {f.X + (mass_ + m_y_) * v * r + mxg * r * r, f.Y - (mass_ + m_x_) * u * r, f.N - mxg * u * r};
}

std::array<double, 3> MmgModel::accelerations(double u, double v, double r, double delta) const {
  // Eq. (4): (m + m_x) udot = X + (m + m_y) v r + x_G m r^2,
  // (m + m_y) vdot + x_G m rdot = Y - (m + m_x) u r, x_G m vdot + (I_zG + x_G^2 m + J_z) rdot = N - x_G m u r.
  const Forces rhs = right_hand_side(u, v, r, delta);
  const double a11 = mass_ + m_y_, a12 = mass_ * p_.xg, a22 = inertia_;
  const double det = a11 * a22 - a12 * a12;
  return {rhs.X / (mass_ + m_x_), (rhs.Y * a22 - a12 * rhs.N) / det, (a11 * rhs.N - a12 * rhs.Y) / det};
}

StateVector MmgModel::rates(const StateVector& x, double delta) const {
  const auto a = accelerations(x[kU], x[kV], x[kR], delta);
  const auto p = pose_rates(x[kU], x[kV], x[kR], x[kPsi]);
  return {a[0], a[1], a[2], p[0], p[1], p[2]};
}

double MmgModel::neutral_rudder() const {
  return solve_neutral_rudder([&](double d) { return forces(u0_, 0, 0, d).N; });
}

std::optional<std::pair<double, double>> MmgModel::straight_equilibrium() const {
  return solve_straight_equilibrium([&](double v, double d) { return accelerations(u0_, v, 0.0, d); }, u0_,
                                    neutral_rudder());
}

Coefficients MmgModel::linear_derivatives() const {
  using enum Coef;
  const double L = length_, u0 = u0_;
  const double half_rho = 0.5 * p_.water_density;
  // The right-hand side of eq. (4) made non-dimensional as the 1965 model's, by 1/2 rho L^2 u^2.
  auto nondim_rhs = [&](double u, double v, double r, double delta) {
    const Forces f = right_hand_side(u, v, r, delta);
    const double force_scale = half_rho * L * L * u * u;
    return Forces{f.X / force_scale, f.Y / force_scale, f.N / (force_scale * L)};
  };
  Coefficients c;
  set_linear_derivatives(c, nondim_rhs, u0, L);
  const double mass_scale = half_rho * L * L * L, inertia_scale = mass_scale * L * L;
  c[XUDOT] = (mass_ + m_x_) / mass_scale;
  c[YVDOT] = (mass_ + m_y_) / mass_scale;
  c[YRDOT] = mass_ * p_.xg / (mass_scale * L);
  c[NVDOT] = mass_ * p_.xg / (mass_scale * L);
  c[NRDOT] = inertia_ / inertia_scale;
  return c;
}

MmgSelfPropulsion MmgModel::self_propulsion() const {
  MmgSelfPropulsion s;
  s.revolutions = n_;
  s.solved = !p_.propeller.revolutions;
  const MmgFlow f = flow(u0_, 0, 0, 0);
  s.advance = f.advance;
  s.kt = f.kt;
  s.wake = f.wake;
  s.thrust = f.thrust;
  s.resistance = half_rho_ld_ * u0_ * u0_ * p_.hull.R0;
  s.surge_force = forces(u0_, 0, 0, 0).X;
  return s;
}

const DivergenceHints& MmgModel::divergence_hints() {
  static const DivergenceHints hints{
      "an MMG parameter of wrong sign or magnitude (mmg.hull derivatives, mmg.propeller K_T)",
      "the resistance R_0, the propeller (K_T, n_P) or X_vr, X_rr of wrong sign (mmg.hull, mmg.propeller)",
      "a thrust far above the resistance (mmg.propeller K_T, n_P; mmg.hull R_0) or a motion that has blown up",
      "the ship is violently unstable or an N derivative (mmg.hull N_v, N_r ...) has the wrong sign",
      "the ship is strongly unstable or a Y/N derivative (mmg.hull) has the wrong sign",
  };
  return hints;
}

std::string MmgModel::surge_summary() const {
  return fmt::format("MMG model, self-propulsion n_P = {:.4g} rev/s ({})", revolutions(),
                     self_propulsion().solved ? "solved for X = 0 at u0" : "given");
}

// The MMG hull is given by its modules, not by monomial terms: no term to blame.
char MmgModel::driving_force(const NondimState&) const { return 0; }
std::vector<ForceTerm> MmgModel::dominant_terms(char, const NondimState&) const { return {}; }

}  // namespace shipman
