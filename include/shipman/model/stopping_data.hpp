#pragma once
/// Plain data of the crash stop, as the ship file's `[stopping]` tables give it
/// (docs/stopping.md, docs/ship-file.md section 7), in SI. The defaults and their sources
/// are docs/stopping.md's; the loader fills every field, so nothing here is a silent default.
/// Declared in the model layer as a part of ShipData (ShipData::stopping); the stopping layer
/// (shipman/stopping/) builds the crash stop's model from it. Checked by validate(const
/// StoppingData&, ...) (shipman/model/validate.hpp).

#include <optional>
#include <string>
#include <vector>

#include "shipman/propulsion/four_quadrant.hpp"
#include "shipman/propulsion/thrust_polynomial.hpp"

namespace shipman {

/// How the propeller's thrust and torque are found in the stop.
enum class StoppingPropellerForm {
  FourQuadrant,       ///< C_T*, C_Q* Fourier series (a bundled series at P/D, or the file's own)
  ThrustPolynomial,   ///< the ship's thrust polynomial in u and n, with n|n| and u|u| across zero
};

struct StoppingPropeller {
  StoppingPropellerForm form = StoppingPropellerForm::FourQuadrant;
  std::string series;                    ///< the bundled series ("B4-70"), or "" for the file's own
  double pitch_ratio = 0;                ///< P/D the series was read at
  FourQuadrantCoefficients coefficients; ///< at pitch_ratio (or the file's own)
  double diameter = 0;                   ///< D [m]
  double wake_fraction = 0;              ///< w, V_A = (1 - w) u
  double thrust_deduction = 0;           ///< t, net thrust (1 - t) T
  int count = 1;                         ///< identical propellers
  /// ThrustPolynomial: the net thrust (and torque) polynomial; u^2 read as u|u| and n^2 as n|n|.
  ThrustPolynomialPropulsion polynomial;
};

enum class EngineKind {
  SteamTurbine,  ///< astern turbine at a fraction of ahead power, torque-limited
  Diesel,        ///< fuel off, air brake below an rpm, restart astern after delays
  Revolutions,   ///< the revolutions commanded, rate-limited (and lagged): no torque balance
};

struct SteamTurbineData {
  double astern_power = 0;   ///< astern power / rated ahead power
  double torque_limit = 0;   ///< largest astern torque / rated ahead torque
  double reversal_time = 0;  ///< [s] ahead steam shut and astern steam opened, linearly over this
};

struct DieselData {
  double fuel_off_time = 0;        ///< [s] ahead fuel cut off over this
  double brake_revolutions = 0;    ///< air brake applied below this fraction of the rated revolutions
  double brake_torque = 0;         ///< brake torque / rated torque
  double restart_delay = 0;        ///< [s] from the shaft stopped to fuel astern
  double start_torque = 0;         ///< starting-air torque astern / rated torque, during the delay
  double astern_power = 0;         ///< astern power / rated power
  double torque_limit = 0;         ///< largest astern torque / rated torque
};

struct RevolutionsData {
  double astern_revolutions = 0;   ///< commanded astern revolutions / n0 (positive: -astern_revolutions n0)
  double reversal_time = 0;        ///< [s] n ramps linearly from n0 to the astern command over this (0: at once)
  double time_constant = 0;        ///< [s] first-order lag of n behind the ramp (0: none)
};

struct StoppingEngine {
  EngineKind kind = EngineKind::SteamTurbine;
  SteamTurbineData turbine;
  DieselData diesel;
  RevolutionsData revolutions;
  /// The engine's rated (MCR) power per shaft [W] and revolutions [rev/s]: the fractions
  /// above refer to them. Unset: the approach power, and the propeller law's revolutions.
  std::optional<double> rated_power, rated_revolutions;
  /// Polar moment of inertia of the shaft line referred to the propeller shaft, with the
  /// propeller, its entrained water and the engine or turbine and gearing [kg m^2].
  double shaft_inertia = 0;
};

/// The hull in the stop (docs/stopping.md section 4).
struct StoppingHull {
  double draft = 0;              ///< mean draft T [m], for the cross-flow drag
  double cross_flow_drag = 0;    ///< C_D of the sections, uniform along the length
  double blend_low = 0;          ///< u/u0 at and below which the low-speed model alone acts
  double blend_high = 0;         ///< u/u0 at and above which the manoeuvring model alone acts
  /// Lateral force of the propeller turning astern / its astern thrust; positive pushes the
  /// stern to port (a right-handed propeller backing). 0: not modelled.
  double propeller_side_force = 0;
  /// Resistance R(u) [N] at the listed speeds [m/s] (increasing, > 0), read as R/u^2 linear
  /// in u between them and constant beyond; R = c u|u| to zero speed and astern.
  std::vector<double> resistance_speeds, resistance;
};

/// Everything a crash stop needs beyond the hull model.
struct StoppingData {
  StoppingPropeller propeller;
  StoppingEngine engine;
  StoppingHull hull;
  double water_density = 0;      ///< rho [kg/m^3]
  /// The rudder during the stop [rad]: ordered at t = 0 at the gear's rate, then held.
  double rudder = 0;
  double time_limit = 0;         ///< [s] give up when not stopped by then
  /// The IMO limit is 20 L instead of 15 L: the Administration's allowance for ships of
  /// large displacement (MSC.137(76) 5.3.4), when the ship file claims it.
  bool large_ship_allowance = false;
  /// What the assumptions are, in words, for the IMO text ("steam turbine, astern 40 % of
  /// ahead power; B4-55 at P/D 0.96 (Roddy et al. 2006)").
  std::string assumptions;
  std::string assumptions_engine, assumptions_propeller;  ///< its two parts
};

}  // namespace shipman
