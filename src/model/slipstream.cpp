// The rudder in the propeller slipstream (docs/model.md section 3.5, docs/propulsion-forms.md
// section 2): inflow speed, race area and effective angle.
#include "shipman/model/slipstream.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "shipman/core/units.hpp"

namespace shipman {

double constant_kt_thrust(double thrust_coefficient, double water_density, double n, double diameter) {
  const double D2 = diameter * diameter;
  return thrust_coefficient * water_density * n * n * D2 * D2;
}

double induced_axial_velocity(double advance_speed, double propeller_thrust, double water_density,
                              double diameter) {
  const double Va = advance_speed;
  // x = 2 T / (rho A) with A = pi D^2 / 4.
  double x = 8 * propeller_thrust / (water_density * units::kPi * diameter * diameter);
  x = std::max(x, -Va * Va);  // beyond this momentum theory has no real solution
  const double denominator = Va + std::sqrt(Va * Va + x);
  if (denominator == 0) return x == 0 ? 0.0 : -Va;
  return x / denominator;
}

double race_area_fraction(double propeller_diameter, double rudder_area) {
  const double Ap = 0.25 * units::kPi * propeller_diameter * propeller_diameter;
  return std::clamp(Ap / rudder_area, 0.0, 1.0);
}

RudderInflow rudder_inflow(const SlipstreamRudder& rudder, double u, double propeller_thrust) {
  RudderInflow out;
  out.advance_speed = (1 - rudder.wake_fraction) * u;
  out.induced_velocity =
      induced_axial_velocity(out.advance_speed, propeller_thrust, rudder.water_density, rudder.propeller_diameter);
  const double share = race_area_fraction(rudder.propeller_diameter, rudder.rudder_area);
  const double in_race = out.advance_speed + rudder.slipstream_factor * out.induced_velocity;
  out.speed = std::sqrt(share * in_race * in_race + (1 - share) * out.advance_speed * out.advance_speed);
  return out;
}

double effective_rudder_angle(double delta, double v, double r, double rudder_position, double c) {
  // The derivation is in the header: the inflow at the rudder leans to port by
  // (v + x_R r)/c, and the angle of attack of a port (positive) rudder is delta minus it.
  if (!(c > 0)) return delta;
  return delta - (v + rudder_position * r) / c;
}

double asymmetry_factor(double induced_velocity, double V) {
  const double ratio = induced_velocity / (2 * V);
  return ratio * ratio;
}

double hull_held_rudder_incidence(double c0, double v, double r, double rudder_position) {
  return c0 * (v + rudder_position * r);
}

std::vector<InputProblem> validate(const SlipstreamRudder& rudder) {
  std::vector<InputProblem> out;
  auto add = [&](std::string key, std::string message) { out.push_back({"", 0, std::move(key), std::move(message)}); };
  auto positive = [&](const char* key, double value, const char* unit) {
    if (!(value > 0 && std::isfinite(value))) add(key, fmt::format("must be positive, found {:g} {}", value, unit));
  };
  positive("propeller.diameter", rudder.propeller_diameter, "m");
  positive("rudder.area", rudder.rudder_area, "m^2");
  positive("particulars.water_density", rudder.water_density, "kg/m^3");
  if (!(rudder.wake_fraction >= 0 && rudder.wake_fraction < 1))
    add("propeller.wake_fraction", fmt::format("must be in [0, 1), found {:g}", rudder.wake_fraction));
  if (!(rudder.slipstream_factor >= 0 && rudder.slipstream_factor <= 2))
    add("rudder.slipstream_factor",
        fmt::format("must be in [0, 2] (the share of the far-wake induced velocity at the rudder), found {:g}",
                    rudder.slipstream_factor));
  if (!(rudder.rudder_position < 0 && std::isfinite(rudder.rudder_position)))
    add("rudder.position",
        fmt::format("must be negative (the rudder is aft of the origin, x positive forward), found {:g} m",
                    rudder.rudder_position));
  return out;
}

}  // namespace shipman
