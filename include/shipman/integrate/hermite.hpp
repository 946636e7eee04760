#pragma once
/// The cubic Hermite interpolant of a step (the fixed-step integrator's dense output): from the
/// states and rates at both ends of a step of length h, the state at fraction s in [0, 1].
/// Third-order accurate, as the events located on it need (docs/stopping.md section 5; the
/// same interpolant as Trajectory::at, docs/model.md section 5.3).

#include <array>
#include <cstddef>

namespace shipman {

/// One component: y0, y1 the values, d0, d1 the rates at the step's ends.
inline double hermite(double y0, double y1, double d0, double d1, double h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * h * d0 + (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * h * d1;
}

/// Every component.
template <std::size_t N>
std::array<double, N> hermite(const std::array<double, N>& x0, const std::array<double, N>& x1,
                              const std::array<double, N>& d0, const std::array<double, N>& d1, double h, double s) {
  std::array<double, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = hermite(x0[i], x1[i], d0[i], d1[i], h, s);
  return out;
}

}  // namespace shipman
