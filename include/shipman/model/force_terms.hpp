#pragma once
/// The Abkowitz forces term by term (docs/model.md section 3): which coefficients make a
/// force or moment what it is, and whether the forces stay finite and bounded over the
/// states a ship can reach. Used to name the cause of a diverging run and by `check`.

#include <optional>
#include <string>
#include <vector>

#include "shipman/model/hull_model.hpp"
#include "shipman/model/coefficients.hpp"
#include "shipman/model/divergence_hints.hpp"

namespace shipman {

/// The monomial's value at `x` (0 for the mass terms, which multiply accelerations).
double term_monomial(const Monomial& m, const NondimState& x);

/// Every term the set gives of equation 'X', 'Y' or 'N' at `x`, largest |value| first.
/// Their sum is the model's force (AbkowitzModel::forces).
std::vector<ForceTerm> force_terms(const Coefficients& c, char equation, const NondimState& x);

/// The terms that make the force: the largest, and those within a factor 10 of it; at most 3.
std::vector<ForceTerm> dominant_terms(const Coefficients& c, char equation, const NondimState& x);

/// Which of X, Y, N is largest at `x`, each divided by its own mass term (XUDOT, YVDOT,
/// NRDOT): the force that drives the motion there.
char largest_force(const Coefficients& c, const NondimState& x);

/// "the yaw moment N" ...
const char* equation_name(char equation);

/// The largest non-dimensional acceleration a ship's forces may give at a plausible state
/// (du'' = udot L/u^2, v'' = vdot L/u^2, r'' = rdot L^2/u^2). A real hull's are
/// of order 1 to 10 over the grid below (the MARINER reaches 20.6 on it);
/// 1000 means the drift angle would change by a radian in a thousandth of the time the ship
/// takes to travel its own length: no hull does that, and the integration cannot follow it.
inline constexpr double kMaxPlausibleAcceleration = 1000;

/// Where the forces are least plausible over the grid of states: u from 0.5 u0 to 1.1 u0,
/// v' and r' from -0.5 to 0.5 and -1 to 1 (the range of captive-model tests), the rudder
/// from -max_angle to +max_angle; 5 values each.
struct ForcePlausibility {
  bool plausible = true;      ///< every acceleration finite and <= kMaxPlausibleAcceleration
  char equation = 'N';        ///< of the largest acceleration
  double acceleration = 0;    ///< its non-dimensional value (may be inf or NaN)
  NondimState at;             ///< where
  std::vector<ForceTerm> terms;  ///< the terms dominating that equation there
};
ForcePlausibility force_plausibility(const HullModel& model, double max_rudder);

/// "du' = -0.5, v' = 0.5, r' = 1, delta = 40 deg".
std::string describe(const NondimState& x);

}  // namespace shipman
