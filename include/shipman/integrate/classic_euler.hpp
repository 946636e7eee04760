#pragma once
/// The 1965 program's time step (docs/model.md section 5.1, the report's (13), (16), (17)):
/// a semi-implicit Euler step in exactly this order:
///   1. accelerations from u(t), v(t), r(t) and the rudder at the END of the step;
///   2. new velocities u, v, r = old + dt * accelerations;
///   3. new heading psi = psi(t) + dt * r(t + dt);
///   4. new position from the new u, v and psi.
/// Any other order moves the report's page-4 numbers by up to 1 %.

#include <array>

#include "shipman/core/state.hpp"

namespace shipman {

/// One classic step of length dt [s]. `acceleration(u, v, r)` returns (udot, vdot, rdot)
/// with the rudder already set to its angle at t + dt. When `pose` is given it receives
/// the pose rates (psidot, x0dot, y0dot) at the new state, which step 4 computes anyway.
template <class Acceleration>
StateVector classic_euler_step(const StateVector& x, double dt, const Acceleration& acceleration,
                               std::array<double, 3>* pose = nullptr) {
  const std::array<double, 3> a = acceleration(x[kU], x[kV], x[kR]);
  StateVector next;
  next[kU] = x[kU] + dt * a[0];
  next[kV] = x[kV] + dt * a[1];
  next[kR] = x[kR] + dt * a[2];
  next[kPsi] = x[kPsi] + dt * next[kR];
  const auto p = pose_rates(next[kU], next[kV], next[kR], next[kPsi]);
  next[kX0] = x[kX0] + dt * p[1];
  next[kY0] = x[kY0] + dt * p[2];
  if (pose) *pose = p;
  return next;
}

}  // namespace shipman
