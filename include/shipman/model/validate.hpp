#pragma once
/// Validation of a ship's data: the particulars, the steering gear, the hull model's
/// coefficients or MMG parameters, the propulsion tables and the crash stop's [stopping]
/// data. Each check lives here once; the ship-file loader, the study loader, the CLI and
/// predict() all call these functions, and an embedding program can too. Every problem
/// carries the ship-file key of the value it concerns ("coefficients.NRDOT",
/// "stopping.engine.astern_power"); a file reader fills in file and line. No file or line
/// is set here. The checks of what a prediction runs and how (the maneuvers, the options)
/// are shipman/prediction/validate.hpp's.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "shipman/core/errors.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/model/stopping_data.hpp"

namespace shipman {

/// How the values were written in a file, so that a message can quote them as typed.
struct WrittenAs {
  /// Key -> text as written, for quantities ("particulars.length_between_perpendiculars"
  /// -> "-528.0 ft"). Keys not here are printed in SI with their unit.
  std::map<std::string, std::string> text;
  double coefficient_scale = 1;  ///< coefficients are quoted divided by this (model.coefficient_scale)
  std::string ehp_speed_unit;    ///< unit of resistance.speed ("kn"); "" for m/s
  std::string ehp_power_unit;    ///< unit of resistance.effective_power ("hp"); "" for W
};

/// Every problem of a ship: positive particulars, approach speed, steering gear (rate >=
/// kMinRudderRate,
/// lag >= 0, 0 < max angle <= 90 deg, servo time constant > 0), a positive definite mass
/// matrix (XUDOT, YVDOT, NRDOT > 0, YVDOT NRDOT - YRDOT NVDOT > 0), and, with propulsion
/// data, the tables of the X fit (w and t in [0, 1), increasing positive speeds and J, as
/// many values as speeds, the approach speed inside the EHP table...). Empty: valid.
std::vector<InputProblem> validate(const ShipData& ship, const WrittenAs& written = {});

/// Every problem of the crash stop's data `stopping` of `ship` (docs/stopping.md,
/// docs/ship-file.md section 7): the stop's rudder within steering.max_angle, a positive
/// time limit; the hull's positive draft, C_D in (0, 3], blend speeds 0 <= LOW < HIGH <= 1,
/// propeller side force within +-0.3; the thrust-polynomial propeller only with the ship's
/// thrust polynomial in u and n; the engine's ratios in their bounds (stopping_engine_ratio),
/// its times from 0 to 3600 s, a positive shaft inertia and rated power and revolutions.
/// Keys are the ship file's ("stopping.engine.astern_power"). What the tables must give
/// (which keys, a bundled series or the coefficients) is the loader's to say.
std::vector<InputProblem> validate(const StoppingData& stopping, const ShipData& ship);

/// The bounds (lo, hi] of a ratio of [stopping.engine] and what it is a ratio of.
struct RatioBounds {
  double lo = 0, hi = 0;
  std::string_view what;  ///< "astern power / rated power"
};

/// The bounds of the [stopping.engine] ratio `name` ("astern_power", "torque_limit",
/// "brake_revolutions", "brake_torque", "start_torque", "astern_revolutions"); throws
/// std::logic_error for another name (a bug).
const RatioBounds& stopping_engine_ratio(std::string_view name);

/// The slowest rudder rate a ship file may give [rad/s]: 0.1 deg/s, a fifth of the slowest
/// gear SOLAS requires on any ship (the auxiliary steering gear, 15 deg one side to 15 deg
/// the other in 60 s: 0.5 deg/s, SOLAS chapter II-1 regulation 29.4.2). At 0.1 deg/s
/// the rudder takes 350 s to reach 35 deg, about the time a merchant ship takes for a
/// whole turning circle: the maneuvers would measure the gear, not the ship.
inline constexpr double kMinRudderRate = 0.1 * 3.141592653589793 / 180;

/// The main steering gear of SOLAS chapter II-1 regulation 29.3.2: from 35 deg on one side
/// to 30 deg on the other in not more than 28 s (here with the time lag, and the angles
/// limited to steering.max_angle). "" when the gear does it, else a warning that says how
/// long it takes.
std::string steering_gear_warning(const SteeringGear& gear);
inline constexpr double kSolasHardOverTime = 28.0;  ///< [s], SOLAS II-1/29.3.2

/// The forces over the grid of plausible states (force_plausibility): nothing when the
/// accelerations there stay finite and below kMaxPlausibleAcceleration; else one problem
/// per term that dominates the worst of them, keyed by the term's coefficient
/// ("coefficients.NVVV"), saying where, how large, and that the prediction will diverge.
std::vector<InputProblem> force_problems(const HullModel& model, double max_rudder,
                                         const WrittenAs& written = {});

}  // namespace shipman
