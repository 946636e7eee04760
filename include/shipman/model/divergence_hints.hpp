#pragma once
/// What a hull model tells the divergence diagnosis (maneuver/hull_dynamics.cpp,
/// docs/model.md section 5.4): where in its variables a run went wrong, which of its terms
/// drove it, and which of its inputs are likely to blame, in its own words.

#include "shipman/model/coefficients.hpp"

namespace shipman {

/// A state in the model's non-dimensional variables: du' = (u - u0)/u, v' = v/u,
/// r' = r L/u, and the rudder angle delta [rad].
struct NondimState {
  double du = 0, v = 0, r = 0, delta = 0;
};

/// One term of f1, f2 or f3: its monomial, and coefficient * monomial (non-dimensional force).
struct ForceTerm {
  Monomial monomial;
  double value = 0;
};

/// The likely cause of each way a run can diverge, naming the model's own inputs.
struct DivergenceHints {
  const char* blown_up;    ///< the state became non-finite
  const char* stalled;     ///< the forward speed fell to zero or below
  const char* overspeed;   ///< the forward speed grew past twice the approach speed
  const char* tight_turn;  ///< the turning radius fell below half the ship length
  const char* drift;       ///< the drift angle exceeded 45 deg
};

}  // namespace shipman
