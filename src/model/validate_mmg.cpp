// The MMG model's checks (docs/mmg.md sections 2-6): the ranges in which the paper's
// equations mean something.
#include <algorithm>
#include <cmath>
#include <tuple>
#include <fmt/format.h>

#include "model/validation_detail.hpp"
#include "shipman/model/mmg.hpp"

namespace shipman::validation_detail {

/// The MMG parameters (docs/mmg.md): the ranges in which the paper's equations mean something.
void validate_model(Problems& P, const ShipData& ship, const MmgParameters& m, const WrittenAs& w) {
  const double L = ship.particulars.length_between_perpendiculars;
  positive(P, w, "mmg.draft", m.draft, "m");
  positive(P, w, "mmg.displacement_volume", m.displacement_volume, "m3");
  positive(P, w, "mmg.k_zz", m.yaw_gyradius, "m");
  positive(P, w, "particulars.water_density", m.water_density, "kg/m3");
  if (!(std::abs(m.xg) < 0.5 * L))
    P.add("mmg.x_G", fmt::format("the centre of gravity must lie within the hull (|x_G| < L/2 = {:.4g} m), found {:.6g} m",
                                 0.5 * L, m.xg));
  auto ratio = [&](const std::string& key, double v, double lo, double hi, std::string_view what) {
    if (!(v >= lo && v < hi)) P.add(key, fmt::format("{} must lie in [{:g}, {:g}), found {:.6g}", what, lo, hi, v));
  };
  auto non_negative = [&](const std::string& key, double v, std::string_view what) {
    if (!(v >= 0 && std::isfinite(v))) P.add(key, fmt::format("{} must be a finite number >= 0, found {:.6g}", what, v));
  };
  auto finite = [&](const std::string& key, double v) {
    if (!std::isfinite(v)) P.add(key, "must be a finite number");
  };
  non_negative("mmg.m_x", m.added_mass_x, "the added mass m'_x");
  non_negative("mmg.m_y", m.added_mass_y, "the added mass m'_y");
  non_negative("mmg.J_z", m.added_inertia, "the added moment of inertia J'_z");
  const MmgHullDerivatives& h = m.hull;
  if (!(h.R0 > 0)) P.add("mmg.hull.R_0", fmt::format("the resistance coefficient R'_0 must be positive, found {:.6g}", h.R0));
  for (const auto& [key, v] : {std::pair{"X_vv", h.X_vv}, {"X_vr", h.X_vr}, {"X_rr", h.X_rr}, {"X_vvvv", h.X_vvvv},
                               {"Y_v", h.Y_v}, {"Y_r", h.Y_r}, {"Y_vvv", h.Y_vvv}, {"Y_vvr", h.Y_vvr}, {"Y_vrr", h.Y_vrr},
                               {"Y_rrr", h.Y_rrr}, {"N_v", h.N_v}, {"N_r", h.N_r}, {"N_vvv", h.N_vvv}, {"N_vvr", h.N_vvr},
                               {"N_vrr", h.N_vrr}, {"N_rrr", h.N_rrr}})
    finite(std::string("mmg.hull.") + key, v);
  const MmgPropeller& pr = m.propeller;
  positive(P, w, "mmg.propeller.D_P", pr.diameter, "m");
  ratio("mmg.propeller.t_P", pr.thrust_deduction, 0, 1, "the thrust deduction t_P");
  ratio("mmg.propeller.w_P0", pr.wake_fraction, 0, 1, "the wake fraction w_P0");
  if (!(pr.kt[0] > 0))
    P.add("mmg.propeller.K_T", fmt::format("k0 = K_T(J = 0) must be positive (a propeller pushes at the bollard), found {:.6g}",
                                           pr.kt[0]));
  for (double k : pr.kt) finite("mmg.propeller.K_T", k);
  if (!(std::abs(pr.position) <= 0.6))
    P.add("mmg.propeller.x_P", fmt::format("x'_P = x_P/L must lie within the hull (|x'_P| <= 0.6), found {:.6g}", pr.position));
  non_negative("mmg.propeller.C_1", pr.wake_c1, "C_1");
  for (const auto& [key, v] : {std::pair{"mmg.propeller.C_2_plus", pr.wake_c2_plus}, {"mmg.propeller.C_2_minus", pr.wake_c2_minus}})
    if (!(v > 0 && std::isfinite(v))) P.add(key, fmt::format("C_2 must be a positive number, found {:.6g}", v));
  if (pr.revolutions) {
    positive(P, w, "mmg.propeller.n_P", *pr.revolutions, "rev/s");
  } else if (pr.diameter > 0 && pr.kt[0] > 0 && h.R0 > 0 && m.draft > 0 && m.water_density > 0 && L > 0 &&
             ship.approach_speed > 0 && !mmg_self_propulsion_revolutions(m, L, ship.approach_speed)) {
    P.add("mmg.propeller.K_T", "no positive revolutions n_P give (1 - t_P) T = R_0 at the approach speed; check K_T and "
                               "R_0, or give mmg.propeller.n_P");
  }
  const MmgRudder& r = m.rudder;
  positive(P, w, "mmg.rudder.A_R", r.area, "m2");
  positive(P, w, "mmg.rudder.H_R", r.height, "m");
  if (r.height > 0 && pr.diameter > 0 && !(pr.diameter <= r.height))
    P.add("mmg.rudder.H_R", fmt::format("eta = D_P/H_R is the share of the rudder span in the propeller race and must be "
                                        "at most 1; found D_P = {:.4g} m over H_R = {:.4g} m", pr.diameter, r.height));
  if (!(r.position >= -0.6 && r.position <= 0))
    P.add("mmg.rudder.x_R", fmt::format("x'_R = x_R/L is the rudder's position, aft of midship: -0.6 to 0, found {:.6g}", r.position));
  ratio("mmg.rudder.t_R", r.thrust_deduction, 0, 1, "the steering resistance deduction t_R");
  non_negative("mmg.rudder.a_H", r.force_increase, "a_H");
  finite("mmg.rudder.x_H", r.force_position);
  if (!(std::abs(r.force_position) <= 0.6))
    P.add("mmg.rudder.x_H", fmt::format("x'_H = x_H/L must lie within the hull (|x'_H| <= 0.6), found {:.6g}", r.force_position));
  if (!(r.lift_gradient > 0 && std::isfinite(r.lift_gradient)))
    P.add("mmg.rudder.f_alpha", fmt::format("the rudder's lift gradient f_alpha must be positive, found {:.6g}", r.lift_gradient));
  if (!(r.flow_straightening_propeller > 0 && std::isfinite(r.flow_straightening_propeller)))
    P.add("mmg.rudder.epsilon", fmt::format("epsilon = (1 - w_R)/(1 - w_P) must be positive, found {:.6g}",
                                            r.flow_straightening_propeller));
  non_negative("mmg.rudder.kappa", r.propeller_race, "kappa");
  finite("mmg.rudder.l_R", r.lateral_position);
  non_negative("mmg.rudder.gamma_R_plus", r.straightening_plus, "gamma_R");
  non_negative("mmg.rudder.gamma_R_minus", r.straightening_minus, "gamma_R");
}

}  // namespace shipman::validation_detail
