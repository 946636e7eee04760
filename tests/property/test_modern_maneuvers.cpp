// The maneuvers beyond 1965 (issue 5): the IMO assessment, pull-outs, the reverse spiral,
// and the Hy-5 data set in the total-speed convention.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "../support/reference.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"

using namespace shipman;
using units::deg;
using units::rad;

namespace {

ShipData mariner() { return load_ship_file(test::mariner_path()).ship; }

std::string hy5_path() { return std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/mariner-hy5.toml"; }

/// Table 4's hull form `name` (stability_variants.csv): the MARINER with its linear Y and N
/// derivatives replaced.
ShipData table4_variant(const std::string& name) {
  for (const auto& row : test::reference_table("stability_variants.csv")) {
    if (row.at("variant") != name) continue;
    ShipData ship = mariner();
    ship.model_as<AbkowitzData>()->coefficients[Coef::YV] = test::num(row, "YV_1e5") * 1e-5;
    ship.model_as<AbkowitzData>()->coefficients[Coef::NV] = test::num(row, "NV_1e5") * 1e-5;
    ship.model_as<AbkowitzData>()->coefficients[Coef::YR] = test::num(row, "YR_minus_m_1e5") * 1e-5;
    ship.model_as<AbkowitzData>()->coefficients[Coef::NR] = test::num(row, "NR_minus_mxG_1e5") * 1e-5;
    return ship;
  }
  throw std::runtime_error("no variant " + name + " in stability_variants.csv");
}

PredictionSpec pull_outs(double degrees) {
  PredictionSpec spec;
  spec.pull_out_rudders = {rad(degrees), rad(-degrees)};
  return spec;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(Imo, AssessmentUsesTheSameManeuversAsTheReport) {
  PredictionSpec spec;
  spec.imo = true;
  spec.turning_parameter_rudders = {rad(35.0)};
  spec.zigzags = {{rad(20.0), rad(20.0), -1, 550.0}, {rad(10.0), rad(10.0), 1, 550.0}};
  spec.crash_stop = true;
  const Prediction p = predict(mariner(), spec, PredictionOptions{});
  ASSERT_TRUE(p.imo);
  const imo::Assessment& a = p.imo->assessment;
  const double L = p.ship.particulars.length_between_perpendiculars;
  EXPECT_DOUBLE_EQ(a.length, L);
  EXPECT_DOUBLE_EQ(a.speed, p.ship.approach_speed);
  ASSERT_EQ(a.criteria.size(), 13u);
  auto criterion = [&](const std::string& name) {
    for (const auto& c : a.criteria)
      if (c.name == name) return c;
    ADD_FAILURE() << "no criterion " << name;
    return imo::Criterion{};
  };
  // Turning ability: the 35 deg turns of the turning-parameter table (port first). The
  // IMO turns stop at 180 deg, the table's at 450 deg; the adaptive steps near the
  // event differ, hence 1e-6 L (0.2 mm).
  EXPECT_NEAR(*criterion("turning ability, port: advance").value, *p.turning_parameters[0].parameters.advance_90 / L, 1e-6);
  EXPECT_NEAR(*criterion("turning ability, starboard: tactical diameter").value,
              *p.turning_parameters[1].parameters.tactical_diameter / L, 1e-6);
  // The MARINER's tactical diameter (2817 ft on page 4 of the report) exceeds 5 L = 2640 ft.
  EXPECT_FALSE(criterion("turning ability, port: tactical diameter").passes());
  // Zig-zags: the same runs as the report's.
  EXPECT_NEAR(*criterion("20/20 zig-zag, starboard first: first overshoot").value, deg(p.zigzags[0].measures.overshoots[0]), 1e-9);
  EXPECT_NEAR(*criterion("10/10 zig-zag, port first: second overshoot").value, deg(p.zigzags[1].measures.overshoots[1]), 1e-9);
  const double lv = L / p.ship.approach_speed;
  EXPECT_DOUBLE_EQ(criterion("10/10 zig-zag, port first: first overshoot").limit, 5 + 0.5 * lv);
  // Stopping: the crash stop of the MARINER's [stopping] table, the same run as the report's,
  // and the note says what it rests on.
  const auto stop = criterion("stopping ability: track reach");
  ASSERT_TRUE(stop.assessed());
  ASSERT_TRUE(p.crash_stop && p.crash_stop->measures.stopped);
  EXPECT_NEAR(*stop.value, p.crash_stop->measures.track_reach / L, 1e-12);
  EXPECT_NE(stop.note.find("steam turbine"), std::string::npos) << stop.note;
  EXPECT_NE(stop.note.find("B4-70"), std::string::npos) << stop.note;
}

TEST(Imo, InitialTurningDistanceIsTheTrackLengthAtTenDegrees) {
  PredictionSpec spec;
  spec.imo = true;
  const Prediction p = predict(mariner(), spec, PredictionOptions{});
  ASSERT_EQ(p.imo->initial.size(), 2u);
  for (const auto& r : p.imo->initial) {
    ASSERT_TRUE(r.measures.time && r.measures.distance && r.measures.advance);
    const double t = *r.measures.time;
    const auto& tr = r.run.trajectory;
    EXPECT_NEAR(std::abs(tr.at(t).psi - tr.front().x.psi), rad(10.0), 1e-7);
    // The track is longer than the advance and shorter than the approach speed times t
    // (the ship slows in the turn); the chord is within both.
    EXPECT_GT(*r.measures.distance, *r.measures.advance);
    EXPECT_LT(*r.measures.distance, p.ship.approach_speed * t);
    const State end = tr.at(t);
    EXPECT_GT(*r.measures.distance, std::hypot(end.x0, end.y0));
  }
}

TEST(PullOut, StableShipSettlesToZeroFromBothSides) {
  // The default start (outside --classic) is the straight-course equilibrium, and the
  // pull-out returns the rudder to its angle: a stable ship ends on a straight course.
  const Prediction p = predict(mariner(), pull_outs(20), PredictionOptions{});
  EXPECT_EQ(p.initial_condition, InitialCondition::StraightEquilibrium);
  ASSERT_EQ(p.pull_outs.size(), 2u);
  for (const auto& r : p.pull_outs) {
    ASSERT_TRUE(r.run.result.ok()) << r.run.result.message;
    EXPECT_GT(std::abs(deg(r.measures.release_yaw_rate)), 0.5);
    EXPECT_LT(std::abs(deg(r.measures.residual_yaw_rate)), 1e-3) << "from " << deg(r.run.rudder) << " deg";
  }
  EXPECT_TRUE(pull_out_stable(p.pull_outs[0].measures, p.pull_outs[1].measures));
}

TEST(PullOut, StableShipFromTheNeutralAngleSettlesToOneRateFromBothSides) {
  // With the 1965 start (rudder at the linear neutral angle, v = 0) the nonlinear steady
  // state at that rudder is a slow turn: both sides settle to the same small rate, the
  // -0.0236 deg/s of docs/imo.md section 2, with either integrator.
  for (PredictionOptions options : {classic_1965_options(), PredictionOptions{}}) {
    options.initial_condition = InitialCondition::NeutralRudder;
    const Prediction p = predict(mariner(), pull_outs(20), options);
    EXPECT_EQ(p.initial_state.v, 0.0);
    EXPECT_EQ(p.initial_rudder, p.stability.neutral_rudder);
    EXPECT_TRUE(pull_out_stable(p.pull_outs[0].measures, p.pull_outs[1].measures));
    for (const auto& r : p.pull_outs) EXPECT_NEAR(deg(r.measures.residual_yaw_rate), -0.0236, 0.0005);
  }
  // --classic is that start by default.
  EXPECT_EQ(predict(mariner(), {}, classic_1965_options()).initial_condition, InitialCondition::NeutralRudder);
}

TEST(StraightStart, IsAnEquilibriumForAnyAsymmetry) {
  // Property: outside --classic, whatever the asymmetry Y0, N0 (and the rudder's
  // effectiveness ND), the state the maneuvers start from has no sway or yaw
  // acceleration, and the rudder left there keeps the ship on a straight course; the
  // 1965 neutral start (v = 0) has a sway acceleration whenever Y0 + YD delta_n != 0.
  int cases = 0;
  for (const double y0 : {-40e-5, -8e-5, 0.0, 8e-5, 40e-5})
    for (const double n0 : {-20e-5, -4e-5, 0.0, 4e-5, 20e-5})
      for (const double nd_scale : {0.5, 1.0, 2.0}) {
        ShipData ship = mariner();
        ship.model_as<AbkowitzData>()->coefficients[Coef::Y0] = y0;
        ship.model_as<AbkowitzData>()->coefficients[Coef::N0] = n0;
        ship.model_as<AbkowitzData>()->coefficients[Coef::ND] *= nd_scale;
        const Prediction p = predict(ship, {}, PredictionOptions{});
        ASSERT_EQ(p.initial_condition, InitialCondition::StraightEquilibrium);
        const HullModel model = prediction_model(p);
        const State& x = p.initial_state;
        EXPECT_EQ(x.u, ship.approach_speed);
        EXPECT_EQ(x.r, 0.0);
        const auto a = model.accelerations(x.u, x.v, x.r, p.initial_rudder);
        const std::string at = "Y0 = " + std::to_string(y0) + ", N0 = " + std::to_string(n0);
        EXPECT_LT(std::abs(a[1]), 1e-12) << "vdot [m/s^2], " << at;
        EXPECT_LT(std::abs(deg(a[2])), 1e-12) << "rdot [deg/s^2], " << at;
        // The same data from the 1965 start: v = 0 leaves the sway force of Y0 + YD delta unbalanced.
        PredictionOptions neutral;
        neutral.initial_condition = InitialCondition::NeutralRudder;
        const Prediction q = predict(ship, {}, neutral);
        const double y_left = ship.model_as<AbkowitzData>()->coefficients[Coef::Y0] + ship.model_as<AbkowitzData>()->coefficients[Coef::YD] * q.initial_rudder;
        if (std::abs(y_left) > 1e-6) {
          EXPECT_GT(std::abs(model.accelerations(x.u, 0, 0, q.initial_rudder)[1]), 1e-6) << at;
        }
        ++cases;
      }
  EXPECT_EQ(cases, 75);
}

TEST(StraightStart, PullOutsSettleToZeroYawRateForAnyAsymmetry) {
  // The pull-out returns the rudder to the straight-course angle: a stable ship then
  // settles to r = 0 from both sides, whatever its asymmetry.
  for (const double y0 : {-40e-5, 40e-5})
    for (const double n0 : {-20e-5, 20e-5}) {
      ShipData ship = mariner();
      ship.model_as<AbkowitzData>()->coefficients[Coef::Y0] = y0;
      ship.model_as<AbkowitzData>()->coefficients[Coef::N0] = n0;
      const Prediction p = predict(ship, pull_outs(20), PredictionOptions{});
      ASSERT_EQ(p.pull_outs.size(), 2u);
      for (const auto& r : p.pull_outs) {
        ASSERT_TRUE(r.run.result.ok()) << r.run.result.message;
        EXPECT_GT(std::abs(deg(r.measures.release_yaw_rate)), 0.3);
        EXPECT_LT(std::abs(deg(r.measures.residual_yaw_rate)), 1e-3)
            << "Y0 = " << y0 << ", N0 = " << n0 << ", from " << deg(r.run.rudder) << " deg";
      }
    }
}

TEST(StraightStart, ShipWithoutEquilibriumFallsBackToTheNeutralStartWithAWarning) {
  // No sway or yaw force depends on v or the rudder: f2 = f3 = 0 has no solution to find.
  ShipData ship = mariner();
  for (const Coef c : {Coef::YV, Coef::YVVV, Coef::YVRR, Coef::YVDD, Coef::YVU, Coef::YVUU, Coef::YRVV, Coef::YRDD,
                       Coef::YD, Coef::YDDD, Coef::YDVV, Coef::YDRR, Coef::YDU, Coef::YDUU, Coef::YVRD, Coef::NV,
                       Coef::NVVV, Coef::NVRR, Coef::NVDD, Coef::NVU, Coef::NVUU, Coef::NRVV, Coef::NRDD, Coef::ND,
                       Coef::NDDD, Coef::NDVV, Coef::NDRR, Coef::NDU, Coef::NDUU, Coef::NVRD})
    ship.model_as<AbkowitzData>()->coefficients[c] = 0;
  const Prediction p = predict(ship, {}, PredictionOptions{});
  EXPECT_EQ(p.initial_condition, InitialCondition::NeutralRudder);
  EXPECT_TRUE(std::any_of(p.warnings.begin(), p.warnings.end(), [](const std::string& w) {
    return w.find("no straight-course equilibrium") != std::string::npos;
  }));
  // Asked for in the ship file, the equilibrium is required.
  ship.initial_condition = InitialCondition::StraightEquilibrium;
  EXPECT_THROW(predict(ship, {}, PredictionOptions{}), InputError);
}

TEST(PullOut, UnstableHullKeepsTurningEachSideItsOwnWay) {
  const Prediction p = predict(table4_variant("unstable 2"), pull_outs(20), PredictionOptions{});
  ASSERT_EQ(p.pull_outs.size(), 2u);
  const double port = deg(p.pull_outs[0].measures.residual_yaw_rate);
  const double stbd = deg(p.pull_outs[1].measures.residual_yaw_rate);
  // Port rudder turns the ship to port (r < 0), and it keeps turning that way.
  EXPECT_LT(port, -0.05);
  EXPECT_GT(stbd, 0.05);
  EXPECT_FALSE(pull_out_stable(p.pull_outs[0].measures, p.pull_outs[1].measures));
}

namespace {

/// The direct spiral's rudder angle at yaw rate r, read off its steady points (a stable
/// ship's spiral is single-valued), linearly between points.
double direct_rudder_at(const std::vector<SpiralPoint>& points, double r) {
  std::vector<std::pair<double, double>> curve;
  for (const auto& p : points)
    if (p.steady) curve.emplace_back(p.steady_yaw_rate, p.rudder);
  std::sort(curve.begin(), curve.end());
  for (std::size_t i = 0; i + 1 < curve.size(); ++i)
    if (curve[i].first <= r && r <= curve[i + 1].first) {
      const double w = (r - curve[i].first) / (curve[i + 1].first - curve[i].first);
      return curve[i].second + w * (curve[i + 1].second - curve[i].second);
    }
  return std::nan("");
}

PredictionSpec spirals(double max_rate_deg_s) {
  PredictionSpec spec = standard_1965_spec();
  spec.imo = false;
  spec.turning_parameter_rudders.clear();
  spec.turning_circle_rudders.clear();
  spec.zigzags.clear();
  spec.pull_out_rudders.clear();
  spec.reverse_spiral->yaw_rates.clear();
  for (double r = -max_rate_deg_s; r <= max_rate_deg_s + 1e-9; r += 0.05) spec.reverse_spiral->yaw_rates.push_back(rad(r));
  return spec;
}

}  // namespace

TEST(ReverseSpiral, StableShipAgreesWithTheDirectSpiralWithinHalfADegree) {
  const Prediction p = predict(mariner(), spirals(0.6), PredictionOptions{});
  ASSERT_TRUE(p.reverse_spiral && p.spiral);
  ASSERT_TRUE(p.reverse_spiral->result.ok()) << p.reverse_spiral->result.message;
  int compared = 0;
  for (const auto& pt : p.reverse_spiral->points) {
    if (!pt.steady) continue;
    EXPECT_NEAR(pt.mean_yaw_rate, pt.commanded_yaw_rate, rad(2e-3));
    const double direct = direct_rudder_at(p.spiral->points, pt.mean_yaw_rate);
    if (std::isnan(direct)) continue;  // beyond the direct spiral's 25 deg
    EXPECT_NEAR(deg(pt.mean_rudder), deg(direct), 0.5) << "at r = " << deg(pt.commanded_yaw_rate) << " deg/s";
    ++compared;
  }
  EXPECT_GE(compared, 20);
}

TEST(ReverseSpiral, UnstableHullTracesTheSCurveThroughTheLoop) {
  // The direct spiral of an unstable hull jumps across the loop; the reverse spiral holds
  // the small yaw rates inside it, where the rudder needed runs the "wrong" way: the
  // rudder-against-yaw-rate curve is not monotonic. The stable ship's is.
  auto monotonic = [](const ShipData& ship) {
    const Prediction p = predict(ship, spirals(0.3), PredictionOptions{});
    std::vector<double> rudders;
    for (const auto& pt : p.reverse_spiral->points) {
      EXPECT_TRUE(pt.steady) << "r_c = " << deg(pt.commanded_yaw_rate);
      rudders.push_back(pt.mean_rudder);
    }
    // Starboard yaw rate (+) needs starboard rudder (-): decreasing when monotonic.
    return std::is_sorted(rudders.rbegin(), rudders.rend());
  };
  EXPECT_TRUE(monotonic(mariner()));
  EXPECT_FALSE(monotonic(table4_variant("unstable 2")));
}

TEST(Hy5, RunsInTheTotalSpeedConventionWithServoAndEquilibriumStart) {
  const ShipFile file = load_ship_file(hy5_path());
  const ShipData& ship = file.ship;
  EXPECT_EQ(ship.model_as<AbkowitzData>()->scaling, SpeedScaling::TotalSpeed);
  EXPECT_EQ(ship.steering.model, SteeringModel::Servo);
  EXPECT_EQ(ship.initial_condition, InitialCondition::StraightEquilibrium);
  PredictionSpec spec = file.maneuvers;
  spec.imo = false;
  spec.spiral.reset();
  spec.reverse_spiral.reset();
  spec.pull_out_rudders.clear();
  spec.turning_parameter_rudders = {rad(35.0)};
  const Prediction p = predict(ship, spec, PredictionOptions{});
  // The asymmetric terms make the straight course drift: v != 0 at the start.
  EXPECT_GT(std::abs(p.initial_state.v), 1e-4);
  for (const auto& t : p.turning_parameters) {
    ASSERT_TRUE(t.run.result.ok()) << t.run.result.message;
    EXPECT_TRUE(t.parameters.tactical_diameter);
  }
  // The same coefficients read in the forward-speed convention give another prediction:
  // the convention is used, not ignored.
  ShipData u_convention = ship;
  u_convention.model_as<AbkowitzData>()->scaling = SpeedScaling::ForwardSpeed;
  const Prediction q = predict(u_convention, spec, PredictionOptions{});
  EXPECT_GT(std::abs(*q.turning_parameters[0].parameters.tactical_diameter -
                     *p.turning_parameters[0].parameters.tactical_diameter), 1.0);
}

TEST(ShipFileManeuvers, NewKeysAreReadAndCheckedWithTheirLines) {
  std::string text = read(test::mariner_path());
  const ShipFile ok = parse_ship_file(text, "mariner.toml");
  EXPECT_TRUE(ok.maneuvers.imo);
  ASSERT_EQ(ok.maneuvers.pull_out_rudders.size(), 2u);
  EXPECT_NEAR(deg(ok.maneuvers.pull_out_rudders[1]), -20.0, 1e-12);
  ASSERT_TRUE(ok.maneuvers.reverse_spiral);
  EXPECT_EQ(ok.maneuvers.reverse_spiral->yaw_rates.size(), 25u);
  ASSERT_GE(ok.maneuvers.zigzags.size(), 2u);
  EXPECT_NEAR(deg(ok.maneuvers.zigzags[0].rudder), 20.0, 1e-12) << "the report's 20/20 stays first";

  auto error_of = [&](const std::string& from, const std::string& to) {
    std::string bad = text;
    const auto at = bad.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    bad.replace(at, from.size(), to);
    try {
      parse_ship_file(bad, "bad.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("step_deg_s = 0.05", "step_deg_s = -0.05").find("maneuvers.reverse_spiral.step_deg_s: must be positive"),
            std::string::npos);
  EXPECT_NE(error_of("pull_out_rudder_deg = [20.0, -20.0]", "pull_out_rudder_deg = [20.0, 0]").find("maneuvers.pull_out_rudder_deg[1]"),
            std::string::npos);
  EXPECT_NE(error_of("pull_out_rudder_deg = [20.0, -20.0]", "pull_out_rudder_deg = [20.0, -45]").find("exceeds steering.max_angle"),
            std::string::npos);
  EXPECT_NE(error_of("[maneuvers]\n", "[maneuvers]\nimo = \"yes\"\n").find("maneuvers.imo: expected true or false"),
            std::string::npos);
  EXPECT_NE(error_of("from_deg_s = -0.6", "form_deg_s = -0.6").find("did you mean \"from_deg_s\""), std::string::npos);
}
