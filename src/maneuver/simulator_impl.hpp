#pragma once
/// The definitions of BasicSimulator (shipman/maneuver/simulator.hpp), private to the library,
/// for the source file that instantiates it for a model: src/maneuver/simulator.cpp for
/// HullDynamics, src/stopping/crash_stop.cpp for the stop's model. Other code includes
/// simulator.hpp only. The integrators: run_classic docs/model.md section 5.1, run_adaptive
/// section 5.2, run_fixed docs/stopping.md section 5.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shipman/integrate/classic_euler.hpp"
#include "shipman/integrate/dopri5.hpp"
#include "shipman/integrate/hermite.hpp"
#include "shipman/maneuver/simulator.hpp"

namespace shipman {

namespace simulator_detail {

template <std::size_t N>
std::array<double, N> axpy(const std::array<double, N>& x, double h, const std::array<double, N>& k) {
  std::array<double, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + h * k[i];
  return out;
}

template <std::size_t N>
bool finite(const std::array<double, N>& x) {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace simulator_detail

template <class Model>
BasicSimulator<Model>::BasicSimulator(const Model& model, const SteeringGear& gear, const IntegratorOptions& options)
    : model_(model), gear_(gear), options_(options), rudder_(gear, 0.0) {}

template <class Model>
StateVector BasicSimulator<Model>::head(const Vector& x) {
  if constexpr (kStates == kStateSize) {
    return x;
  } else {
    StateVector h;
    std::copy_n(x.begin(), kStateSize, h.begin());
    return h;
  }
}

template <class Model>
void BasicSimulator<Model>::reset(const Vector& x0, double rudder0) {
  t_ = 0;
  x_ = x0;
  rudder_ = RudderSchedule(gear_, rudder0);
  in_ = Inputs{delta(0), rudder0, 0, 0};
  in_.mode = model_.next_mode(0, x_, in_);
  trajectory_.set_columns(model_.columns());
  columns_.assign(model_.columns().size(), 0.0);
  record();
}

template <class Model>
void BasicSimulator<Model>::order_rudder(double command) {
  rudder_.order(t_, command);
}

template <class Model>
void BasicSimulator<Model>::replay_rudder(std::function<double(double)> angle) {
  replay_ = std::move(angle);
  k_ = model_.rates(t_, x_, inputs(t_), nullptr);
}

template <class Model>
double BasicSimulator<Model>::delta_rate(double t) const {
  if (!replay_) return rudder_.rate(t);
  constexpr double e = 1e-6;  // [s]
  return (replay_(t + e) - replay_(std::max(t - e, 0.0))) / (t + e - std::max(t - e, 0.0));
}

template <class Model>
void BasicSimulator<Model>::record() {
  k_ = model_.rates(t_, x_, inputs(t_), columns_.data());
  record(k_, columns_.data());
}

template <class Model>
void BasicSimulator<Model>::record(const Vector& rates, const double* columns) {
  Sample s;
  s.t = t_;
  s.x = State::from(head(x_));
  s.rudder = delta(t_);
  s.rudder_rate = delta_rate(t_);
  s.xdot = head(rates);
  trajectory_.push(s, {columns, columns_.size()});
}

template <class Model>
void BasicSimulator<Model>::record(const std::array<double, 3>& a, const std::array<double, 3>& p) {
  Sample s;
  s.t = t_;
  s.x = State::from(head(x_));
  s.rudder = delta(t_);
  s.rudder_rate = delta_rate(t_);
  s.xdot = {a[0], a[1], a[2], p[0], p[1], p[2]};
  trajectory_.push(s);
}

template <class Model>
RunResult BasicSimulator<Model>::run_until(double t_end, const Witness& witness, const StopCondition& stop) {
  RunResult r = options_.kind == IntegratorKind::Classic    ? run_classic(t_end, witness, stop)
                : options_.kind == IntegratorKind::FixedRk4 ? run_fixed(t_end, witness, stop)
                                                            : run_adaptive(t_end, witness, stop);
  r.outcome = r.status == RunStatus::Diverged    ? Outcome::Failed
              : r.status == RunStatus::TimeLimit ? Outcome::TimeLimited
                                                 : Outcome::Completed;
  return r;
}

template <class Model>
RunResult BasicSimulator<Model>::run_classic(double t_end, const Witness& witness, const StopCondition& stop) {
  if constexpr (!requires(const Model& m) { m.accelerations(0.0, 0.0, 0.0, 0.0); } || kStates != kStateSize) {
    throw std::invalid_argument("the classic (1965) step is defined for the 3-DOF manoeuvring model only");
  } else {
    const double dt = options_.classic_step;
    double g_prev = witness ? witness(t_, state()) : 0.0;
    while (t_ < t_end - 1e-9) {
      const double delta_end = delta(t_ + dt);
      // The sample recorded at t_ holds the accelerations at x_ with the rudder of t_; when
      // the rudder at the end of the step is the same (it is at rest most of the time),
      // they are exactly the ones this step needs: the same function of the same inputs.
      const Sample* last = trajectory_.empty() ? nullptr : &trajectory_.back();
      const bool reuse = last && last->t == t_ && last->rudder == delta_end;
      std::array<double, 3> pose;
      const StateVector next = classic_euler_step(x_, dt, [&](double u, double v, double r) {
        if (reuse) return std::array<double, 3>{last->xdot[kU], last->xdot[kV], last->xdot[kR]};
        return model_.accelerations(u, v, r, delta_end);
      }, &pose);
      if (auto failure = model_.check({t_, x_, delta(t_)}, {t_ + dt, next, delta_end})) return *failure;
      t_ += dt;
      x_ = next;
      // The sample's rates, as record() would compute them: the accelerations at the new
      // state with the rudder of the new time (= delta_end), and the step's pose rates.
      record(model_.accelerations(next[kU], next[kV], next[kR], delta_end), pose);
      if (witness) {
        const double g = witness(t_, state());
        if (g_prev < 0 && g >= 0) return {RunStatus::EventReached, t_, {}};
        g_prev = g;
      }
      if (stop && stop(trajectory_)) return {RunStatus::ConditionMet, t_, {}};
    }
    return {RunStatus::TimeLimit, t_, {}};
  }
}

template <class Model>
RunResult BasicSimulator<Model>::run_adaptive(double t_end, const Witness& witness, const StopCondition& stop) {
  BasicDenseDopri5<kStates> stepper(options_.abs_tol, options_.rel_tol, options_.max_step);
  const typename BasicDenseDopri5<kStates>::System system = [&](const Vector& x, Vector& dxdt, double t) {
    dxdt = model_.rates(t, x, inputs(t), nullptr);
  };
  double g_prev = witness ? witness(t_, state()) : 0.0;
  bool initialize = true;
  double dt_next = std::min(1.0, options_.max_step);
  while (t_ < t_end - 1e-9) {
    // Land exactly on the next discontinuity of the rudder's motion and on t_end.
    double limit = t_end;
    if (!replay_)
      if (auto b = rudder_.next_breakpoint(t_ + 1e-12)) limit = std::min(limit, *b);
    if (initialize || t_ + dt_next > limit) {
      stepper.initialize(x_, t_, std::min(dt_next, limit - t_));
      initialize = false;
    }
    const auto [t0, t1] = stepper.do_step(system);
    dt_next = stepper.current_time_step();
    Vector x1 = stepper.current_state();
    double t_new = t1;
    if (std::abs(t1 - limit) < 1e-9) {  // arrived at the breakpoint: restart cleanly there
      t_new = limit;
      initialize = true;
    }
    if (auto failure = model_.check({t_, x_, delta(t_)}, {t_new, x1, delta(t_new)})) return *failure;
    if (witness) {
      const double g1 = witness(t_new, State::from(head(x1)));
      if (g_prev < 0 && g1 >= 0) {
        // Locate the crossing on the dense output (Illinois false position).
        double a = t0, b = t1, ga = g_prev, gb = g1;
        int side = 0;
        for (int i = 0; i < 100 && b - a > 1e-10; ++i) {
          const double m = (a * gb - b * ga) / (gb - ga);
          const double gm = witness(m, State::from(head(stepper.state_at(m))));
          if (gm >= 0) {
            b = m;
            gb = gm;
            if (side == -1) ga *= 0.5;
            side = -1;
          } else {
            a = m;
            ga = gm;
            if (side == 1) gb *= 0.5;
            side = 1;
          }
        }
        t_ = b;
        x_ = stepper.state_at(b);
        if (const auto& exact = witness.exact()) x_[exact->first] = exact->second;
        record();
        return {RunStatus::EventReached, t_, {}};
      }
      g_prev = g1;
    }
    t_ = t_new;
    x_ = x1;
    const int mode = model_.next_mode(t_, x_, in_);
    if (mode != in_.mode) {  // a discontinuity of the model: restart there
      in_.mode = mode;
      in_.mode_start = t_;
      initialize = true;
    }
    record();
    if (stop && stop(trajectory_)) return {RunStatus::ConditionMet, t_, {}};
  }
  return {RunStatus::TimeLimit, t_, {}};
}

template <class Model>
typename BasicSimulator<Model>::Vector BasicSimulator<Model>::rk4(double h, const Vector& k1) const {
  using simulator_detail::axpy;
  const Vector k2 = model_.rates(t_ + h / 2, axpy(x_, h / 2, k1), inputs(t_ + h / 2), nullptr);
  const Vector k3 = model_.rates(t_ + h / 2, axpy(x_, h / 2, k2), inputs(t_ + h / 2), nullptr);
  const Vector k4 = model_.rates(t_ + h, axpy(x_, h, k3), inputs(t_ + h), nullptr);
  Vector out;
  for (std::size_t i = 0; i < kStates; ++i) out[i] = x_[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  model_.constrain(t_ + h, out);
  return out;
}

template <class Model>
RunResult BasicSimulator<Model>::run_fixed(double t_end, const Witness& witness, const StopCondition& stop) {
  const double dt = options_.classic_step;
  double g_prev = witness ? witness(t_, state()) : 0.0;
  while (t_ < t_end) {
    double h = std::min(dt, t_end - t_);
    Vector next = rk4(h, k_);
    // A mode that changes inside the step: the step is cut to end where it changes (on the
    // step's interpolant), so that the change is not delayed to the step's end.
    if (simulator_detail::finite(next) && model_.next_mode(t_ + h, next, in_) != in_.mode) {
      const Vector end_rates = model_.rates(t_ + h, next, inputs(t_ + h), nullptr);
      double lo = 0, hi = 1;
      for (int i = 0; i < 50; ++i) {
        const double s = 0.5 * (lo + hi);
        (model_.next_mode(t_ + s * h, hermite(x_, next, k_, end_rates, h, s), in_) != in_.mode ? hi : lo) = s;
      }
      if (hi * h > 1e-9 && hi < 1 - 1e-12) {
        h *= hi;
        next = rk4(h, k_);
      }
    }
    if (auto failure = model_.check({t_, x_, delta(t_)}, {t_ + h, next, delta(t_ + h)})) return *failure;
    const Vector next_rates = model_.rates(t_ + h, next, inputs(t_ + h), columns_.data());
    if (observer_) observer_({t_, h, x_, k_, next, next_rates});
    if (witness) {
      const double g1 = witness(t_ + h, State::from(head(next)));
      if (g_prev < 0 && g1 >= 0) {
        // Locate the crossing on the step's interpolant (bisection to the last bit).
        double lo = 0, hi = 1;
        for (int i = 0; i < 60; ++i) {
          const double s = 0.5 * (lo + hi);
          (witness(t_ + s * h, State::from(head(hermite(x_, next, k_, next_rates, h, s)))) < 0 ? lo : hi) = s;
        }
        const double s = 0.5 * (lo + hi);
        Vector end = hermite(x_, next, k_, next_rates, h, s);
        if (const auto& exact = witness.exact()) end[exact->first] = exact->second;
        t_ = t_ + s * h;
        x_ = end;
        record();
        return {RunStatus::EventReached, t_, {}};
      }
      g_prev = g1;
    }
    t_ += h;
    x_ = next;
    const int mode = model_.next_mode(t_, x_, in_);
    if (mode != in_.mode) {
      in_.mode = mode;
      in_.mode_start = t_;
      record();
    } else {
      k_ = next_rates;
      record(k_, columns_.data());
    }
    if (stop && stop(trajectory_)) return {RunStatus::ConditionMet, t_, {}};
  }
  return {RunStatus::TimeLimit, t_, {}};
}

}  // namespace shipman
