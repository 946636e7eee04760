#pragma once
/// Adaptive Dormand-Prince 5(4) with dense output (Boost.Odeint; docs/model.md section 5.2),
/// behind a small interface that knows only x' = f(t, x). Odeint stays a private dependency.

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <utility>

#include "shipman/core/state.hpp"

namespace shipman {

/// For a state of N components. Instantiated in src/integrate/dopri5.cpp for the sizes of the
/// models the simulator runs (6: the 3-DOF manoeuvring model; 8: the crash stop's).
template <std::size_t N>
class BasicDenseDopri5 {
 public:
  using Vector = std::array<double, N>;
  /// dx/dt = f(x, t): fills `dxdt`.
  using System = std::function<void(const Vector& x, Vector& dxdt, double t)>;

  /// Error tolerances per component (|err| <= abs_tol + rel_tol |x|); `max_step` [s] > 0
  /// bounds the step so that recorded histories keep a useful resolution.
  BasicDenseDopri5(double abs_tol, double rel_tol, double max_step);
  ~BasicDenseDopri5();
  BasicDenseDopri5(BasicDenseDopri5&&) noexcept;
  BasicDenseDopri5& operator=(BasicDenseDopri5&&) noexcept;

  /// Starts (or restarts, after a discontinuity) at (t, x) with trial step dt.
  void initialize(const Vector& x, double t, double dt);
  /// One accepted step; returns the interval (t_before, t_after) it covers.
  std::pair<double, double> do_step(const System& f);
  /// Dense output inside the last step (fourth order).
  Vector state_at(double t) const;
  const Vector& current_state() const;
  double current_time() const;
  double current_time_step() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

using DenseDopri5 = BasicDenseDopri5<kStateSize>;

extern template class BasicDenseDopri5<6>;
extern template class BasicDenseDopri5<8>;

}  // namespace shipman
