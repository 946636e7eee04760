#pragma once
/// Linear stability on a straight course: docs/model.md section 7, the report's (9), (24), (25).

#include "shipman/model/coefficients.hpp"

namespace shipman {

struct Stability {
  double C = 0;        ///< stability criterion YV NR - NV YR (> 0: stable)
  double A = 0, B = 0; ///< coefficients of A s^2 + B s + C = 0
  bool complex_roots = false;  ///< B^2 < 4AC: sigma1,2 = re +- i im
  double sigma1 = 0;   ///< real part of the first sway-yaw root (non-dim, time in L/u0)
  double sigma2 = 0;   ///< second sway-yaw root (real part when complex)
  double sigma_imag = 0;  ///< imaginary part when complex
  double sigma3 = 0;   ///< surge root XU / XUDOT
  double r_delta_slope = 0;  ///< slope of the r-delta curve at delta = 0 [(rad/s)/rad = (deg/s)/deg]
  double neutral_rudder = 0; ///< neutral rudder angle [rad]
  bool stable() const { return C > 0 && sigma1 < 0 && sigma2 < 0 && sigma3 < 0; }
};

/// Roots and criterion of the linearised sway-yaw and surge equations. `length` [m],
/// `approach_speed` [m/s] scale the slope; `neutral_rudder` [rad] is recorded as given.
Stability linear_stability(const Coefficients& c, double length, double approach_speed,
                           double neutral_rudder);

}  // namespace shipman
