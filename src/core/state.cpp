// The trajectory: the state between samples by cubic Hermite interpolation (docs/model.md
// section 5.3).
#include "shipman/core/state.hpp"

#include <algorithm>

namespace shipman {

std::size_t Trajectory::segment(double t) const {
  // Galloping search back from the end (callers mostly ask about recent times: the
  // spiral's steadiness test looks 10 s back every step), then a binary search in the
  // bracket: the same index as a binary search over all samples, in O(log distance).
  const std::size_t n = samples_.size();
  std::size_t lo = n - 1, hi = n, stride = 1;
  while (lo > 0 && samples_[lo].t > t) {
    hi = lo;
    lo = stride < lo ? lo - stride : 0;
    stride *= 2;
  }
  auto it = std::upper_bound(samples_.begin() + static_cast<std::ptrdiff_t>(lo),
                             samples_.begin() + static_cast<std::ptrdiff_t>(hi), t,
                             [](double value, const Sample& s) { return value < s.t; });
  std::size_t i = static_cast<std::size_t>(it - samples_.begin());
  if (i == 0) return 0;
  if (i >= samples_.size()) return samples_.size() - 2;
  return i - 1;
}

State Trajectory::at(double t) const {
  if (samples_.size() == 1 || t <= samples_.front().t) return samples_.front().x;
  if (t >= samples_.back().t) return samples_.back().x;
  const std::size_t i = segment(t);
  const Sample& a = samples_[i];
  const Sample& b = samples_[i + 1];
  const double h = b.t - a.t;
  const double s = (t - a.t) / h;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  const StateVector xa = a.x.vector(), xb = b.x.vector();
  StateVector out{};
  for (std::size_t k = 0; k < kStateSize; ++k)
    out[k] = h00 * xa[k] + h10 * h * a.xdot[k] + h01 * xb[k] + h11 * h * b.xdot[k];
  return State::from(out);
}

double Trajectory::rudder_at(double t) const {
  if (samples_.size() == 1 || t <= samples_.front().t) return samples_.front().rudder;
  if (t >= samples_.back().t) return samples_.back().rudder;
  const std::size_t i = segment(t);
  const Sample& a = samples_[i];
  const Sample& b = samples_[i + 1];
  const double s = (t - a.t) / (b.t - a.t);
  return a.rudder + s * (b.rudder - a.rudder);
}

}  // namespace shipman
