// The checks of the crash stop's data (shipman/model/validate.hpp; docs/stopping.md,
// docs/ship-file.md section 7): the ranges of the [stopping], [stopping.propeller] and
// [stopping.engine] values. The ship-file loader reads the tables (what is given, which
// series, which engine) and places these problems at the line of their key.

#include <array>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "model/validation_detail.hpp"
#include "shipman/core/units.hpp"
#include "shipman/model/validate.hpp"

namespace shipman {
namespace {

using validation_detail::Problems;

constexpr std::array<std::pair<std::string_view, RatioBounds>, 6> kEngineRatios{{
    {"astern_power", {0, 2, "astern power / rated power"}},
    {"torque_limit", {0, 5, "astern torque limit / rated torque"}},
    {"brake_revolutions", {0, 1, "air-brake revolutions / rated revolutions"}},
    {"brake_torque", {0, 5, "air-brake torque / rated torque"}},
    {"start_torque", {0, 5, "starting-air torque / rated torque"}},
    {"astern_revolutions", {0, 2, "astern revolutions / n0"}},
}};

const std::string kEngine = "stopping.engine.";

/// A ratio of [stopping.engine] in its bounds (stopping_engine_ratio).
void ratio(Problems& P, const char* name, double value) {
  const RatioBounds& b = stopping_engine_ratio(name);
  if (!(value > b.lo && value <= b.hi))
    P.add(kEngine + name, fmt::format("expected {} in ({:g}, {:g}], found {}", b.what, b.lo, b.hi, value));
}

/// A time of [stopping.engine], 0 to 3600 s.
void duration(Problems& P, const char* name, double seconds) {
  if (!(seconds >= 0 && seconds <= 3600))
    P.add(kEngine + name, fmt::format("expected a time from 0 to 3600 s, found {} s", seconds));
}

void validate_hull(Problems& P, const StoppingHull& h) {
  if (!(h.draft > 0)) P.add("stopping.draft", fmt::format("expected a positive draft, found {:g} m", h.draft));
  if (!(h.cross_flow_drag > 0 && h.cross_flow_drag <= 3))
    P.add("stopping.cross_flow_drag", fmt::format("expected C_D in (0, 3], found {}", h.cross_flow_drag));
  if (!(h.blend_low >= 0 && h.blend_low < h.blend_high && h.blend_high <= 1))
    P.add("stopping.blend_speeds",
          fmt::format("expected [LOW, HIGH], fractions of the approach speed with 0 <= LOW < HIGH <= 1, found [{}, {}]",
                      h.blend_low, h.blend_high));
  if (std::abs(h.propeller_side_force) > 0.3)
    P.add("stopping.propeller_side_force",
          fmt::format("expected a fraction of the astern thrust within +-0.3, found {}", h.propeller_side_force));
}

void validate_engine(Problems& P, const StoppingEngine& e) {
  auto inertia_and_rating = [&] {
    if (!(e.shaft_inertia > 0))
      P.add(kEngine + "shaft_inertia",
            fmt::format("expected a positive moment of inertia, found {:g} kg*m2", e.shaft_inertia));
    if (e.rated_power && !(*e.rated_power > 0))
      P.add(kEngine + "rated_power", fmt::format("must be positive, found {}", *e.rated_power));
    if (e.rated_revolutions && !(*e.rated_revolutions > 0))
      P.add(kEngine + "rated_revolutions", fmt::format("must be positive, found {}", *e.rated_revolutions));
  };
  switch (e.kind) {
    case EngineKind::SteamTurbine:
      ratio(P, "astern_power", e.turbine.astern_power);
      ratio(P, "torque_limit", e.turbine.torque_limit);
      duration(P, "reversal_time", e.turbine.reversal_time);
      inertia_and_rating();
      break;
    case EngineKind::Diesel:
      duration(P, "fuel_off_time", e.diesel.fuel_off_time);
      ratio(P, "brake_revolutions", e.diesel.brake_revolutions);
      ratio(P, "brake_torque", e.diesel.brake_torque);
      duration(P, "restart_delay", e.diesel.restart_delay);
      ratio(P, "start_torque", e.diesel.start_torque);
      ratio(P, "astern_power", e.diesel.astern_power);
      ratio(P, "torque_limit", e.diesel.torque_limit);
      inertia_and_rating();
      break;
    case EngineKind::Revolutions:
      ratio(P, "astern_revolutions", e.revolutions.astern_revolutions);
      duration(P, "reversal_time", e.revolutions.reversal_time);
      duration(P, "time_constant", e.revolutions.time_constant);
      break;
  }
}

}  // namespace

const RatioBounds& stopping_engine_ratio(std::string_view name) {
  for (const auto& [key, bounds] : kEngineRatios)
    if (key == name) return bounds;
  throw std::logic_error(fmt::format("stopping_engine_ratio: no ratio \"{}\" in [stopping.engine]", name));
}

std::vector<InputProblem> validate(const StoppingData& s, const ShipData& ship) {
  Problems P;
  if (std::abs(s.rudder) > ship.steering.max_angle)
    P.add("stopping.rudder", fmt::format("expected at most steering.max_angle = {:g} deg, found {:g} deg",
                                         units::deg(ship.steering.max_angle), units::deg(s.rudder)));
  if (!(s.time_limit > 0))
    P.add("stopping.time_limit", fmt::format("expected a positive time, found {:g} s", s.time_limit));
  validate_hull(P, s.hull);
  if (s.propeller.form == StoppingPropellerForm::ThrustPolynomial) {
    const ThrustPolynomialPropulsion* tp = thrust_polynomial_of(ship);
    if (!tp || tp->thrust.kind != PropellerPolynomialKind::SpeedRevolutions)
      P.add("stopping.propeller.form",
            "\"thrust_polynomial\" needs [propulsion] form = \"thrust_polynomial\" with a thrust quadratic in u and n");
  }
  validate_engine(P, s.engine);
  return P.list;
}

}  // namespace shipman
