// Golden test: the bundled KVLCC2 model (data/ships/kvlcc2-model.toml, the L = 7 m model of
// the MMG standard method, Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52) run
// through shipman's library (load_ship_file + predict, the MMG model) against three things,
// each with its own tolerance (docs/mmg-validation.md writes the comparison out):
//
// (a) The independent reference implementation (tests/golden/reference/mmg_reference.py,
//     its results in tests/golden/data/kvlcc2_mmg_reference.csv): the same equations and
//     parameters, written apart from shipman. Same runs on both sides: the straight course
//     at U0 = 1.179 m/s with n_P at the self-propulsion point of R'_0 = 0.022 (X = 0), the
//     rudder from 0 at t = 0 at the ship file's 15.68 deg/s and at the paper's 11.90 deg/s,
//     35 deg turns to both sides, 10/10 and 20/20 zig-zags first to starboard and to port,
//     distances of the midship point from where it was at t = 0. Tolerance: the file's
//     rounding (it prints 4 significant digits: half a unit of the 4th digit, at most
//     0.05 %) plus 1e-6 relative for the two integrations (the reference's DOP853 at rtol
//     1e-10 is converged to 2e-8, shipman's Dormand-Prince runs at 1e-11). Two programs of
//     the same equations agree to that or one of them has a different equation: every
//     variant of one form that the reference tabulates moves a measure by 0.1 % or more.
//     The forces, the flow at propeller and rudder and the accelerations are compared at
//     the file's six states too, so that a difference points to its term, and the
//     paper's 320 m ship (built from the file with the full-scale particulars) as well.
//
// (b) The paper's own simulations (kvlcc2_mmg_paper_results.csv, Tables 4 and 5, L7
//     model), run at the paper's rudder rate 1.76 deg/s full scale = 11.90 deg/s model.
//     These cannot agree closely: the paper's simulations use a resistance extrapolated
//     from the 3 m captive model by Schoenherr's line, which it does not print, and so
//     revolutions n_P it does not print; shipman (like every open implementation) takes
//     R'_0 = 0.022 and n_P for X = 0 with it (11.85 rev/s). The tolerances, 8 % on the
//     turning distances and 12 % on the overshoots, are the band that unknown resistance
//     moves the cells over (PaperToleranceCoversTheUnknownResistance: R'_0 from the
//     captive model's 0.022 down to an ITTC-line extrapolation to 7 m, 0.018), and are
//     below what a sign error in the wake, the rudder inflow or the rudder moment does
//     (TolerancesCatchSignErrors perturbs each and sees the tests fail; one, the sign of
//     x'_P r', only (a) sees).
//
// (c) The free-running model test (kvlcc2_free_running.csv, the experiment column of the
//     paper's Table 4, 35 deg turn to starboard), run at the SIMMAN free-running rudder
//     rate of the ship file (15.68 deg/s): model against experiment, 10 %.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "kvlcc2_reference.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"

using namespace shipman;
namespace ref = shipman::test::kvlcc2;

