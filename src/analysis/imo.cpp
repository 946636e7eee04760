#include "shipman/analysis/imo.hpp"

#include <algorithm>

namespace shipman::imo {

double first_overshoot_limit_10_10(double l_over_v) {
  if (l_over_v < 10) return 10.0;
  if (l_over_v >= 30) return 20.0;
  return 5.0 + 0.5 * l_over_v;
}

double second_overshoot_limit_10_10(double l_over_v) {
  if (l_over_v < 10) return 25.0;
  if (l_over_v >= 30) return 40.0;
  return 17.5 + 0.75 * l_over_v;
}

bool Assessment::passes() const {
  return std::all_of(criteria.begin(), criteria.end(),
                     [](const Criterion& c) { return !c.assessed() || c.passes(); });
}

}  // namespace shipman::imo
