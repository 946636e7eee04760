#include "shipman/model/validate.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "shipman/core/units.hpp"
#include "model/validation_detail.hpp"
#include "shipman/model/force_terms.hpp"

namespace shipman {

using validation_detail::Problems;
using validation_detail::positive;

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
  if (!std::visit([](const auto& d) { return d.kOwnPropeller; }, ship.model))
    positive(P, w, "propeller.diameter", pp.propeller_diameter, "m");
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

  std::visit([&](const auto& data) { validate_model(P, ship, data, w); }, ship.model);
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
