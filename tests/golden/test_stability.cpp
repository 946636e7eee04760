// Golden tests: the report's page 3 (tests/golden/data/stability.csv) from the input
// coefficients (data/mariner_coefficients.csv, the report's page 56), and Table 4
// (data/stability_variants.csv). Tolerance: half a unit of the last printed digit.

#include <gtest/gtest.h>

#include "../support/reference.hpp"
#include "shipman/analysis/stability.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/model/abkowitz.hpp"
#include "shipman/prediction.hpp"

using namespace shipman;
using namespace shipman::test;

namespace {

Coefficients reference_coefficients() {
  Coefficients c;
  for (const auto& row : reference_table("mariner_coefficients.csv"))
    c[*coefficient_from_name(row.at("name"))] = num(row, "value_1e5") * 1e-5;
  return c;
}

std::map<std::string, double> stability_reference() {
  std::map<std::string, double> ref;
  for (const auto& row : reference_table("stability.csv")) ref[row.at("quantity")] = num(row, "value");
  return ref;
}

constexpr double kLength = 528.0 * units::kFoot;
constexpr double kSpeed = 15.0 * units::kKnot;

}  // namespace

TEST(GoldenStability, Page3RootsCriterionAndSlope) {
  const Coefficients c = reference_coefficients();
  const AbkowitzModel model(c, kLength, kSpeed, SpeedScaling::ForwardSpeed);
  const Stability s = linear_stability(c, kLength, kSpeed, model.neutral_rudder());
  const auto ref = stability_reference();
  EXPECT_NEAR(s.C, ref.at("stability_criterion_C"), 0.00005e-5) << "stability.csv stability_criterion_C";
  EXPECT_NEAR(s.sigma1, ref.at("sigma1"), 0.00005) << "stability.csv sigma1";
  EXPECT_NEAR(s.sigma2, ref.at("sigma2"), 0.0005) << "stability.csv sigma2";
  EXPECT_NEAR(s.sigma3, ref.at("sigma3"), 0.00005) << "stability.csv sigma3";
  EXPECT_NEAR(s.r_delta_slope, ref.at("r_delta_slope"), 0.00005) << "stability.csv r_delta_slope";
  EXPECT_NEAR(units::deg(s.neutral_rudder), ref.at("initial_rudder_angle"), 0.05)
      << "stability.csv initial_rudder_angle";
  EXPECT_TRUE(s.stable());
}

TEST(GoldenStability, WithFittedXCoefficientsSigma3WithinTheFitTolerance) {
  // sigma3 = XU / XUDOT: with the fitted XU (within 0.5e-5 of the report's) it stays
  // within 0.5e-5 / XUDOT = 0.0006 of the printed -0.1429.
  const ShipFile f = load_ship_file(mariner_path());
  const auto ref = stability_reference();
  const Prediction p = predict(f.ship, {}, PredictionOptions{});
  EXPECT_NEAR(p.stability.sigma3, ref.at("sigma3"), 0.5e-5 / 840e-5);
  EXPECT_NEAR(p.stability.C, ref.at("stability_criterion_C"), 0.00005e-5);
}

TEST(GoldenStability, Table4VariantsCriterion) {
  // Table 4: C = YV NR - NV YR with YR = Yr - m and NR = Nr - m xG, printed in e-5 to 0.01.
  for (const auto& row : reference_table("stability_variants.csv")) {
    Coefficients c = reference_coefficients();
    c[Coef::YV] = num(row, "YV_1e5") * 1e-5;
    c[Coef::NV] = num(row, "NV_1e5") * 1e-5;
    c[Coef::YR] = num(row, "YR_minus_m_1e5") * 1e-5;
    c[Coef::NR] = num(row, "NR_minus_mxG_1e5") * 1e-5;
    const Stability s = linear_stability(c, kLength, kSpeed, 0);
    // The table's C is printed to 0.01e-5 from derivatives printed to 1e-5: allow 0.01e-5.
    EXPECT_NEAR(s.C * 1e5, num(row, "C_1e5"), 0.01) << "stability_variants.csv (Table 4), " << row.at("variant");
    // The hydrodynamic columns and the mass-corrected ones differ by m' = 798 and m'xG'.
    EXPECT_NEAR(num(row, "YR_hydro_1e5") - num(row, "YR_minus_m_1e5"), 798.0, 1.0) << row.at("variant");
  }
}

