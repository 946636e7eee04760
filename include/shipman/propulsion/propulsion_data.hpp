#pragma once
/// Plain data of a ship's resistance and propulsion, as the ship file's [resistance],
/// [open_water], [propeller] and [power_plant] tables give it (docs/ship-file.md), in SI:
/// what the X fit (shipman/propulsion/xfit.hpp) reads. Part of ShipData
/// (shipman/model/ship.hpp).

#include <vector>

namespace shipman {

/// How the engine responds to a change of speed during a maneuver (docs/model.md section 6.3).
struct PowerPlant {
  bool constant_rpm = false;     ///< n = n0 throughout
  double torque_exponent = -1;   ///< TYPE: Q/Q0 = (n/n0)^TYPE; -1 turbine, 0 diesel
};

/// Open-water propeller curves at listed advance ratios J (strictly increasing).
struct OpenWaterCurves {
  std::vector<double> J, KT, KQ;
};

/// Resistance and propulsion data for the X-coefficient fit (docs/model.md section 6).
struct PropulsionData {
  std::vector<double> speeds;            ///< ship speeds of the EHP table [m/s], increasing
  std::vector<double> effective_power;   ///< EHP at those speeds [W]
  OpenWaterCurves open_water;
  double wake_fraction = 0;              ///< w
  double thrust_deduction = 0;           ///< t
  double water_density = 0;              ///< rho [kg/m^3]
  PowerPlant plant;
  /// How far beyond the open-water table's J range the fit may read the curves (in J);
  /// 0: not at all (an operating point outside the table is an error).
  double max_extrapolation = 0;
};

}  // namespace shipman
