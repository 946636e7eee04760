#pragma once
/// What every hull model needs of its straight course (docs/model.md sections 7 and 8.3):
/// the neutral rudder angle and the straight-course equilibrium, by Newton's method on the
/// model's own functions, and the linear derivatives there, by central differences; so
/// that the Abkowitz and the MMG models solve them alike.

#include <array>
#include <functional>
#include <optional>
#include <utility>

#include "shipman/model/coefficients.hpp"
#include "shipman/model/term_kernel.hpp"

namespace shipman {

/// The root of `yaw_moment(delta)` nearest `start` [rad]: Newton's method as Boost.Math
/// iterates it (`newton_raphson_iterate`, within a quarter turn of `start`, to 50 bits,
/// at most 50 steps), the slope by central differences; the last iterate when it stalls
/// or finds no sign change (the caller's analysis sees what it gives).
double solve_neutral_rudder(const std::function<double(double delta)>& yaw_moment, double start = 0);

/// v [m/s] and delta [rad] with vdot = rdot = 0, from `accelerations(v, delta)` (the
/// model's udot, vdot, rdot at u = u0, r = 0); Newton from (0, `neutral`). `speed` sets the
/// scale of v. Nothing when it does not converge.
std::optional<std::pair<double, double>> solve_straight_equilibrium(
    const std::function<std::array<double, 3>(double v, double delta)>& accelerations, double speed, double neutral);

/// Sets XU, YV, NV, YR, NR, YD, ND of `c` to the derivatives of `forces(u, v, r, delta)`
/// (non-dimensional as the 1965 model: X, Y over 1/2 rho L^2 u^2, N over 1/2 rho L^3 u^2)
/// about u0, v = r = delta = 0 in du' = (u - u0)/u, v' = v/u, r' = r L/u, delta.
void set_linear_derivatives(Coefficients& c, const std::function<Forces(double u, double v, double r, double delta)>& forces,
                            double u0, double length);

}  // namespace shipman
