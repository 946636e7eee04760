#pragma once
/// X coefficients from resistance and propeller data: docs/model.md sections 6.1-6.4, the report's
/// equations (20)-(23) and its page 2.

#include <string>
#include <vector>

#include "shipman/propulsion/propulsion_data.hpp"
#include "shipman/propulsion/open_water.hpp"

namespace shipman {

/// One row of the report's page 2, SI units. Thrust, torque and revolutions are per
/// propeller; the X force is that of all `propellers` together.
struct XFitRow {
  double speed = 0;           ///< ship speed u [m/s]
  double effective_power = 0; ///< EHP [W]
  double resistance = 0;      ///< R = EHP / u [N]
  double thrust = 0;          ///< T [N]
  double torque = 0;          ///< Q [N m]
  double revolutions = 0;     ///< n [rev/s]
  double advance_ratio = 0;   ///< J
  double x_force = 0;         ///< X = T (1 - t) - R [N]
  double du = 0;              ///< du' = (u - u0)/u
  double x_prime = 0;         ///< X' = X / (rho/2 L^2 u^2)
  double x_prime_faired = 0;  ///< the fitted polynomial at du'
};

/// The fit and its intermediate values.
struct XFitResult {
  double n0 = 0;        ///< revolutions at the approach speed [rev/s]
  double J0 = 0;        ///< advance ratio at the approach speed
  double thrust0 = 0;   ///< T0 [N]
  double torque0 = 0;   ///< Q0 [N m]
  double X0 = 0, XU = 0, XUU = 0, XUUU = 0;  ///< fitted coefficients (non-dimensional)
  std::vector<XFitRow> rows;
  Interpolation interpolation = Interpolation::QuarticInJ2;
  std::vector<std::string> warnings;  ///< e.g. how far the open-water table was extrapolated
};

/// Fits X' = X0 + XU du' + XUU du'^2 + XUUU du'^3 by least squares over the EHP speeds.
/// `length` L [m], `approach_speed` u0 [m/s], `diameter` D [m]; `propellers` identical
/// propellers (the report's method is for one; more share T0 equally).
/// Throws InputError (naming `source_file` and the table) when the approach speed is
/// outside the EHP table, or an operating point needs J outside the open-water table
/// by more than `data.max_extrapolation`.
XFitResult fit_x_coefficients(const PropulsionData& data, double length, double approach_speed,
                              double diameter, Interpolation interpolation,
                              const std::string& source_file = "", int propellers = 1);

}  // namespace shipman