namespace {

constexpr double kIntegration = 1e-6;  // relative, on top of the reference's rounding (a)
// (b), relative to the paper's Tables 4 and 5 (see the header and the tests below).
constexpr double kPaperTurning = 0.08;
constexpr double kPaperOvershoot = 0.12;
// (c), relative to the free-running experiment.
constexpr double kExperiment = 0.10;

// The paper's rudder rate: 1.76 deg/s at full scale, Froude-scaled to the 7 m model
// (scale 320/7) as the reference script does: 11.90 deg/s.
const double kPaperRateDegS = 1.76 * std::sqrt(320.0 / 7.0);

std::string kvlcc2_path() { return std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/kvlcc2-model.toml"; }

const ShipFile& kvlcc2_file() {
  static const ShipFile f = load_ship_file(kvlcc2_path());
  return f;
}

PredictionOptions tight_options() {
  PredictionOptions o;
  o.integrator.kind = IntegratorKind::Adaptive;
  o.integrator.rel_tol = 1e-11;
  o.integrator.abs_tol = 1e-11;
  o.integrator.max_step = 1.0;
  o.events = EventLocation::Interpolated;
  o.initial_condition = InitialCondition::StraightEquilibrium;
  return o;
}

/// 35 deg turns to both sides, run to 3600 deg of heading change (the most shipman
/// allows; the steady turn is read at the end, and the test holds it to the reference's,
/// which ran until the yaw rate changed by < 1e-8 in a turn), and 10/10, 20/20 zig-zags
/// first to starboard and to port (shipman's side -1 is starboard).
PredictionSpec comparison_spec() {
  PredictionSpec spec;
  spec.turning_parameter_rudders = {units::rad(35.0)};
  spec.turning_heading_change = units::rad(10 * 360.0);
  for (double a : {10.0, 20.0})
    for (int side : {-1, +1}) spec.zigzags.push_back(ZigzagSpec{units::rad(a), units::rad(a), side, 250.0});
  spec.imo = false;
  return spec;
}

Prediction run(const ShipData& ship, const PredictionSpec& spec = comparison_spec()) {
  return predict(ship, spec, tight_options(), kvlcc2_path(), kvlcc2_file().key_lines);
}

ShipData at_rate(double rate_deg_s) {
  ShipData ship = kvlcc2_file().ship;
  ship.steering.rate = units::rad(rate_deg_s);
  return ship;
}

const Prediction& simman_rate_run() {
  static const Prediction p = run(kvlcc2_file().ship);
  return p;
}
const Prediction& paper_rate_run() {
  static const Prediction p = run(at_rate(kPaperRateDegS));
  return p;
}

/// The 35 deg turn to `side` ("starboard": the paper's delta > 0, shipman's rudder < 0).
const TurningParameters& turn(const Prediction& p, const std::string& side) {
  const double rudder = units::rad(side == "starboard" ? -35.0 : 35.0);
  for (const auto& t : p.turning_parameters)
    if (std::abs(t.parameters.rudder - rudder) < 1e-12) return t.parameters;
  throw std::runtime_error("no 35 deg turn to " + side);
}

/// The zig-zag `a`/`a` first to `side`.
const ZigzagResult& zigzag(const Prediction& p, double a_deg, const std::string& side) {
  const int first = side == "starboard" ? -1 : +1;
  for (const auto& z : p.zigzags)
    if (std::abs(units::deg(z.run.spec.rudder) - a_deg) < 1e-9 && z.run.spec.first_side == first) return z;
  throw std::runtime_error("no zig-zag");
}

double relative(double a, double b) { return (a - b) / std::abs(b); }

/// shipman's value against the reference's: within the file's rounding plus kIntegration.
void expect_reference(double shipman_value, const ref::ReferenceValue& r, const std::string& what, double& worst) {
  const double allowed = r.half_unit + kIntegration * std::abs(r.value);
  worst = std::max(worst, std::abs(shipman_value - r.value) / std::max(std::abs(r.value), 1e-300));
  EXPECT_NEAR(shipman_value, r.value, allowed) << what << " (reference " << r.value << " +- " << r.half_unit << ")";
}

struct Measures {
  double advance_L, tactical_diameter_L, overshoot_10_1, overshoot_10_2, overshoot_20_1;
};

/// The measures of the paper's Tables 4 and 5 for one side, from a prediction.
Measures paper_measures(const Prediction& p, const std::string& side) {
  const TurningParameters& t = turn(p, side);
  const double L = p.ship.particulars.length_between_perpendiculars;
  const auto& z10 = zigzag(p, 10, side).measures.overshoots;
  const auto& z20 = zigzag(p, 20, side).measures.overshoots;
  return {*t.advance_90 / L, *t.tactical_diameter / L, units::deg(z10.at(0)), units::deg(z10.at(1)),
          units::deg(z20.at(0))};
}

}  // namespace

// ---- (a) the independent reference ---------------------------------------------------

TEST(GoldenKvlcc2, SelfPropulsionRevolutionsEqualTheReference) {
  const HullModel model = prediction_model(simman_rate_run());
  ASSERT_NE(model.get_if<MmgModel>(), nullptr);
  const MmgSelfPropulsion s = model.get_if<MmgModel>()->self_propulsion();
  EXPECT_TRUE(s.solved);
  EXPECT_LT(std::abs(s.surge_force), 1e-9 * s.resistance);
  double worst = 0;
  expect_reference(s.revolutions, ref::reference("n_P_self_propulsion", "-", "model; X = 0 at U0 straight, delta = 0"),
                   "n_P", worst);
  std::cout << "KVLCC2 n_P " << s.revolutions << " rev/s, J_P " << s.advance << ", K_T " << s.kt << "\n";
}

// The right-hand side term by term at the reference's six states (the paper's signs:
// delta + to starboard, which is shipman's -delta). The reference takes rho = 1025 kg/m3,
// the ship file 1000: the forces are compared at the reference's rho (the accelerations
// and n_P do not depend on it).
TEST(GoldenKvlcc2, ForcesFlowAndAccelerationsEqualTheReferenceAtSixStates) {
  MmgParameters parameters = *kvlcc2_file().ship.model_as<MmgParameters>();
  parameters.water_density = 1025.0;
  const ShipData& ship = kvlcc2_file().ship;
  const MmgModel model(parameters, ship.particulars.length_between_perpendiculars, ship.approach_speed);
  double worst = 0;
  int compared = 0;
  for (const std::string state : {"S1", "S2", "S3", "S4", "S5", "S6"}) {
    const std::string how = ref::state_description(state);
    const std::size_t at = how.find("state " + state + ": ");
    ASSERT_NE(at, std::string::npos) << how;
    double u = 0, v = 0, r = 0, delta_deg = 0;
    ASSERT_EQ(std::sscanf(how.c_str() + at, ("state " + state + ": u = %lf m/s, v_m = %lf m/s, r = %lf rad/s, delta = %lf deg").c_str(),
                          &u, &v, &r, &delta_deg),
              4)
        << how;
    const double delta = -units::rad(delta_deg);  // shipman's rudder angle, + to port
    const MmgForceParts f = model.force_parts(u, v, r, delta);
    const MmgFlow flow = model.flow(u, v, r, delta);
    const auto acc = model.accelerations(u, v, r, delta);
    const std::string method = ref::kSimmanRate + "; delta + = starboard";
    const std::vector<std::pair<std::string, double>> values = {
        {"X_H", f.hull.X},          {"Y_H", f.hull.Y},
        {"N_H", f.hull.N},          {"X_P", f.propeller.X},
        {"X_R", f.rudder.X},        {"Y_R", f.rudder.Y},
        {"N_R", f.rudder.N},        {"J_P", flow.advance},
        {"K_T", flow.kt},           {"one_minus_w_P", flow.wake},
        {"u_R", flow.rudder_inflow_u}, {"v_R", flow.rudder_inflow_v},
        {"alpha_R", units::deg(flow.rudder_incidence)}, {"F_N", flow.normal_force},
        {"du_dt", acc[0]},          {"dv_m_dt", acc[1]},
        {"dr_dt", acc[2]}};
    for (const auto& [name, value] : values) {
      expect_reference(value, ref::reference("force_" + name, state, method), state + " " + name, worst);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 6 * 17);
  std::cout << "KVLCC2 forces, flow and accelerations at 6 states: shipman and the reference differ by at most "
            << 100 * worst << " % (the reference prints 4 significant digits)\n";
}

TEST(GoldenKvlcc2, TurnsAt35DegAgreeWithTheReference) {
  for (const auto& [p, method, rate] : {std::tuple{&simman_rate_run(), ref::kSimmanRate, "15.68 deg/s"},
                                        std::tuple{&paper_rate_run(), ref::kPaperRate, "11.90 deg/s"}}) {
    const double L = p->ship.particulars.length_between_perpendiculars, U0 = p->ship.approach_speed;
    double worst = 0;
    for (const std::string side : {"starboard", "port"}) {
      const TurningParameters& t = turn(*p, side);
      const std::string where = std::string("35 deg turn to ") + side + " at " + rate + ": ";
      ASSERT_TRUE(t.advance_90 && t.transfer_90 && t.tactical_diameter && t.steady_radius && t.steady_speed &&
                  t.steady_drift && t.time_90 && t.time_180)
          << where;
      auto r = [&](const std::string& m) { return ref::reference("turn35_" + m, side, method); };
      expect_reference(*t.advance_90, r("advance"), where + "advance", worst);
      expect_reference(std::abs(*t.transfer_90), r("transfer_90"), where + "transfer at 90 deg", worst);
      expect_reference(*t.tactical_diameter, r("tactical_diameter"), where + "tactical diameter", worst);
      expect_reference(*t.time_90, r("time_90"), where + "time to 90 deg", worst);
      expect_reference(*t.time_180, r("time_180"), where + "time to 180 deg", worst);
      expect_reference(2 * *t.steady_radius, r("steady_diameter"), where + "steady diameter", worst);
      expect_reference(*t.steady_speed / U0, r("steady_speed_ratio"), where + "steady speed ratio", worst);
      expect_reference(std::abs(units::deg(*t.steady_drift)), r("steady_drift_deg"), where + "steady drift", worst);
      std::cout << "KVLCC2 " << where << "advance " << *t.advance_90 / L << " L, tactical diameter "
                << *t.tactical_diameter / L << " L, steady diameter " << 2 * *t.steady_radius / L
                << " L, speed ratio " << *t.steady_speed / U0 << ", drift " << units::deg(*t.steady_drift) << " deg\n";
    }
    std::cout << "KVLCC2 turns at " << rate << ": shipman and the reference differ by at most " << 100 * worst
              << " %\n";
  }
}

TEST(GoldenKvlcc2, ZigzagOvershootsAgreeWithTheReference) {
  for (const auto& [p, method, rate] : {std::tuple{&simman_rate_run(), ref::kSimmanRate, "15.68 deg/s"},
                                        std::tuple{&paper_rate_run(), ref::kPaperRate, "11.90 deg/s"}}) {
    double worst = 0;
    for (double a : {10.0, 20.0})
      for (const std::string side : {"starboard", "port"}) {
        const ZigzagResult& z = zigzag(*p, a, side);
        const std::string where = std::to_string(int(a)) + "/" + std::to_string(int(a)) + " zig-zag first to " + side +
                                  " at " + rate + ": ";
        ASSERT_TRUE(z.run.result.ok()) << where;
        ASSERT_GE(z.measures.overshoots.size(), 2u) << where;
        ASSERT_GE(z.run.execute_times.size(), 4u) << where;
        auto r = [&](const std::string& m) { return ref::reference("zigzag" + std::to_string(int(a)) + "_" + m, side, method); };
        expect_reference(units::deg(z.measures.overshoots[0]), r("overshoot_1"), where + "first overshoot", worst);
        expect_reference(units::deg(z.measures.overshoots[1]), r("overshoot_2"), where + "second overshoot", worst);
        expect_reference(z.measures.overshoot_times.at(0), r("time_overshoot_1"), where + "time of the first overshoot",
                         worst);
        expect_reference(z.run.execute_times[1], r("time_execute_2"), where + "second execute", worst);
        // The reference's period: from the second execute to the fourth.
        expect_reference(z.run.execute_times[3] - z.run.execute_times[1], r("period"), where + "period", worst);
        std::cout << "KVLCC2 " << where << "overshoots " << units::deg(z.measures.overshoots[0]) << " / "
                  << units::deg(z.measures.overshoots[1]) << " deg\n";
      }
    std::cout << "KVLCC2 zig-zags at " << rate << ": shipman and the reference differ by at most " << 100 * worst
              << " %\n";
  }
}

// The ship (L = 320 m) of the paper's Table 1, built from the bundled model with the full-
// scale particulars of kvlcc2_mmg_parameters.csv (the non-dimensional parameters are the
// model's; k_zz = 0.25 L), at 15.5 kn and the paper's 1.76 deg/s, against the reference's
// rows for the same ship: the dimensional forms at another scale (U0 in knots, J_z over
// L^4, the times). The paper's Tables 6 and 7 are not tested: docs/mmg-validation.md,
// section 2.3, says why (with R'_0 = 0.022 at full scale they are 14 % to 28 % off).
TEST(GoldenKvlcc2, FullScaleShipAgreesWithTheReference) {
  ShipData ship = kvlcc2_file().ship;
  auto full = [](const std::string& symbol) { return ref::parameter("full", symbol); };
  const double L = full("L_pp");
  ship.particulars.length_between_perpendiculars = L;
  ship.particulars.beam = full("B");
  ship.particulars.draft_forward = ship.particulars.draft_aft = full("d");
  MmgParameters& m = *ship.model_as<MmgParameters>();
  m.draft = full("d");
  m.displacement_volume = full("nabla");
  m.xg = full("x_G");
  m.yaw_gyradius = 0.25 * L;
  m.propeller.diameter = full("D_P");
  m.rudder.height = full("H_R");
  m.rudder.area = full("A_R");
  ship.approach_speed = full("U_0") * units::kKnot;
  ship.steering.rate = units::rad(full("rudder_rate"));
  PredictionSpec spec = comparison_spec();
  for (ZigzagSpec& z : spec.zigzags) z.duration = 2000.0;
  const Prediction p = run(ship, spec);
  const std::string method = "ship (Table 1 ship column, 1.76 deg/s); n_P self-propulsion";
  double worst = 0;
  expect_reference(prediction_model(p).approach_revolutions(),
                   ref::reference("n_P_self_propulsion", "-", "ship (Table 1 ship column); X = 0 at U0 straight"), "n_P",
                   worst);
  for (const std::string side : {"starboard", "port"}) {
    const TurningParameters& t = turn(p, side);
    ASSERT_TRUE(t.advance_90 && t.tactical_diameter && t.time_180) << side;
    expect_reference(*t.advance_90, ref::reference("turn35_advance", side, method), side + " advance", worst);
    expect_reference(*t.tactical_diameter, ref::reference("turn35_tactical_diameter", side, method),
                     side + " tactical diameter", worst);
    expect_reference(*t.time_180, ref::reference("turn35_time_180", side, method), side + " time to 180 deg", worst);
    for (double a : {10.0, 20.0}) {
      const ZigzagResult& z = zigzag(p, a, side);
      ASSERT_GE(z.measures.overshoots.size(), 2u) << side << " " << a;
      const std::string name = "zigzag" + std::to_string(int(a));
      expect_reference(units::deg(z.measures.overshoots[0]), ref::reference(name + "_overshoot_1", side, method),
                       side + " " + name + " first overshoot", worst);
      expect_reference(units::deg(z.measures.overshoots[1]), ref::reference(name + "_overshoot_2", side, method),
                       side + " " + name + " second overshoot", worst);
    }
    std::cout << "KVLCC2 ship (L = 320 m, 1.76 deg/s), 35 deg to " << side << ": advance " << *t.advance_90 / L
              << " L, tactical diameter " << *t.tactical_diameter / L << " L\n";
  }
  std::cout << "KVLCC2 ship: shipman and the reference differ by at most " << 100 * worst << " %\n";
}

// ---- (b) the paper's simulations -----------------------------------------------------

namespace {

struct PaperCell {
  std::string side, maneuver, measure;
  double rudder_deg;
  double tolerance;
  double Measures::*shipman;
};

const std::vector<PaperCell>& paper_cells() {
  static const std::vector<PaperCell> cells = {
      {"starboard", "turning", "advance", 35, kPaperTurning, &Measures::advance_L},
      {"starboard", "turning", "tactical_diameter", 35, kPaperTurning, &Measures::tactical_diameter_L},
      {"port", "turning", "advance", -35, kPaperTurning, &Measures::advance_L},
      {"port", "turning", "tactical_diameter", -35, kPaperTurning, &Measures::tactical_diameter_L},
      {"starboard", "zigzag_10_10", "first_overshoot", 10, kPaperOvershoot, &Measures::overshoot_10_1},
      {"starboard", "zigzag_10_10", "second_overshoot", 10, kPaperOvershoot, &Measures::overshoot_10_2},
      {"starboard", "zigzag_20_20", "first_overshoot", 20, kPaperOvershoot, &Measures::overshoot_20_1},
  };
  return cells;
}

/// The largest |difference| / tolerance over the paper's cells (> 1: the test fails).
double paper_misfit(const Prediction& p, bool print) {
  const Measures stbd = paper_measures(p, "starboard"), port = paper_measures(p, "port");
  double worst = 0;
  for (const PaperCell& c : paper_cells()) {
    const double paper = ref::published("kvlcc2_mmg_paper_results.csv", "model", c.maneuver, c.rudder_deg, c.measure);
    const double ours = (c.side == "starboard" ? stbd : port).*c.shipman;
    worst = std::max(worst, std::abs(relative(ours, paper)) / c.tolerance);
    if (print)
      std::cout << "KVLCC2 against the paper (11.90 deg/s): " << c.maneuver << " " << c.rudder_deg << " " << c.measure
                << ": shipman " << ours << ", paper " << paper << ", difference " << 100 * relative(ours, paper)
                << " % (tolerance " << 100 * c.tolerance << " %)\n";
  }
  return worst;
}

}  // namespace

// Tables 4 and 5 of the paper: 35 deg turns both sides, the 10/10 zig-zag first to
// starboard (both overshoots) and the 20/20 (first overshoot; the second was not found).
// Measured when this was written: turning -3.6 % to -7.1 % (shipman turns tighter),
// overshoots +3.5 %, -8.7 %, +9.2 %. kPaperTurning = 8 %, kPaperOvershoot = 12 %
// (PaperToleranceCoversTheUnknownResistance says why).
TEST(GoldenKvlcc2, AgreesWithThePapersSimulationsWithinTheUnknownResistance) {
  const Prediction& p = paper_rate_run();
  const Measures stbd = paper_measures(p, "starboard"), port = paper_measures(p, "port");
  for (const PaperCell& c : paper_cells()) {
    const double paper = ref::published("kvlcc2_mmg_paper_results.csv", "model", c.maneuver, c.rudder_deg, c.measure);
    const double ours = (c.side == "starboard" ? stbd : port).*c.shipman;
    EXPECT_NEAR(relative(ours, paper), 0.0, c.tolerance) << c.maneuver << " " << c.measure << " to " << c.side;
  }
  paper_misfit(p, true);
}

// The resistance the paper used is not printed, and the tolerances of (b) are the band
// it can move the cells over. R'_0 = 0.022 is that of the captive model; friction falls
// with the Reynolds number, and the ITTC-1957 line gives the 7 m model at Fn 0.142
// (Re 7.2e6) a C_F 0.00087 below a 3 m model's (Re 2.0e6). With a form factor 1 + k of
// 1.0 to 1.2 and the wetted surface of Mumford's formula, S = 1.7 L d + nabla/d = 12.6 m2
// (S/(L d) = 3.9), that is Delta R'_0 = -0.0034 to -0.0041: R'_0 = 0.018 at the low end.
// Over R'_0 = 0.018 to 0.022 (n_P re-solved: 10.94 to 11.85 rev/s) the cells move from
// -7.1 % to +0.6 % (turning) and from -8.7 % to +11.1 % (overshoots) of the paper's: the
// tolerances, 8 % and 12 %, are those bands rounded up, and this test holds both ends to
// them. It is a sensitivity, not a fit: the file keeps R'_0 = 0.022. Lower resistance,
// lower n_P, a slower race past the rudder, a wider turn: toward the paper's turns.
TEST(GoldenKvlcc2, PaperToleranceCoversTheUnknownResistance) {
  ShipData lower = at_rate(kPaperRateDegS);
  lower.model_as<MmgParameters>()->hull.R0 = 0.018;
  const Prediction p_lower = run(lower);
  const Prediction& nominal = paper_rate_run();
  std::cout << "KVLCC2 at R'_0 = 0.018 (n_P " << prediction_model(p_lower).approach_revolutions() << " rev/s against "
            << prediction_model(nominal).approach_revolutions() << "):\n";
  const double misfit = paper_misfit(p_lower, true);
  EXPECT_LT(misfit, 1.0) << "the low end of the resistance band is outside the tolerances";
  EXPECT_LT(prediction_model(p_lower).approach_revolutions(), prediction_model(nominal).approach_revolutions());
  for (const std::string side : {"starboard", "port"})
    EXPECT_GT(*turn(p_lower, side).tactical_diameter, *turn(nominal, side).tactical_diameter) << side;
}

// The tolerances can fail: each error below, of the kind an implementation of the paper
// makes (docs/mmg.md lists the peers'), put into the parameters so that shipman computes
// the erroneous form. Every one moves some measure by far more than (a)'s tolerance, and
// all but one move some cell of Tables 4 and 5 outside (b)'s: the sign of x'_P r' in
// beta_P moves the starboard tactical diameter +9.9 %, which carries it from -7.1 % to
// +2.1 % of the paper's, inside the band of the unknown resistance. Only (a) sees that one.
TEST(GoldenKvlcc2, TolerancesCatchSignErrors) {
  struct Error {
    std::string name;
    std::function<void(MmgParameters&)> make;
    bool paper_sees_it;
  };
  const std::vector<Error> errors = {
      {"rudder moment: N_R = -(x_R - a_H x_H) F_N cos delta", [](MmgParameters& m) { m.rudder.force_position *= -1; }, true},
      {"wake: C_2 chosen by the sign of -beta_P",
       [](MmgParameters& m) { std::swap(m.propeller.wake_c2_plus, m.propeller.wake_c2_minus); }, true},
      {"rudder inflow: gamma_R chosen by the sign of -beta_R",
       [](MmgParameters& m) { std::swap(m.rudder.straightening_plus, m.rudder.straightening_minus); }, true},
      {"rudder inflow: beta_R = beta + l'_R r'", [](MmgParameters& m) { m.rudder.lateral_position *= -1; }, true},
      {"wake: beta_P = beta + x'_P r'", [](MmgParameters& m) { m.propeller.position *= -1; }, false},
  };
  const Prediction& nominal = paper_rate_run();
  const Measures n_stbd = paper_measures(nominal, "starboard"), n_port = paper_measures(nominal, "port");
  for (const Error& e : errors) {
    ShipData ship = at_rate(kPaperRateDegS);
    e.make(*ship.model_as<MmgParameters>());
    const Prediction p = run(ship);
    const double misfit = paper_misfit(p, false);
    const Measures stbd = paper_measures(p, "starboard"), port = paper_measures(p, "port");
    const double moved = std::max({std::abs(relative(stbd.tactical_diameter_L, n_stbd.tactical_diameter_L)),
                                   std::abs(relative(port.tactical_diameter_L, n_port.tactical_diameter_L)),
                                   std::abs(relative(stbd.overshoot_10_1, n_stbd.overshoot_10_1)),
                                   std::abs(relative(port.overshoot_10_1, n_port.overshoot_10_1))});
    std::cout << "KVLCC2 with the error \"" << e.name << "\": tactical diameter " << stbd.tactical_diameter_L << " / "
              << port.tactical_diameter_L << " L (stbd / port), 10/10 overshoots " << stbd.overshoot_10_1 << " / "
              << stbd.overshoot_10_2 << " deg; moves a measure by up to " << 100 * moved
              << " %; worst paper cell at " << misfit << " times its tolerance\n";
    EXPECT_GT(moved, 0.01) << e.name << ": (a) would not see it";  // 20 times (a)'s 0.05 %
    if (e.paper_sees_it) {
      EXPECT_GT(misfit, 1.0) << e.name << ": the paper's tolerances would not see it";
    }
  }
}

// ---- (c) the free-running model test -------------------------------------------------

// The experiment column of Table 4 (L7, 35 deg to starboard; one transcription, facility
// not named), at the SIMMAN free-running rudder rate of the ship file. Measured when this
// was written: advance -5.3 %, tactical diameter -6.6 % (the model turns tighter).
TEST(GoldenKvlcc2, TurnAt35DegAgreesWithTheFreeRunningTestWithin10Percent) {
  const Prediction& p = simman_rate_run();
  const Measures stbd = paper_measures(p, "starboard");
  for (const auto& [measure, ours] : {std::pair{std::string("advance"), stbd.advance_L},
                                      std::pair{std::string("tactical_diameter"), stbd.tactical_diameter_L}}) {
    const double measured = ref::published("kvlcc2_free_running.csv", "model", "turning", 35, measure);
    std::cout << "KVLCC2 against the free-running test (15.68 deg/s): 35 deg " << measure << ": shipman " << ours
              << " L, experiment " << measured << " L, difference " << 100 * relative(ours, measured) << " %\n";
    EXPECT_NEAR(relative(ours, measured), 0.0, kExperiment) << measure;
  }
}
