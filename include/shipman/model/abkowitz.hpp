#pragma once
/// The nonlinear Abkowitz model of docs/model.md sections 2-4: every term of f1, f2, f3.
/// The model is const; simulators only change state.

#include <array>
#include <optional>
#include <utility>

#include "shipman/core/state.hpp"
#include "shipman/model/coefficients.hpp"
#include "shipman/model/ship.hpp"

namespace shipman {

/// Non-dimensional forces f1, f2, f3 (docs/model.md section 3).
struct Forces {
  double X = 0, Y = 0, N = 0;
};

class AbkowitzModel {
 public:
  /// `length` L [m] > 0, `approach_speed` u0 [m/s] > 0. The coefficient set must have
  /// a positive determinant of the mass matrix (checked by the ship-file loader).
  AbkowitzModel(const Coefficients& c, double length, double approach_speed,
                SpeedScaling scaling);

  /// f1, f2, f3 at non-dimensional du', v', r' and rudder delta [rad] (equation 10).
  Forces forces(double du, double v, double r, double delta) const;

  /// Dimensional accelerations (udot [m/s^2], vdot [m/s^2], rdot [rad/s^2]) at the body
  /// velocities of `x` and rudder angle `delta` [rad] (equations 11-15).
  std::array<double, 3> accelerations(double u, double v, double r, double delta) const;

  /// Full state derivative dx/dt (accelerations and pose rates).
  StateVector rates(const StateVector& x, double delta) const;

  /// Rudder angle [rad] that holds the yaw moment on a straight course at u0 with
  /// v = r = 0: the root of f3(0, 0, 0, delta) = 0 nearest zero (docs/model.md section 8.3).
  double neutral_rudder() const;

  /// Straight-course equilibrium at u = u0, r = 0: the lateral velocity v [m/s] and rudder
  /// angle [rad] with f2 = f3 = 0 (the asymmetric terms make v non-zero); Newton from
  /// (0, neutral). Nothing when it does not converge.
  std::optional<std::pair<double, double>> straight_equilibrium() const;

  const Coefficients& coefficients() const { return c_; }
  double length() const { return length_; }
  double approach_speed() const { return u0_; }
  SpeedScaling scaling() const { return scaling_; }

 private:
  Coefficients c_;
  double length_;
  double u0_;
  SpeedScaling scaling_;
  double mass_det_;  // YVDOT NRDOT - YRDOT NVDOT
};

}  // namespace shipman
