#include "shipman/prediction/results.hpp"

namespace shipman {

HullModel prediction_model(const Prediction& p) {
  return hull_model(p.ship, p.coefficients);
}

std::vector<std::pair<std::size_t, std::size_t>> opposite_pull_outs(const std::vector<PullOutResult>& pull_outs) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < pull_outs.size(); ++i)
    for (std::size_t k = i + 1; k < pull_outs.size(); ++k)
      if (pull_outs[i].run.rudder * pull_outs[k].run.rudder < 0 && pull_outs[i].run.result.ok() &&
          pull_outs[k].run.result.ok())
        pairs.emplace_back(i, k);
  return pairs;
}

}  // namespace shipman
