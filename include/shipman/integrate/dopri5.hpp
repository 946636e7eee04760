#pragma once
/// Adaptive Dormand-Prince 5(4) with dense output (Boost.Odeint), behind a small
/// interface that knows only x' = f(t, x). Odeint stays a private dependency.

#include <functional>
#include <memory>
#include <utility>

#include "shipman/core/state.hpp"

namespace shipman {

class DenseDopri5 {
 public:
  /// dx/dt = f(x, t): fills `dxdt`.
  using System = std::function<void(const StateVector& x, StateVector& dxdt, double t)>;

  /// Error tolerances per component (|err| <= abs_tol + rel_tol |x|); `max_step` [s] > 0
  /// bounds the step so that recorded histories keep a useful resolution.
  DenseDopri5(double abs_tol, double rel_tol, double max_step);
  ~DenseDopri5();
  DenseDopri5(DenseDopri5&&) noexcept;
  DenseDopri5& operator=(DenseDopri5&&) noexcept;

  /// Starts (or restarts, after a discontinuity) at (t, x) with trial step dt.
  void initialize(const StateVector& x, double t, double dt);
  /// One accepted step; returns the interval (t_before, t_after) it covers.
  std::pair<double, double> do_step(const System& f);
  /// Dense output inside the last step (fourth order).
  StateVector state_at(double t) const;
  const StateVector& current_state() const;
  double current_time() const;
  double current_time_step() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shipman
