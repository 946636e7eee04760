// Study plots and report.html (issue 11, item 12): measures against the swept inputs with
// the IMO limit, overlays coloured by an input, the colour scale, the study's report.html.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "shipman/report/figure.hpp"
#include "shipman/study/study.hpp"
#include "shipman/study/study_plots.hpp"

namespace shipman {
namespace {
namespace fs = std::filesystem;

const fs::path kShips = fs::path(SHIPMAN_SOURCE_DIR) / "data" / "ships";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("shipman-study-plots-" + std::to_string(::getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { if (!std::getenv("KEEP")) fs::remove_all(path); }
};

/// The series of an SVG's metadata (legend, colour), without the IMO limit's.
std::vector<std::pair<std::string, std::string>> svg_series(const std::string& svg) {
  std::vector<std::pair<std::string, std::string>> out;
  const std::regex series(R"re(<series legend="([^"]*)" color="(#[0-9a-f]{6})")re");
  for (std::sregex_iterator it(svg.begin(), svg.end(), series), end; it != end; ++it)
    if ((*it)[1].str().rfind("IMO", 0) != 0) out.emplace_back((*it)[1], (*it)[2]);
  return out;
}

std::string fmt_name(double rate, double n);

/// A grid of `rates` x `nrdot` cases with made-up measures: the tactical diameter grows
/// with NRDOT and falls with the rate; the IMO value and its limit as the study gives them.
StudyResults grid(const std::vector<double>& rates, const std::vector<double>& nrdot) {
  StudyResults r;
  r.title = "grid";
  r.kind = "grid";
  r.coefficient_scale = 1e-5;
  r.length = 160;
  for (double rate : rates)
    for (double n : nrdot) {
      CaseResult c;
      c.index = r.cases.size();
      c.name = fmt_name(rate, n);
      c.role = CaseRole::Grid;
      c.status = "ok";
      c.inputs = {{"steering.rate", std::to_string(rate) + " deg/s", rate, "deg/s"}, {"coefficients.NRDOT", std::to_string(n), n, ""}};
      const double td = 700 + 2 * n - 10 * rate;
      c.metrics = {{"turn_+35_tactical_diameter_m", td},
                   {"imo_turning_ability_port_tactical_diameter_value", td / r.length},
                   {"imo_turning_ability_port_tactical_diameter_limit", 5.0}};
      r.cases.push_back(std::move(c));
    }
  r.total_cases = r.cases.size();
  return r;
}
std::string fmt_name(double rate, double n) { return "rate=" + std::to_string(rate) + ", NRDOT=" + std::to_string(n); }

TEST(StudyPlots, MeasuresAgainstEachSweptInputWithTheImoLimit) {
  TempDir dir;
  const StudyResults r = grid({1, 2, 3, 4}, {73.1, 82.9, 92.7});
  const StudyPlots plots = write_study_plots(r, dir.path, {"svg"});
  ASSERT_EQ(plots.problem, "");
  const fs::path td = dir.path / "plots" / "input_steering.rate__turn_+35_tactical_diameter_m.svg";
  ASSERT_TRUE(fs::exists(td));
  // One line per NRDOT, coloured by NRDOT on the scale: its ends for the smallest and largest.
  const auto series = svg_series(read(td));
  ASSERT_EQ(series.size(), 3u);
  EXPECT_EQ(series[0].first, "NRDOT=73.1");
  EXPECT_EQ(series[0].second, color_hex(scale_color(0)));
  EXPECT_EQ(series[2].second, color_hex(scale_color(1)));
  // The other way round: one line per rate.
  EXPECT_EQ(svg_series(read(dir.path / "plots" / "input_coefficients.NRDOT__turn_+35_tactical_diameter_m.svg")).size(), 4u);
  // The IMO limit: 5 L on the 35 deg turn's tactical diameter, the criterion's own on its value.
  EXPECT_NE(read(td).find("<series legend=\"IMO limit 5 L (MSC.137(76) 5.2.2)\""), std::string::npos);
  const std::string imo = read(dir.path / "plots" / "input_steering.rate__imo_turning_ability_port_tactical_diameter_value.svg");
  EXPECT_NE(imo.find("<series legend=\"IMO MSC.137(76) limit\""), std::string::npos);
  // report.html: the cases with their inputs as numbers, and every plot linked.
  const std::string html = read(dir.path / "report.html");
  EXPECT_NE(html.find("<section id=\"inputs\">"), std::string::npos);
  EXPECT_NE(html.find("href=\"plots/input_steering.rate__turn_+35_tactical_diameter_m.svg\""), std::string::npos);
  EXPECT_NE(html.find("deg/s"), std::string::npos);
  EXPECT_NE(html.find("<td>92.7</td>"), std::string::npos);
}

TEST(StudyPlots, ManyLinesGetAColourBarAndPngIsInlined) {
  TempDir dir;
  std::vector<double> nrdot;
  for (int k = 0; k < 12; ++k) nrdot.push_back(70 + 2 * k);
  const StudyResults r = grid({1, 2, 3}, nrdot);
  const StudyPlots plots = write_study_plots(r, dir.path, {"svg", "png", "pdf"});
  ASSERT_EQ(plots.problem, "");
  const std::string svg = read(dir.path / "plots" / "input_steering.rate__turn_+35_tactical_diameter_m.svg");
  // 12 lines: no legend entry per line (a colour bar instead), the lines still listed.
  const auto series = svg_series(svg);
  ASSERT_EQ(series.size(), 12u);
  for (const auto& [legend, colour] : series) EXPECT_EQ(legend, "");
  for (const char* ext : {"png", "pdf"})
    EXPECT_GT(fs::file_size(dir.path / "plots" / (std::string("input_steering.rate__turn_+35_tactical_diameter_m.") + ext)), 1000u);
  EXPECT_NE(read(dir.path / "report.html").find("data:image/png;base64,"), std::string::npos);
}

TEST(StudyPlots, ColourScaleRunsFromDarkToLightWithinThePalette) {
  EXPECT_EQ(scale_color(0), kScaleColor0);
  EXPECT_EQ(scale_color(1), kScaleColor0 + kScaleColors - 1);
  EXPECT_EQ(scale_color(-3), scale_color(0));
  EXPECT_EQ(scale_color(NAN), scale_color(0));
  EXPECT_EQ(plot_palette().size(), static_cast<std::size_t>(kScaleColor0 + kScaleColors));
  auto lightness = [](int i) {
    const PlotColor c = plot_palette()[static_cast<std::size_t>(i)];
    return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
  };
  for (int k = 1; k < kScaleColors; ++k) EXPECT_GE(lightness(kScaleColor0 + k), lightness(kScaleColor0 + k - 1) - 1e-9);
  EXPECT_LT(lightness(scale_color(1)), 215);  // the palest step still shows on white
}

TEST(StudyPlots, OverlaysAreColouredByTheSweptInput) {
  TempDir dir;
  const Study s = parse_study(R"(
[study]
title = "rates"
base = "mariner.toml"
[maneuvers]
turning_parameter_rudder_deg = [35]
imo = false
[[maneuvers.zigzag]]
rudder_deg = 20.0
heading_deg = 20.0
duration_s = 200
[[grid]]
key = "steering.rate"
values = ["1 deg/s", "2 deg/s", "4 deg/s"]
)",
                              "rates.toml", kShips);
  StudyRunOptions options;
  options.keep_predictions = true;
  const StudyResults r = run_study(s, options);
  const StudyPlots plots = write_study_plots(r, dir.path, {"svg"});
  ASSERT_EQ(plots.problem, "");
  const auto series = svg_series(read(dir.path / "plots" / "zigzag_20_20_starboard.svg"));
  ASSERT_GE(series.size(), 3u);
  // rate 1, 2, 4 deg/s: t = 0, 1/3, 1 on the scale.
  std::vector<std::string> colours;
  for (const auto& [legend, colour] : series)
    if (std::find(colours.begin(), colours.end(), colour) == colours.end()) colours.push_back(colour);
  ASSERT_EQ(colours.size(), 3u);
  EXPECT_EQ(colours[0], color_hex(scale_color(0)));
  EXPECT_EQ(colours[1], color_hex(scale_color(1.0 / 3)));
  EXPECT_EQ(colours[2], color_hex(scale_color(1)));
}

}  // namespace
}  // namespace shipman
