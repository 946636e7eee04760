#pragma once
/// Time integration of a ship model under a rudder schedule, with events: the one simulator of
/// every maneuver (docs/architecture.md section 3). The model is const; only the simulator's
/// state changes (Drake's Simulator/Context). It integrates any model that declares its state
/// (maneuver/dynamics.hpp): the 3-DOF manoeuvring model of the standard maneuvers, the crash
/// stop's model with the shaft.
///
/// The rudder follows the steering gear's response to orders (RudderSchedule), or a replayed
/// history (replay_rudder), bypassing the gear; a controller orders the rudder from the state
/// between runs (order_rudder). Three integrators: the 1965 classic step, Dormand-Prince 5(4)
/// with dense output and located events, and fixed-step Runge-Kutta 4 whose steps are cut where
/// the model's mode changes: docs/model.md sections 5.1 and 5.2, docs/stopping.md section 5.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "shipman/core/enum_names.hpp"
#include "shipman/core/state.hpp"
#include "shipman/maneuver/dynamics.hpp"
#include "shipman/maneuver/rudder.hpp"
#include "shipman/maneuver/run_result.hpp"

namespace shipman {

enum class IntegratorKind {
  Classic,   ///< the 1965 semi-implicit Euler step, dt = 1 s (integrate/classic_euler.hpp)
  Adaptive,  ///< Dormand-Prince 5(4), error-controlled, dense output, located events
  FixedRk4,  ///< classical Runge-Kutta 4 at `classic_step`; events on the step's cubic Hermite interpolant (the crash stop)
};
/// The names of the `integrator` option (ship file, study file, --integrator). FixedRk4 has
/// none: the crash stop chooses it, no file or option does.
template <>
struct EnumNames<IntegratorKind> {
  static constexpr std::array<EnumName<IntegratorKind>, 2> table{
      {{IntegratorKind::Adaptive, "adaptive"}, {IntegratorKind::Classic, "classic"}}};
};

struct IntegratorOptions {
  IntegratorKind kind = IntegratorKind::Adaptive;
  double classic_step = 1.0;   ///< [s], the step of the classic and fixed-step integrators
  double rel_tol = 1e-9;       ///< adaptive: relative error tolerance per step
  double abs_tol = 1e-9;       ///< adaptive: absolute tolerance (SI units of each state)
  double max_step = 5.0;       ///< adaptive: largest step [s]
};

/// g(t, x): an event happens when g goes from < 0 to >= 0 (a witness function). An event
/// that is a state component reaching a level (`crossing`) leaves the located state with that
/// component at the level exactly.
class Witness {
 public:
  Witness() = default;
  template <class G>
    requires(!std::is_same_v<std::remove_cvref_t<G>, Witness> && std::is_invocable_r_v<double, G, double, const State&>)
  Witness(G g) : g_(std::move(g)) {}  // NOLINT: implicit, a lambda is a witness
  /// The event at which component `index` (< 6) of the state, falling, reaches `level`.
  static Witness falling_to(StateIndex index, double level);

  explicit operator bool() const { return static_cast<bool>(g_); }
  double operator()(double t, const State& x) const { return g_(t, x); }
  /// The component and level the located state takes exactly, for a crossing.
  const std::optional<std::pair<std::size_t, double>>& exact() const { return exact_; }

 private:
  std::function<double(double, const State&)> g_;
  std::optional<std::pair<std::size_t, double>> exact_;
};

/// Checked after each step; true stops the run (e.g. the motion is steady).
using StopCondition = std::function<bool(const Trajectory& trajectory)>;

/// One step as the integrator took it: from (t0, x0) with rates k0 over h to (t0 + h, x1)
/// with rates k1 (the model's mode of the step), for observers that locate something inside it.
template <class Vector>
struct StepView {
  double t0, h;
  const Vector& x0;
  const Vector& k0;
  const Vector& x1;
  const Vector& k1;
};

template <class Model>
class BasicSimulator {
 public:
  using Vector = typename Model::Vector;
  static constexpr std::size_t kStates = Model::kStates;
  using Observer = std::function<void(const StepView<Vector>&)>;

