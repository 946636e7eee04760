#pragma once
// The extent of a figure's data (axis ranges, the SVG metadata's series extents); private.

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace shipman {

/// The smallest interval holding every finite value added; empty until one is.
struct ValueRange {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void add(const std::vector<double>& v) {
    for (double x : v) add(x);
  }
  bool valid() const { return lo <= hi; }
  /// Widened by `fraction` of its span each side; never degenerate.
  std::pair<double, double> padded(double fraction) const {
    if (!valid()) return {0, 1};
    double a = lo, b = hi;
    if (b - a < 1e-12 * std::max(1.0, std::abs(a))) {
      const double h = std::max(1.0, std::abs(a) * 0.1);
      a -= h;
      b += h;
    }
    const double pad = (b - a) * fraction;
    return {a - pad, b + pad};
  }
};

}  // namespace shipman
