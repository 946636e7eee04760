// The Abkowitz model's checks (docs/model.md sections 3-4, docs/ship-file.md sections 2-4,
// docs/propulsion-forms.md): the mass matrix, the coefficients, the X fit's data, the forms.
#include <algorithm>
#include <cmath>
#include <tuple>
#include <fmt/format.h>

#include "model/validation_detail.hpp"
#include "shipman/model/abkowitz.hpp"
#include "shipman/model/force_terms.hpp"
#include "shipman/model/slipstream.hpp"
#include "shipman/propulsion/thrust_polynomial.hpp"

namespace shipman::validation_detail {
namespace {

void validate_propulsion(Problems& P, const ShipData& ship, const PropulsionData& prop, const WrittenAs& w) {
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

void validate_model(Problems& P, const ShipData& ship, const AbkowitzData& data, const WrittenAs& w) {
  // The mass matrix: diagonal positive, the sway-yaw block positive definite.
  const Coefficients& c = data.coefficients;
  const double scale = w.coefficient_scale;
  const RigidBody& rb = data.rigid_body;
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

  if (data.propulsion) validate_propulsion(P, ship, *data.propulsion, w);
  // The rudder-inflow and propulsion forms (docs/propulsion-forms.md): their own checks.
  if (const auto& tp = data.forms.thrust_polynomial) {
    if (data.propulsion)
      P.add("propulsion.form", "a thrust polynomial and the X fit from [resistance] both given; choose one");
    for (InputProblem& q : validate(*tp, data.forms.revolutions_law, ship.approach_speed)) P.list.push_back(std::move(q));
  }
  if (const auto& sl = data.forms.slipstream) {
    for (InputProblem& q : validate(sl->rudder)) P.list.push_back(std::move(q));
    if (sl->thrust_coefficient && !(std::isfinite(*sl->thrust_coefficient) && *sl->thrust_coefficient > 0))
      P.add("rudder.thrust_coefficient", fmt::format("must be a positive number (KT of the propeller race), found {}", *sl->thrust_coefficient));
    if (!data.forms.thrust_polynomial)
      P.add("rudder.inflow", "\"slipstream\" needs the propeller revolutions: give [propulsion] form = \"thrust_polynomial\"");
  }
}


}  // namespace shipman::validation_detail