TEST(GoldenShipFile, BundledHy5MarinerCarriesTheReferenceSet) {
  // tests/golden/data/mariner_hy5.csv and mariner_hy5_ship.csv: every coefficient (X ones given,
  // not fitted), and the particulars, exactly as typed into data/ships/mariner-hy5.toml.
  const ShipFile f = load_ship_file(std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/mariner-hy5.toml");
  std::size_t compared = 0;
  for (const auto& row : reference_table("mariner_hy5.csv")) {
    const std::string name = row.at("name");
    const auto coef = coefficient_from_name(name);
    ASSERT_TRUE(coef) << "mariner_hy5.csv names an unknown coefficient " << name;
    EXPECT_NEAR(f.ship.model_as<AbkowitzData>()->coefficients[*coef], num(row, "value_1e5") * 1e-5, 1e-12) << "mariner_hy5.csv " << name;
    ++compared;
  }
  EXPECT_EQ(compared, 45u);
  std::map<std::string, Row> ship;
  for (const auto& row : reference_table("mariner_hy5_ship.csv")) ship[row.at("key")] = row;
  EXPECT_NEAR(f.ship.particulars.length_between_perpendiculars, num(ship.at("length_between_perpendiculars"), "value"), 1e-9);
  EXPECT_NEAR(f.ship.approach_speed, num(ship.at("approach_speed"), "value"), 1e-9);
  EXPECT_NEAR(units::deg(f.ship.steering.max_angle), num(ship.at("rudder_limit"), "value"), 1e-9);
  EXPECT_NEAR(units::deg(f.ship.steering.rate), num(ship.at("rudder_rate"), "value"), 1e-9);
  EXPECT_NEAR(*f.ship.iz_prime, num(ship.at("iz_prime"), "value") * 1e-5, 1e-12);
  EXPECT_EQ(f.ship.steering.model, SteeringModel::Servo);
  EXPECT_EQ(f.ship.model_as<AbkowitzData>()->scaling, SpeedScaling::TotalSpeed);
  EXPECT_FALSE(f.ship.model_as<AbkowitzData>()->propulsion) << "mariner_hy5_ship.csv: given X coefficients, no propeller fit";
}

TEST(GoldenShipFile, BundledMarinerCarriesTheReportsInputData) {
  const ShipFile f = load_ship_file(mariner_path());
  for (const auto& row : reference_table("mariner_coefficients.csv")) {
    const std::string name = row.at("name");
    if (name == "XU" || name == "XUU" || name == "XUUU" || name == "X0") continue;  // fitted
    EXPECT_NEAR(f.ship.model_as<AbkowitzData>()->coefficients[*coefficient_from_name(name)], num(row, "value_1e5") * 1e-5, 1e-12)
        << "mariner_coefficients.csv " << name;
  }
  std::map<std::string, double> ship;
  for (const auto& row : reference_table("mariner_ship.csv"))
    if (row.at("key") != "title") ship[row.at("key")] = num(row, "value");
  const auto& pp = f.ship.particulars;
  EXPECT_NEAR(pp.length_between_perpendiculars / units::kFoot, ship.at("length_between_perpendiculars"), 1e-9);
  EXPECT_NEAR(*pp.propeller_diameter / units::kFoot, ship.at("propeller_diameter"), 1e-9);
  EXPECT_NEAR(f.ship.approach_speed / units::kKnot, ship.at("approach_speed"), 1e-9);
  EXPECT_NEAR(units::deg(f.ship.steering.rate), ship.at("rudder_rate"), 1e-9);
  EXPECT_NEAR(f.ship.steering.time_lag, ship.at("rudder_time_lag"), 1e-9);
  EXPECT_NEAR(f.ship.model_as<AbkowitzData>()->propulsion->wake_fraction, ship.at("wake_fraction"), 1e-12);
  EXPECT_NEAR(f.ship.model_as<AbkowitzData>()->propulsion->thrust_deduction, ship.at("thrust_deduction"), 1e-12);
  EXPECT_EQ(f.ship.model_as<AbkowitzData>()->propulsion->plant.torque_exponent, ship.at("power_plant_type"));
  const auto ehp = reference_table("mariner_ehp.csv");
  ASSERT_EQ(f.ship.model_as<AbkowitzData>()->propulsion->speeds.size(), ehp.size());
  for (std::size_t i = 0; i < ehp.size(); ++i) {
    EXPECT_NEAR(f.ship.model_as<AbkowitzData>()->propulsion->speeds[i] / units::kKnot, num(ehp[i], "speed_kn"), 1e-9);
    EXPECT_NEAR(f.ship.model_as<AbkowitzData>()->propulsion->effective_power[i] / units::kHorsepower, num(ehp[i], "ehp_hp"), 1e-9);
  }
  const auto ow = reference_table("mariner_open_water.csv");
  ASSERT_EQ(f.ship.model_as<AbkowitzData>()->propulsion->open_water.J.size(), ow.size());
  for (std::size_t i = 0; i < ow.size(); ++i) {
    EXPECT_EQ(f.ship.model_as<AbkowitzData>()->propulsion->open_water.J[i], num(ow[i], "J"));
    EXPECT_EQ(f.ship.model_as<AbkowitzData>()->propulsion->open_water.KT[i], num(ow[i], "KT"));
    EXPECT_EQ(f.ship.model_as<AbkowitzData>()->propulsion->open_water.KQ[i], num(ow[i], "KQ"));
  }
}
