#pragma once
/// What the simulator integrates (docs/architecture.md section 3): a model that declares its
/// state, its inputs and its further trajectory columns. The simulator (maneuver/simulator.hpp)
/// is one class template over such a model; the 3-DOF manoeuvring model (HullDynamics, here)
/// and the crash stop's model with the shaft (stopping/crash_stop.hpp) are two of them.
///
/// A model `M` provides:
///   - `M::kStates`, the size N of its state, N >= 6, whose first six components are u, v, r,
///     psi, x0, y0 (core/state.hpp, docs/conventions.md); `M::Vector` = std::array<double, N>;
///   - `Vector rates(double t, const Vector& x, const Inputs& in, double* columns) const`: dx/dt,
///     and, when `columns` is given, the values of the further columns (below);
///   - `std::span<const TrajectoryColumn> columns() const`: the trajectory columns it records
///     beside the six states (its states beyond the sixth, then what it computes);
///   - `int next_mode(double t, const Vector& x, const Inputs& in) const`: its discrete mode after
///     a step that ended at (t, x) (the engine's phase; 0 for a model without modes);
///   - `void constrain(double t, Vector& x) const`: states it imposes rather than integrates
///     (commanded revolutions), applied to each step's result by the fixed-step integrator
///     (the classic and adaptive ones integrate every state);
///   - `std::optional<RunResult> check(const Instant& from, const Instant& to) const`: why the step
///     from one instant to the next cannot go on (a divergence, with its diagnosis), or nothing;
///   - optionally `accelerations(u, v, r, delta)`, the 3-DOF accelerations the 1965 classic step
///     needs (integrate/classic_euler.hpp); a model without them runs the other integrators only.

#include <array>
#include <optional>
#include <span>

#include "shipman/core/state.hpp"
#include "shipman/maneuver/run_result.hpp"
#include "shipman/model/hull_model.hpp"

namespace shipman {

/// What the simulator gives a model at an instant besides its state.
struct Inputs {
  double rudder = 0;      ///< the actual rudder angle delta [rad], + port (the gear's, or a replayed one)
  double rudder_order = 0;  ///< the angle last ordered [rad], for a model whose rudder is a state of its own
  int mode = 0;           ///< the model's discrete mode, changed only between steps
  double mode_start = 0;  ///< [s] when `mode` began
};

/// A state at a time with its rudder angle, for a model's check of a step.
template <class Vector>
struct Instant {
  double t;          ///< [s]
  const Vector& x;
  double rudder;     ///< [rad]
};

/// The 3-DOF manoeuvring model of the standard maneuvers (docs/model.md section 4, docs/mmg.md
/// section 3: its rates are the hull model's): the state u, v, r, psi, x0, y0 driven by the
/// rudder, no further columns, no modes. Its check is the divergence diagnosis of
/// docs/model.md section 5.4 and docs/maneuvers.md (where, why and the likely cause, in the
/// words of the ship's model). `model` must outlive it.
class HullDynamics {
 public:
  static constexpr std::size_t kStates = kStateSize;
  using Vector = StateVector;

  /// `max_rudder` [rad] bounds the grid over which an implausible force is looked for.
  HullDynamics(const HullModel& model, double max_rudder) : model_(model), max_rudder_(max_rudder) {}

  Vector rates(double, const Vector& x, const Inputs& in, double* = nullptr) const { return model_.rates(x, in.rudder); }
  std::array<double, 3> accelerations(double u, double v, double r, double delta) const {
    return model_.accelerations(u, v, r, delta);
  }
  std::span<const TrajectoryColumn> columns() const { return {}; }
  int next_mode(double, const Vector&, const Inputs& in) const { return in.mode; }
  void constrain(double, Vector&) const {}
  std::optional<RunResult> check(const Instant<Vector>& from, const Instant<Vector>& to) const;

  const HullModel& model() const { return model_; }

 private:
  const HullModel& model_;
  double max_rudder_;
};

}  // namespace shipman