  /// `model` must outlive the simulator.
  BasicSimulator(const Model& model, const SteeringGear& gear, const IntegratorOptions& options);

  /// Starts at t = 0 in state `x0` with the rudder at rest at `rudder0` [rad]; the model's mode
  /// is the one its next_mode gives at (0, x0) from mode 0.
  void reset(const Vector& x0, double rudder0);
  /// Orders the rudder to `command` [rad] now; the gear moves it there.
  void order_rudder(double command);
  /// From now on the rudder angle is `angle(t)` [rad], bypassing the gear (a measured angle
  /// replayed); its rate is taken by a central difference. An empty function returns to the gear.
  void replay_rudder(std::function<double(double t)> angle);
  /// Called after every accepted step of the fixed-step integrator (StepView).
  void observe_steps(Observer observer) { observer_ = std::move(observer); }
  /// Integrates until `t_end` [s], the witness event (located to 1e-10 s by the adaptive
  /// integrator, to 1e-16 of the step on the fixed-step one's interpolant; at the first step
  /// where g >= 0 for the classic one), or `stop`.
  RunResult run_until(double t_end, const Witness& witness = {}, const StopCondition& stop = {});

  double time() const { return t_; }
  State state() const { return State::from(head(x_)); }
  const Vector& full_state() const { return x_; }
  int mode() const { return in_.mode; }
  const RudderSchedule& rudder() const { return rudder_; }
  const Trajectory& trajectory() const { return trajectory_; }
  Trajectory take_trajectory() { return std::move(trajectory_); }

 private:
  static StateVector head(const Vector& x);
  double delta(double t) const { return replay_ ? replay_(t) : rudder_.angle(t); }
  double delta_rate(double t) const;
  Inputs inputs(double t) const { return {delta(t), rudder_.command(), in_.mode, in_.mode_start}; }
  void record();
  void record(const Vector& rates, const double* columns);
  /// record() with the rates already known (the classic step's).
  void record(const std::array<double, 3>& accelerations, const std::array<double, 3>& pose);
  RunResult run_classic(double t_end, const Witness& witness, const StopCondition& stop);
  RunResult run_adaptive(double t_end, const Witness& witness, const StopCondition& stop);
  RunResult run_fixed(double t_end, const Witness& witness, const StopCondition& stop);
  Vector rk4(double h, const Vector& k1) const;

  const Model& model_;
  SteeringGear gear_;
  IntegratorOptions options_;
  RudderSchedule rudder_;
  std::function<double(double)> replay_;
  Observer observer_;
  double t_ = 0;
  Vector x_{};
  Inputs in_;
  Vector k_{};                  // fixed-step: the rates at (t_, x_) in the current mode
  std::vector<double> columns_;  // scratch for the model's further columns
  Trajectory trajectory_;
};

namespace detail {
struct HullDynamicsHolder {
  HullDynamics dynamics;
};
}  // namespace detail

/// The simulator of the standard maneuvers: the 3-DOF manoeuvring model of a HullModel.
class Simulator : private detail::HullDynamicsHolder, public BasicSimulator<HullDynamics> {
 public:
  Simulator(const HullModel& model, const SteeringGear& gear, const IntegratorOptions& options)
      : HullDynamicsHolder{HullDynamics(model, gear.max_angle)}, BasicSimulator(dynamics, gear, options) {}
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;
  using BasicSimulator::reset;
  /// Starts at t = 0 in state `x0` with the rudder at rest at `rudder0` [rad].
  void reset(const State& x0, double rudder0) { BasicSimulator::reset(x0.vector(), rudder0); }
};

extern template class BasicSimulator<HullDynamics>;

}  // namespace shipman
