#include "shipman/model/validate.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <fmt/format.h>

#include "shipman/core/units.hpp"
#include "model/validation_detail.hpp"
#include "shipman/model/force_terms.hpp"
#include "shipman/model/slipstream.hpp"
#include "shipman/propulsion/thrust_polynomial.hpp"

namespace shipman {
namespace {

using validation_detail::deg_text;
using validation_detail::indexed;
using validation_detail::Problems;

/// "must be positive, found ..." for a quantity: as written when known, else in SI.
void positive(Problems& P, const WrittenAs& w, const std::string& key, const std::optional<double>& v,
              std::string_view si_unit) {
  if (!v || (*v > 0 && std::isfinite(*v))) return;
  const auto it = w.text.find(key);
  P.add(key, fmt::format("must be {}, found {}", std::isfinite(*v) ? "positive" : "a positive finite number",
                         it != w.text.end() ? "\"" + it->second + "\"" : fmt::format("{:g} {}", *v, si_unit)));
}

void increasing(Problems& P, const std::string& key, const std::vector<double>& v, double factor) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) {
      P.add(indexed(key, i), fmt::format("values must be strictly increasing, found {:.6g} after {:.6g}", v[i] / factor,
                                         v[i - 1] / factor));
      return;
    }
}

void validate_propulsion(Problems& P, const ShipData& ship, const WrittenAs& w) {
  const PropulsionData& prop = *ship.propulsion;
  if (!ship.particulars.propeller_diameter)
    P.add("propeller.diameter", "missing; the X fit from [resistance] needs the propeller diameter");
  if (!(prop.wake_fraction >= 0 && prop.wake_fraction < 1))
    P.add("propeller.wake_fraction", fmt::format("must be in [0, 1), found {}", prop.wake_fraction));
  if (!(prop.thrust_deduction >= 0 && prop.thrust_deduction < 1))
    P.add("propeller.thrust_deduction", fmt::format("must be in [0, 1), found {}", prop.thrust_deduction));
  positive(P, w, "particulars.water_density", prop.water_density, "kg/m^3");
  // The EHP table, quoted in the file's units.
  const double sf = w.ehp_speed_unit.empty() ? 1.0 : units::to_si(units::Dimension::Speed, w.ehp_speed_unit).value_or(1.0);
  const double pf = w.ehp_power_unit.empty() ? 1.0 : units::to_si(units::Dimension::Power, w.ehp_power_unit).value_or(1.0);
  const auto& speeds = prop.speeds;
  const auto& power = prop.effective_power;
  if (speeds.size() != power.size())
    P.add("resistance.effective_power",
          fmt::format("expected as many values as resistance.speed ({}), found {}", speeds.size(), power.size()));
  if (speeds.size() < 4)
    P.add("resistance.speed",
          fmt::format("the cubic fit with a constant term needs at least 4 speeds, found {}", speeds.size()));
  increasing(P, "resistance.speed", speeds, sf);
  for (std::size_t i = 0; i < speeds.size(); ++i)
    if (!(speeds[i] > 0)) {
      P.add(indexed("resistance.speed", i), fmt::format("must be positive, found {:.6g}", speeds[i] / sf));
      break;
    }
  for (std::size_t i = 0; i < power.size(); ++i)
    if (!(power[i] > 0)) {
      P.add(indexed("resistance.effective_power", i), fmt::format("must be positive, found {:.6g}", power[i] / pf));
      break;
    }
  const double u0 = ship.approach_speed;
  if (u0 > 0 && !speeds.empty() && (u0 < speeds.front() * (1 - 1e-9) || u0 > speeds.back() * (1 + 1e-9))) {
    const std::string unit = w.ehp_speed_unit.empty() ? "m/s" : w.ehp_speed_unit;
    P.add("resistance.speed",
          fmt::format("the EHP table ({:.4g} to {:.4g} {}) must include the approach speed {:.4g} {}; extend the "
                      "table {} to {:.4g} {} (the X fit needs the resistance at the approach speed), or remove "
                      "[resistance], [open_water] and [power_plant] and give X0, XU, XUU and XUUU in [coefficients] "
                      "(docs/ship-file.md section 4)",
                      speeds.front() / sf, speeds.back() / sf, unit, u0 / sf, unit, u0 > speeds.back() ? "up" : "down",
                      u0 / sf, unit));
  }
  // The open-water curves.
  const auto& ow = prop.open_water;
  if (ow.KT.size() != ow.J.size() || ow.KQ.size() != ow.J.size())
    P.add("open_water.KT", fmt::format("J, KT and KQ must have the same length, found {}, {}, {}", ow.J.size(),
                                       ow.KT.size(), ow.KQ.size()));
  increasing(P, "open_water.J", ow.J, 1.0);
  if (!ow.J.empty() && !(ow.J.front() > 0))
    P.add("open_water.J", fmt::format("advance ratios must be positive, found {}", ow.J.front()));
  if (!(prop.max_extrapolation >= 0))
    P.add("open_water.max_extrapolation", fmt::format("must be >= 0, found {}", prop.max_extrapolation));
}

}  // namespace

