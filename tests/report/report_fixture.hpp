#pragma once
// Shared by the plot and HTML report tests: the bundled MARINER predicted once with the
// standard set (every maneuver, pull-outs, reverse spiral and IMO included), and a
// temporary directory removed at the end of a test.

#include <filesystem>
#include <random>
#include <string>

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

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() / ("shipman-report-test-" + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

}  // namespace shipman::test
