// A 35 deg turning circle of a ship, predicted with the shipman library: the worked example
// of docs/library.md, built against the installed package by tests/package/.
// Usage: turning_circle SHIP.toml
#include <cstdio>
#include <exception>
#include <optional>

#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"

namespace units = shipman::units;

// A length [m] in metres and in ship lengths; "-" when the run did not reach it.
static void print_length(const char* name, const std::optional<double>& metres, double L) {
  if (metres)
    std::printf("%-22s %8.1f m  %6.2f L\n", name, *metres, *metres / L);
  else
    std::printf("%-22s        -\n", name);
}

// A time [s]; "-" when the run did not reach it.
static void print_time(const char* name, const std::optional<double>& seconds) {
  if (seconds)
    std::printf("%-22s %8.1f s\n", name, *seconds);
  else
    std::printf("%-22s        -\n", name);
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SHIP.toml\n", argv[0]);
    return 2;
  }
  try {
    // The ship file is written in feet, knots and degrees; load_ship_file checks it and
    // returns SI units and radians (metres, m/s, rad, rad/s, kg, N, W).
    const shipman::ShipFile file = shipman::load_ship_file(argv[1]);
    for (const auto& warning : file.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    const shipman::ShipData& ship = file.ship;
    const double L = ship.particulars.length_between_perpendiculars;  // [m]

    // One maneuver: rudder 35 deg to port (positive = port), held until the heading has
    // changed by 450 deg or 20000 s have passed (the defaults of PredictionSpec).
    shipman::PredictionSpec spec;
    spec.turning_circle_rudders = {units::rad(35.0)};        // [rad], signed
    spec.turning_heading_change = units::rad(450.0);         // [rad]
    spec.turning_time_limit = 20000.0;                       // [s]
    const shipman::PredictionOptions options;  // adaptive Dormand-Prince, events interpolated
    const shipman::Prediction prediction = shipman::predict(ship, spec, options, argv[1]);
    for (const auto& warning : prediction.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());

    const shipman::TurningResult& turn = prediction.turning_circles.at(0);
    if (!turn.run.result.ok()) {
      std::fprintf(stderr, "the turn failed: %s\n", turn.run.result.message.c_str());
      return 3;
    }
    const shipman::TurningParameters& m = turn.parameters;  // lengths [m], times [s], angles [rad]
    std::printf("%s\n", ship.title.c_str());
    std::printf("L = %.2f m, approach speed %.2f kn, neutral rudder %.3f deg\n", L,
                ship.approach_speed / units::kKnot, units::deg(prediction.initial_rudder));
    std::printf("turning circle, rudder %.1f deg (port), %zu samples to t = %.0f s\n",
                units::deg(m.rudder), turn.run.trajectory.size(), turn.run.result.t);
    print_length("advance at 90 deg", m.advance_90, L);
    print_length("transfer at 90 deg", m.transfer_90, L);  // port negative
    print_length("maximum advance", m.max_advance, L);
    print_length("tactical diameter", m.tactical_diameter, L);
    print_time("time to 90 deg", m.time_90);
    print_time("time to 180 deg", m.time_180);
    print_length("steady turning radius", m.steady_radius, L);
    if (m.steady_speed)
      std::printf("%-22s %8.2f kn\n", "steady speed", *m.steady_speed / units::kKnot);
    if (m.steady_drift)
      std::printf("%-22s %8.2f deg\n", "steady drift angle", units::deg(*m.steady_drift));
    return 0;
  } catch (const shipman::InputError& e) {  // the ship file: every problem, with its line
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