/// The MMG parameters (docs/mmg.md): the ranges in which the paper's equations mean something.
void validate_mmg(Problems& P, const ShipData& ship, const WrittenAs& w) {
  const MmgParameters& m = *ship.mmg;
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

std::vector<InputProblem> validate(const ShipData& ship, const WrittenAs& w) {
  Problems P;
  const Particulars& pp = ship.particulars;
  positive(P, w, "particulars.length_between_perpendiculars", pp.length_between_perpendiculars, "m");
  for (const auto& [key, v] : {std::pair{"particulars.length_waterline", pp.length_waterline},
                               {"particulars.beam", pp.beam},
                               {"particulars.draft_forward", pp.draft_forward},
                               {"particulars.draft_aft", pp.draft_aft},
                               {"particulars.radius_of_gyration", pp.radius_of_gyration}})
    positive(P, w, key, v, "m");
  positive(P, w, "particulars.displacement", pp.displacement, "kg");
  if (pp.propeller_count < 1)
    P.add("propeller.count", fmt::format("expected a whole number >= 1, found {}", pp.propeller_count));
  // An MMG ship's D_P is checked as mmg.propeller.D_P (validate_mmg): not twice.
  if (!ship.mmg) positive(P, w, "propeller.diameter", pp.propeller_diameter, "m");
  positive(P, w, "approach.speed", ship.approach_speed, "m/s");

  const SteeringGear& g = ship.steering;
  positive(P, w, "steering.rate", g.rate, "rad/s");
  if (!(g.time_lag >= 0 && std::isfinite(g.time_lag)))
    P.add("steering.time_lag", fmt::format("must be a finite number >= 0 s, found {}", g.time_lag));
  if (g.rate > 0 && g.rate < kMinRudderRate) {
    const auto it = w.text.find("steering.rate");
    P.add("steering.rate",
          fmt::format("must be at least {:g} deg/s, found {}; at that rate the rudder takes {:.3g} s to reach 35 deg "
                      "(SOLAS II-1/29.4.2 asks even the auxiliary steering gear for 0.5 deg/s)",
                      units::deg(kMinRudderRate),
                      it != w.text.end() ? "\"" + it->second + "\"" : fmt::format("{:.4g} deg/s", units::deg(g.rate)),
                      units::rad(35.0) / g.rate));
  }
  positive(P, w, "steering.max_angle", g.max_angle, "rad");
  if (g.max_angle > units::rad(90))
    P.add("steering.max_angle", fmt::format("must be at most 90 deg, found {:.1f} deg", units::deg(g.max_angle)));
  if (g.model == SteeringModel::Servo) positive(P, w, "steering.servo_time_constant", g.servo_time_constant, "s");

  if (ship.mmg) {
    validate_mmg(P, ship, w);
    return P.list;
  }
  // The mass matrix: diagonal positive, the sway-yaw block positive definite.
  const Coefficients& c = ship.coefficients;
  const double scale = w.coefficient_scale;
  const RigidBody& rb = ship.rigid_body;
  const bool separate = rb.terms == RigidBodyTerms::Separate;
  if (separate) {
    for (const auto& [key, value, what] : {std::tuple{"model.mass_prime", rb.mass, "m'"}, {"model.xg_prime", rb.xg, "x'G"},
                                          {"model.iz_prime", rb.iz, "I'z"}}) {
      if (!value)
        P.add(key, fmt::format("missing; with model.rigid_body = \"separate\" the coefficients are hydrodynamic only "
                               "and the rigid body's {} must be given", what));
      else if (!std::isfinite(*value))
        P.add(key, "must be a finite number");
    }
    if (rb.mass && !(*rb.mass > 0)) P.add("model.mass_prime", fmt::format("m' must be positive, found {}", *rb.mass / scale));
    if (rb.iz && !(*rb.iz > 0)) P.add("model.iz_prime", fmt::format("I'z must be positive, found {}", *rb.iz / scale));
  } else {
    if (rb.mass && !(std::isfinite(*rb.mass) && *rb.mass > 0))
      P.add("model.mass_prime", fmt::format("m' must be a positive finite number, found {}", *rb.mass / scale));
    if (rb.xg && !std::isfinite(*rb.xg)) P.add("model.xg_prime", "must be a finite number");
  }
  // x'G = xG/L is a ratio (not in coefficient_scale): a centre of gravity outside the hull
  // is a value typed in the coefficients' scale (-2300 for -0.023).
  if (rb.xg && std::isfinite(*rb.xg) && !(std::abs(*rb.xg) < 0.5))
    P.add("model.xg_prime", fmt::format("x'G = xG/L must lie within the hull (|x'G| < 0.5), found {:.6g}; it is a "
                                        "ratio of lengths, not scaled by model.coefficient_scale", *rb.xg));
  const AbkowitzModel::MassMatrix mm = mass_matrix_of(c, rb);
  // Included: the coefficient is the mass term. Separate: it is the hydrodynamic part only.
  auto mass_term = [&](const char* key, const char* included, const char* separated, double value) {
    if (!(value > 0))
      P.add(key, separate ? fmt::format("{} must be positive (model.rigid_body = \"separate\"), found {:.6g}", separated, value / scale)
                          : fmt::format("{} must be positive, found {:.6g}", included, value / scale));
  };
  mass_term("coefficients.XUDOT", "XUDOT = m' - Xudot'", "m' - XUDOT, the rigid body's mass less X'udot,", mm.xudot);
  mass_term("coefficients.YVDOT", "YVDOT = m' - Yvdot'", "m' - YVDOT, the rigid body's mass less Y'vdot,", mm.yvdot);
  mass_term("coefficients.NRDOT", "NRDOT = Iz' - Nrdot'", "I'z - NRDOT, the rigid body's inertia less N'rdot,", mm.nrdot);
  const double det = mm.yvdot * mm.nrdot - mm.yrdot * mm.nvdot;
  if (mm.yvdot > 0 && mm.nrdot > 0 && !(det > 0))
    P.add("coefficients.YRDOT", fmt::format("the sway-yaw mass matrix must be positive definite: YVDOT NRDOT - YRDOT NVDOT "
                                            "= {:.6g}{}",
                                            det / (scale * scale), scale != 1 ? " (in the file's scale squared)" : ""));
  for (const Term& t : c.terms())
    if (!std::isfinite(t.value)) P.add("coefficients." + monomial_name(t.monomial), "must be a finite number");

  if (ship.propulsion) validate_propulsion(P, ship, w);
  // The rudder-inflow and propulsion forms (docs/propulsion-forms.md): their own checks.
  if (const auto& tp = ship.forms.thrust_polynomial) {
    if (ship.propulsion)
      P.add("propulsion.form", "a thrust polynomial and the X fit from [resistance] both given; choose one");
    for (InputProblem& q : validate(*tp, ship.forms.revolutions_law, ship.approach_speed)) P.list.push_back(std::move(q));
  }
  if (const auto& sl = ship.forms.slipstream) {
    for (InputProblem& q : validate(sl->rudder)) P.list.push_back(std::move(q));
    if (sl->thrust_coefficient && !(std::isfinite(*sl->thrust_coefficient) && *sl->thrust_coefficient > 0))
      P.add("rudder.thrust_coefficient", fmt::format("must be a positive number (KT of the propeller race), found {}", *sl->thrust_coefficient));
    if (!ship.forms.thrust_polynomial)
      P.add("rudder.inflow", "\"slipstream\" needs the propeller revolutions: give [propulsion] form = \"thrust_polynomial\"");
  }
  return P.list;
}

std::vector<InputProblem> force_problems(const HullModel& model, double max_rudder, const WrittenAs& w) {
  Problems P;
  const ForcePlausibility f = force_plausibility(model, max_rudder);
  if (f.plausible) return P.list;
  for (const ForceTerm& t : f.terms)
    P.add("coefficients." + monomial_name(t.monomial),
          fmt::format("the term {} {} of {} is {:.4g} at {}, a non-dimensional acceleration of {:.4g}, where a "
                      "hull's stay of order 10 (at most {:g} is accepted); the prediction will diverge; check the "
                      "value{}",
                      monomial_name(t.monomial), monomial_text(t.monomial), equation_name(f.equation), t.value,
                      describe(f.at), f.acceleration, kMaxPlausibleAcceleration,
                      w.coefficient_scale != 1 ? " and model.coefficient_scale" : " and the scale (model.coefficient_scale)"));
  return P.list;
}

std::string steering_gear_warning(const SteeringGear& g) {
  if (!(g.rate > 0)) return "";
  const double swing = std::min(units::rad(35.0), g.max_angle) + std::min(units::rad(30.0), g.max_angle);
  const double time = g.time_lag + swing / g.rate;
  if (time <= kSolasHardOverTime) return "";
  return fmt::format("the rudder takes {:.4g} s from {:g} deg on one side to {:g} deg on the other (time lag {:g} s, "
                     "{:.4g} deg/s); SOLAS II-1/29.3.2 asks a main steering gear for 28 s at most",
                     time, units::deg(std::min(units::rad(35.0), g.max_angle)),
                     units::deg(std::min(units::rad(30.0), g.max_angle)), g.time_lag, units::deg(g.rate));
}

}  // namespace shipman
