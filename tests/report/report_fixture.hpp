#pragma once
// Shared by the plot and HTML report tests: the bundled MARINER predicted once with the
// standard set (every maneuver, pull-outs, reverse spiral and IMO included), and a
// temporary directory removed at the end of a test (support/temp_dir.hpp).

#include <filesystem>
#include <string>

#include "../support/temp_dir.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"

namespace shipman::test {

inline const Prediction& mariner_prediction() {
  static const Prediction p = [] {
    const ShipFile f = load_ship_file(std::filesystem::path(SHIPMAN_SOURCE_DIR) / "data/ships/mariner.toml");
    return predict(f.ship, standard_1965_spec(), PredictionOptions{}, "mariner.toml");
  }();
  return p;
}


}  // namespace shipman::test
