// The reports and results.json of an MMG ship (the bundled KVLCC2 model): the MMG
// counterparts of the Abkowitz pages (the parameter table, the self-propulsion point),
// distances with decimals for the 7 m model, and the Abkowitz ship's output untouched.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <regex>
#include <string>

#include "shipman/core/units.hpp"
#include "shipman/io/results_json.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/prediction.hpp"
#include "shipman/report/text_report.hpp"

namespace shipman {
namespace {

const std::filesystem::path kShips = std::filesystem::path(SHIPMAN_SOURCE_DIR) / "data/ships";

/// The KVLCC2 model with a 35 deg turning parameter to each side and a 10/10 zig-zag.
const Prediction& kvlcc2() {
  static const Prediction p = [] {
    const ShipFile f = load_ship_file(kShips / "kvlcc2-model.toml");
    PredictionSpec spec;
    spec.turning_parameter_rudders = {units::rad(35)};
    spec.zigzags.push_back(f.maneuvers.zigzags.at(0));
    spec.imo = false;
    return predict(f.ship, spec, PredictionOptions{}, "kvlcc2-model.toml");
  }();
  return p;
}

const Prediction& mariner() {
  static const Prediction p = [] {
    const ShipFile f = load_ship_file(kShips / "mariner.toml");
    PredictionSpec spec;
    spec.turning_parameter_rudders = {units::rad(35)};
    return predict(f.ship, spec, PredictionOptions{}, "mariner.toml");
  }();
  return p;
}

/// The line of `text` that starts (after blanks) with `start`; "" if none.
std::string line_with(const std::string& text, const std::string& start) {
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
    if (line.find(start) != std::string::npos) return line;
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return "";
}

TEST(MmgReport, TextReportHasTheParameterTableInsteadOfTheCoefficients) {
  const std::string r = text_report(kvlcc2());
  EXPECT_NE(r.find("MMG PARAMETERS (INPUT DATA) AND STABILITY ROOTS"), std::string::npos);
  EXPECT_EQ(r.find("COEFFICIENTS (INPUT DATA)"), std::string::npos);
  // The hull column, with the paper's symbols and Table 3's values.
  EXPECT_TRUE(std::regex_search(r, std::regex(R"(Y'_v\s+-0\.315 )"))) << r;
  EXPECT_TRUE(std::regex_search(r, std::regex(R"(N'_vvr\s+-0\.294\n)")));
  EXPECT_TRUE(std::regex_search(r, std::regex(R"(gamma_R-\s+0\.395\n)")));
  EXPECT_TRUE(std::regex_search(r, std::regex(R"(ADDED MASS\s+HULL\s+PROPELLER\s+RUDDER)")));
  EXPECT_NE(r.find("N'_H                N_H / (1/2 RHO L**2 D U**2)"), std::string::npos);
  // The stability roots, from the model's linear derivatives.
  EXPECT_NE(r.find("FROM THE MMG MODEL'S LINEAR DERIVATIVES"), std::string::npos);
  EXPECT_NE(r.find("STABILITY CRITERION = "), std::string::npos);
}

TEST(MmgReport, TextReportShowsTheSelfPropulsionPointAndTheModel) {
  const Prediction& p = kvlcc2();
  const MmgModel model = *prediction_model(p).get_if<MmgModel>();
  const std::string r = text_report(p);
  EXPECT_NE(r.find("MODEL: MMG STANDARD METHOD (YASUKAWA & YOSHIMURA 2015)"), std::string::npos);
  EXPECT_EQ(r.find("FORWARD SPEED U (AS IN 1965)"), std::string::npos);
  EXPECT_NE(r.find("SELF-PROPULSION POINT: THE STRAIGHT COURSE AT U0"), std::string::npos);
  // n_P solved for X = 0 (the file gives none): about 11.85 rev/s (data/ships/kvlcc2-model.toml).
  const double n = model.revolutions();
  EXPECT_NEAR(n, 11.85, 0.01);
  EXPECT_NE(line_with(r, "REVOLUTIONS N_P (SOLVED FOR X = 0) ").find(fmt::format("{:.4f}  REV/SEC", n)), std::string::npos);
  EXPECT_NE(line_with(r, "REVOLUTIONS N_P (SOLVED FOR X = 0 AT U0)").find(fmt::format("{:.1f}  RPM", n * 60)),
            std::string::npos);
  EXPECT_NE(line_with(r, "SURGE FORCE X ON THE STRAIGHT COURSE").find("0.0000  N"), std::string::npos);
  EXPECT_EQ(r.find("REVOLUTIONS (COMPUTED)"), std::string::npos);
}

TEST(MmgReport, DistancesOfTheSevenMetreModelHaveCentimetres) {
  const Prediction& p = kvlcc2();
  const std::string r = text_report(p);
  EXPECT_NE(r.find("(DISTANCES ROUNDED TO 0.01 m;"), std::string::npos);
  const TurningParameters& q = p.turning_parameters.at(0).parameters;
  ASSERT_TRUE(q.tactical_diameter);
  // The 35 deg row, its tactical diameter to the centimetre (about 3 L).
  const std::size_t at = r.find("\n    35.0");
  ASSERT_NE(at, std::string::npos);
  const std::string row = r.substr(at + 1, r.find('\n', at + 1) - at - 1);
  EXPECT_NE(row.find(fmt::format("{:10.2f}", *q.tactical_diameter)), std::string::npos) << row;
  EXPECT_GT(*q.tactical_diameter, 2 * 7.0);
}

TEST(MmgReport, ResultsJsonNamesTheModelAndListsTheParameters) {
  const Prediction& p = kvlcc2();
  const MmgModel model = *prediction_model(p).get_if<MmgModel>();
  const auto j = results_json(p);
  EXPECT_EQ(j["ship"]["model"], "mmg");
  EXPECT_EQ(j["ship"]["coefficients_kind"], "linear_derivatives");
  EXPECT_EQ(j["ship"]["surge_force"], "mmg");
  EXPECT_DOUBLE_EQ(j["ship"]["approach_revolutions_rev_s"].get<double>(), model.revolutions());
  const auto& m = j["mmg"];
  EXPECT_DOUBLE_EQ(m["draft_m"].get<double>(), 0.46);
  EXPECT_DOUBLE_EQ(m["displacement_volume_m3"].get<double>(), 3.27);
  EXPECT_DOUBLE_EQ(m["J_z"].get<double>(), 0.011);
  EXPECT_DOUBLE_EQ(m["hull"]["Y_v"].get<double>(), -0.315);
  EXPECT_DOUBLE_EQ(m["hull"]["R_0"].get<double>(), 0.022);
  EXPECT_EQ(m["propeller"]["K_T"].size(), 3u);
  EXPECT_DOUBLE_EQ(m["propeller"]["K_T"][2].get<double>(), -0.1385);
  EXPECT_DOUBLE_EQ(m["propeller"]["D_P_m"].get<double>(), 0.216);
  EXPECT_DOUBLE_EQ(m["propeller"]["n_P_rev_s"].get<double>(), model.revolutions());
  EXPECT_EQ(m["propeller"]["n_P_solved"], true);
  EXPECT_DOUBLE_EQ(m["rudder"]["A_R_m2"].get<double>(), 0.0539);
  EXPECT_DOUBLE_EQ(m["rudder"]["gamma_R_minus"].get<double>(), 0.395);
  EXPECT_EQ(m["rudder"].size(), 12u);
  const auto& s = j["self_propulsion"];
  EXPECT_DOUBLE_EQ(s["revolutions_rev_s"].get<double>(), model.revolutions());
  EXPECT_EQ(s["solved"], true);
  // Solved for X = 0: the net thrust balances R_0 = 1/2 rho L d U0^2 R'_0.
  const double r0 = 0.5 * 1000 * 7.0 * 0.46 * 1.179 * 1.179 * 0.022;
  EXPECT_NEAR(s["resistance_N"].get<double>(), r0, 1e-9 * r0);
  EXPECT_NEAR(s["net_thrust_N"].get<double>(), r0, 1e-6 * r0);
  EXPECT_NEAR(s["surge_force_N"].get<double>(), 0.0, 1e-6 * r0);
  // The coefficients are the linear derivatives the stability is computed from.
  const Coefficients d = model.linear_derivatives();
  EXPECT_DOUBLE_EQ(j["coefficients"]["YV"].get<double>(), d[Coef::YV]);
  EXPECT_DOUBLE_EQ(j["coefficients"]["NR"].get<double>(), d[Coef::NR]);
  EXPECT_EQ(j["coefficients"].size(), 12u);
}

TEST(MmgReport, AbkowitzShipKeepsItsPages) {
  const Prediction& p = mariner();
  const std::string r = text_report(p);
  EXPECT_EQ(r.find("MMG"), std::string::npos);
  EXPECT_NE(r.find("COEFFICIENTS (INPUT DATA) AND STABILITY ROOTS"), std::string::npos);
  EXPECT_NE(r.find("(DISTANCES ROUNDED TO WHOLE UNITS;"), std::string::npos);
  const auto j = results_json(p);
  EXPECT_EQ(j["ship"]["model"], "abkowitz");
  EXPECT_EQ(j["ship"]["coefficients_kind"], "model");
  EXPECT_TRUE(j["mmg"].is_null());
  EXPECT_TRUE(j["self_propulsion"].is_null());
}

}  // namespace
}  // namespace shipman
