// The crash stop on the simulator (docs/stopping.md section 5).
#include "shipman/stopping/crash_stop.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "shipman/integrate/hermite.hpp"
#include "../maneuver/simulator_impl.hpp"

namespace shipman {

// The model with external linkage: its simulator is instantiated here, explicitly, and the
// instantiation's members must not be internal (unused-function warnings).
namespace crash_stop_detail {

constexpr TrajectoryColumn kColumns[kCrashStopColumns] = {
    {"revolutions_rev_s"}, {"track_m"}, {"thrust_N"}, {"torque_N_m"}, {"engine_torque_N_m"},
    {"resistance_N"},      {"blend"},   {"pitch_angle_rad"},          {"engine_phase"}};

/// The stopping model (docs/stopping.md section 4) as the simulator sees it: its 8 states, the
/// engine's phase as its mode, the commanded revolutions as a state it imposes, and its forces
/// as trajectory columns.
class StopDynamics {
 public:
  static constexpr std::size_t kStates = kStopStateSize;
  using Vector = StoppingState;

  explicit StopDynamics(const StoppingModel& model)
      : model_(model),
        engine_(model.data().engine),
        imposed_(engine_.kind == EngineKind::Revolutions && !(engine_.revolutions.time_constant > 0)) {}

  Vector rates(double t, const Vector& x, const Inputs& in, double* columns) const {
    if (!columns) return model_.rates(t, x, in.rudder, EnginePhase(in.mode));
    StoppingForces f;
    const Vector k = model_.rates(t, x, in.rudder, EnginePhase(in.mode), &f);
    columns[kColumnRevolutions] = x[kStopN];
    columns[kColumnTrack] = x[kStopTrack];
    columns[kColumnThrust] = f.thrust;
    columns[kColumnTorque] = f.torque;
    columns[kColumnEngineTorque] = f.engine_torque;
    columns[kColumnResistance] = f.resistance;
    columns[kColumnBlend] = f.blend;
    columns[kColumnPitchAngle] = f.pitch_angle;
    columns[kColumnEnginePhase] = in.mode;
    return k;
  }
  std::span<const TrajectoryColumn> columns() const { return kColumns; }
  /// The engine's phase after a step that ended at (t, x) (docs/stopping.md section 3).
  int next_mode(double t, const Vector& x, const Inputs& in) const {
    return static_cast<int>(
        next_engine_phase(engine_, model_.approach(), EnginePhase(in.mode), in.mode_start, t, x[kStopN]));
  }
  /// Commanded revolutions without a lag are imposed, not integrated.
  void constrain(double t, Vector& x) const {
    if (imposed_) x[kStopN] = commanded_revolutions(engine_.revolutions, model_.approach().revolutions, t).n;
  }
  std::optional<RunResult> check(const Instant<Vector>& from, const Instant<Vector>& to) const {
    if (simulator_detail::finite(to.x)) return std::nullopt;
    std::ostringstream msg;
    msg << "the crash stop diverged at t = " << from.t << " s (u = " << from.x[kStopU]
        << " m/s, n = " << from.x[kStopN] * 60
        << " rpm): a state became non-finite; check the [stopping] engine data (shaft inertia, torques) and the "
           "propeller coefficients";
    return RunResult{RunStatus::Diverged, from.t, msg.str()};
  }

 private:
  const StoppingModel& model_;
  const StoppingEngine& engine_;
  bool imposed_;
};

}  // namespace crash_stop_detail

using crash_stop_detail::StopDynamics;
template class BasicSimulator<StopDynamics>;

namespace {

/// The measures of a run that ended at u = 0 (the trajectory's last sample).
void measure_stop(const Trajectory& tr, const State& initial, CrashStopMeasures& m) {
  const Sample& end = tr.back();
  m.stopped = true;
  m.time_to_stop = end.t;
  m.track_reach = tr.column(tr.size() - 1, kColumnTrack);
  m.head_reach = end.x.x0 - initial.x0;
  m.lateral_deviation = end.x.y0 - initial.y0;
  m.largest_lateral_deviation = 0;
  for (const Sample& s : tr.samples())
    m.largest_lateral_deviation = std::max(m.largest_lateral_deviation, std::abs(s.x.y0 - initial.y0));
  m.heading_change = end.x.psi - initial.psi;
}

}  // namespace

EnginePhase engine_phase_at(const Trajectory& trajectory, std::size_t i) {
  return EnginePhase(static_cast<int>(trajectory.column(i, kColumnEnginePhase)));
}

double crash_stop_time_step(const StoppingModel& model, const CrashStopOptions& options) {
  if (options.time_step > 0) return options.time_step;
  return std::clamp(model.length() / model.approach_speed() / 200, 0.005, 0.5);
}

CrashStopRun run_crash_stop(const StoppingModel& model, const State& initial, double initial_rudder,
                            const SteeringGear& gear, const CrashStopOptions& options) {
  CrashStopRun run;
  run.time_step = crash_stop_time_step(model, options);
  const double t_max = options.time_limit > 0 ? options.time_limit : model.data().time_limit;
  auto& m = run.measures;
  m.approach_revolutions = model.approach().revolutions;
  m.approach_torque = model.approach().torque;
  m.approach_power = model.approach().power();

  const StopDynamics dynamics(model);
  IntegratorOptions integrator;
  integrator.kind = IntegratorKind::FixedRk4;
  integrator.classic_step = run.time_step;
  BasicSimulator<StopDynamics> sim(dynamics, gear, integrator);
  sim.reset({initial.u, initial.v, initial.r, initial.psi, initial.x0, initial.y0, m.approach_revolutions, 0},
            initial_rudder);
  sim.order_rudder(model.data().rudder);
  // The shaft reversal: where n first crosses zero, on the step's interpolant (bisection).
  sim.observe_steps([&m](const StepView<StoppingState>& s) {
    if (m.shaft_reversal_time || !(s.x0[kStopN] > 0 && s.x1[kStopN] <= 0)) return;
    const double h = s.h;
    double lo = 0, hi = 1;
    for (int i = 0; i < 60; ++i) {
      const double f = 0.5 * (lo + hi);
      (hermite(s.x0[kStopN], s.x1[kStopN], s.k0[kStopN], s.k1[kStopN], h, f) > 0 ? lo : hi) = f;
    }
    m.shaft_reversal_time = s.t0 + h * 0.5 * (lo + hi);
  });
  run.result = sim.run_until(t_max, Witness::falling_to(kU, 0.0));
  run.trajectory = sim.take_trajectory();
  if (run.result.status == RunStatus::EventReached) {
    measure_stop(run.trajectory, initial, m);
  } else if (run.result.status == RunStatus::TimeLimit) {
    std::ostringstream msg;
    msg << "the ship was still making " << sim.full_state()[kStopU] << " m/s ahead after " << t_max
        << " s of full astern (stopping.time_limit): the astern thrust is too weak to stop it in that time (check "
           "[stopping.engine]: astern power, torque limit, reversal; or raise stopping.time_limit)";
    run.result.message = msg.str();
  }
  return run;
}

CrashStopRun run_crash_stop(const ManeuverContext& ctx, const StoppingData& data, const CrashStopOptions& options) {
  const StoppingModel model(*ctx.model, data);
  return run_crash_stop(model, ctx.initial, ctx.initial_rudder, ctx.gear, options);
}

}  // namespace shipman
