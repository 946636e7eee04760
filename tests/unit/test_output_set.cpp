// The library's output set (shipman/output_set.hpp): the file names and contents that
// `shipman predict -o DIR` writes, produced without the CLI.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../support/reference.hpp"
#include "../support/temp_dir.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/history_csv.hpp"
#include "shipman/io/results_json.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/output_set.hpp"
#include "shipman/report/text_report.hpp"

using namespace shipman;

namespace {

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Prediction small_prediction() {
  const ShipFile f = load_ship_file(test::mariner_path());
  PredictionSpec spec;
  spec.turning_circle_rudders = {units::rad(35.0), units::rad(-20.0)};
  spec.zigzags = {{units::rad(20.0), units::rad(20.0), -1, 300.0}, {units::rad(20.0), units::rad(20.0), -1, 300.0}};
  return predict(f.ship, spec, classic_1965_options());
}

}  // namespace

TEST(OutputSet, NamesEachMeasuredRunOnceInReportOrder) {
  const Prediction p = small_prediction();
  std::vector<std::string> names;
  for (const auto& f : prediction_text_outputs(p)) names.push_back(f.name);
  // The same zig-zag twice gets _2; the turning circles are tagged with the signed rudder.
  EXPECT_EQ(names, (std::vector<std::string>{"report.txt", "results.json", "turning_+35.0.csv", "turning_-20.0.csv",
                                             "zigzag_20_20_starboard.csv", "zigzag_20_20_starboard_2.csv"}));
}

TEST(OutputSet, WritesTheSameBytesAsTheWritersThemselves) {
  const Prediction p = small_prediction();
  const test::TempDir dir;
  const auto written = write_text_outputs(p, dir.path / "out");
  ASSERT_EQ(written.size(), 6u);
  EXPECT_EQ(read(dir.path / "out" / "report.txt"), text_report(p));
  EXPECT_EQ(read(dir.path / "out" / "results.json"), results_json(p).dump(1) + "\n");
  EXPECT_EQ(read(dir.path / "out" / "turning_-20.0.csv"), history_csv(p.turning_circles[1].run.trajectory));
  EXPECT_EQ(read(dir.path / "out" / "zigzag_20_20_starboard_2.csv"), history_csv(p.zigzags[1].run.trajectory));
}

TEST(OutputSet, AFileInADirectorysPlaceFailsTheSetAndReplacesNothing) {
  const Prediction p = small_prediction();
  const test::TempDir dir;
  write_text_outputs(p, dir.path);
  const std::string before = read(dir.path / "report.txt");
  std::filesystem::remove(dir.path / "zigzag_20_20_starboard.csv");
  std::filesystem::create_directory(dir.path / "zigzag_20_20_starboard.csv");
  std::ofstream(dir.path / "report.txt") << "previous";
  EXPECT_THROW(write_text_outputs(p, dir.path), OutputError);
  EXPECT_EQ(read(dir.path / "report.txt"), "previous");
  EXPECT_NE(before, "previous");
}
