// Linear stability on a straight course (docs/model.md section 7, the report's (9), (24), (25)).
#include "shipman/analysis/stability.hpp"

#include <cmath>

namespace shipman {

Stability linear_stability(const Coefficients& c, double length, double approach_speed,
                           double neutral_rudder) {
  using enum Coef;
  Stability s;
  s.C = c[YV] * c[NR] - c[NV] * c[YR];
  s.A = c[YVDOT] * c[NRDOT] - c[YRDOT] * c[NVDOT];
  s.B = -(c[YVDOT] * c[NR]) - c[NRDOT] * c[YV] + c[YRDOT] * c[NV] + c[NVDOT] * c[YR];
  const double disc = s.B * s.B - 4 * s.A * s.C;
  if (disc >= 0) {
    const double root = std::sqrt(disc);
    s.sigma1 = (-s.B + root) / (2 * s.A);
    s.sigma2 = (-s.B - root) / (2 * s.A);
  } else {
    s.complex_roots = true;
    s.sigma1 = s.sigma2 = -s.B / (2 * s.A);
    s.sigma_imag = std::sqrt(-disc) / (2 * s.A);
  }
  s.sigma3 = c[XU] / c[XUDOT];
  s.r_delta_slope = (c[NV] * c[YD] - c[YV] * c[ND]) / s.C * approach_speed / length;
  s.neutral_rudder = neutral_rudder;
  return s;
}

}  // namespace shipman
