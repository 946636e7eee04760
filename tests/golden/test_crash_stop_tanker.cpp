// Model against model: shipman's crash stop reduced to the van Berlekom & Goddard (1972)
// tanker's surge equation (the MSS tanker.m form) against the independent Python
// integration in tests/golden/data/tanker_crash_stop.csv (tests/golden/reference/
// tanker_crash_stop.py, scipy DOP853 at rtol 1e-11). docs/stopping-validation.md, section 2.
//
// The tanker in shipman's terms (L = 304.8 m, m = 225,500 t, rho = 1025 kg/m^3):
//  - hull: an AbkowitzModel whose only surge term is the mass, XUDOT with
//    1/2 rho L^3 XUDOT = m11 m (m11 = 1.050 - Xudotz z); straight, so Y0 = N0 = 0 and the
//    sway and yaw terms only need to be a stable set (v = r = 0 throughout);
//  - resistance: R = -m (Xuu + Xuuz z) u^2 / L, one table entry (R/u^2 constant);
//  - propeller: StoppingPropellerForm::ThrustPolynomial, net thrust
//    m (1 - t) gT(u, n) = rho/2 (a L^2 u|u| + b L^3 u n + c L^4 n|n|) with
//    a = 2 m (1 - t) Tuu / (rho L^3), b = 2 m (1 - t) Tun / (rho L^3), c = 2 m (1 - t) Tnn / (rho L^3)
//    (u^2 and u|u| agree while u > 0, which is all the reference covers);
//  - engine: EngineKind::Revolutions, a step command at t = 0 (reversal_time 0) followed by
//    the shaft lag dn/dt = (n_c - n)/Tm (time_constant Tm), n_c = -astern_revolutions n0.
// The approach speed is the reference's u0; shipman finds n0 from T_net(u0, n0) = R(u0)
// itself, so the approach revolutions are a first check.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "../support/reference.hpp"
#include "shipman/io/crash_stop_history.hpp"
#include "shipman/model/abkowitz.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/stopping/crash_stop.hpp"

namespace shipman {
namespace {

constexpr double kL = 304.8, kRho = 1025, kMass = 225.5e6, kDraft = 18.46, kDepth = 200;
constexpr double kXuu = -0.0377, kXuuz = -0.0061, kXudotz = -0.05, kTuu = -0.00695, kTun = -0.00063,
                 kTnn = 0.0000354, kThrustDeduction = 0.22;
const double kZ = kDraft / (kDepth - kDraft);
const double kM11 = 1.050 - kXudotz * kZ;

struct Reference {
  std::map<std::string, double> scalar;                 // (measure) -> value
  std::map<std::string, std::map<double, double>> at;   // measure -> t -> value
};

std::map<std::string, Reference> read_reference() {
  const std::string path = std::string(SHIPMAN_REFERENCE_DIR) + "/tanker_crash_stop.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  std::vector<std::string> header;
  std::map<std::string, Reference> out;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto cells = test::split_csv_line(line);
    if (header.empty()) {
      header = cells;
      continue;
    }
    const std::string& scenario = cells.at(0);
    const std::string& measure = cells.at(1);
    const double value = std::stod(cells.at(3));
    if (cells.at(2).empty())
      out[scenario].scalar[measure] = value;
    else
      out[scenario].at[measure][std::stod(cells.at(2))] = value;
  }
  return out;
}

HullModel tanker_hull(double u0) {
  using enum Coef;
  Coefficients c;
  c[XUDOT] = 2 * kM11 * kMass / (kRho * std::pow(kL, 3));
  // A stable linear sway-yaw set of ordinary size (they never act: v = r = 0 throughout).
  c[YVDOT] = 0.03;
  c[NRDOT] = 0.002;
  c[YV] = -0.025;
  c[YR] = 0.005;
  c[NV] = -0.008;
  c[NR] = -0.004;
  c[YD] = 0.005;
  c[ND] = -0.0025;
  c[Y0] = 0;
  c[N0] = 0;
  return HullModel(AbkowitzModel(c, kL, u0, SpeedScaling::ForwardSpeed));
}

StoppingData tanker_stop(double u0, double astern_revolutions, double time_constant) {
  StoppingData d;
  d.water_density = kRho;
  d.hull.draft = kDraft;
  d.hull.cross_flow_drag = 0.7;
  d.hull.blend_low = 0.2;
  d.hull.blend_high = 0.4;
  d.hull.resistance_speeds = {u0};
  d.hull.resistance = {-kMass * (kXuu + kXuuz * kZ) * u0 * u0 / kL};
  d.propeller.form = StoppingPropellerForm::ThrustPolynomial;
  d.propeller.thrust_deduction = kThrustDeduction;
  d.propeller.count = 1;
  auto& p = d.propeller.polynomial;
  p.length = kL;
  p.water_density = kRho;
  p.thrust_deduction = kThrustDeduction;
  const double scale = 2 * kMass * (1 - kThrustDeduction) / (kRho * std::pow(kL, 3));
  p.thrust.coefficients = {scale * kTuu, scale * kTun, scale * kTnn};
  d.engine.kind = EngineKind::Revolutions;
  d.engine.revolutions.astern_revolutions = astern_revolutions;
  d.engine.revolutions.reversal_time = 0;
  d.engine.revolutions.time_constant = time_constant;
  d.time_limit = 5000;
  return d;
}

struct Scenario {
  const char* name;
  double n0_rpm, nc_rpm, time_constant;
};
constexpr Scenario kScenarios[] = {{"a", 80, -80, 50}, {"b", 80, -40, 50}, {"c", 80, -80, 20}, {"d", 60, -80, 50}};

// The value of the run's samples at time t (a sample falls on every reference time: the
// steps divide 50 s).
CrashStopRow sample_at(const CrashStopRun& run, double t) {
  for (const CrashStopRow& s : crash_stop_rows(run, 0))
    if (std::abs(s.t - t) < 1e-9) return s;
  throw std::runtime_error("no sample at t = " + std::to_string(t));
}

CrashStopRun run(const Scenario& s, const Reference& ref, double dt) {
  const double u0 = ref.scalar.at("u0");
  static std::vector<std::unique_ptr<HullModel>> hulls;  // the model keeps a reference
  hulls.push_back(std::make_unique<HullModel>(tanker_hull(u0)));
  const StoppingModel model(*hulls.back(), tanker_stop(u0, -s.nc_rpm / s.n0_rpm, s.time_constant));
  EXPECT_NEAR(model.approach().revolutions * 60, s.n0_rpm, 1e-7 * s.n0_rpm) << s.name << ": self-propulsion n0";
  EXPECT_NEAR(model.surge_mass(), ref.scalar.count("surge_mass") ? ref.scalar.at("surge_mass") : kM11 * kMass,
              1e-6 * kM11 * kMass);
  CrashStopOptions options;
  options.time_step = dt;
  return run_crash_stop(model, State{u0, 0, 0, 0, 0, 0}, 0, SteeringGear{1, 0, 1}, options);
}

// The tolerance: RK4's global error at dt = 0.5 s, measured against dt = 0.25 s in
// the test below (CrashStopTanker.Rk4ErrorAtHalfASecondIsBelowTheTolerance), is below
// 1e-8 relative in the reaches and times; 1e-7 relative leaves a factor of ten for it and
// the reference's own 3e-9. The revolutions are compared in absolute rpm.
constexpr double kStep = 0.5, kRelative = 1e-7;

TEST(CrashStopTanker, MatchesTheIndependentIntegrationInAllFourScenarios) {
  const auto reference = read_reference();
  const double m11 = reference.at("all").scalar.at("m11");
  EXPECT_NEAR(m11, kM11, 1e-8);
  for (const Scenario& s : kScenarios) {
    const Reference& ref = reference.at(s.name);
    const CrashStopRun r = run(s, ref, kStep);
    ASSERT_TRUE(r.measures.stopped) << s.name << ": " << r.result.message;
    const double t_stop = ref.scalar.at("time_to_stop"), x_stop = ref.scalar.at("head_reach");
    EXPECT_NEAR(r.measures.time_to_stop, t_stop, kRelative * t_stop) << s.name;
    EXPECT_NEAR(r.measures.head_reach, x_stop, kRelative * x_stop) << s.name;
    EXPECT_NEAR(r.measures.track_reach, x_stop, kRelative * x_stop) << s.name;
    EXPECT_NEAR(r.measures.lateral_deviation, 0, 1e-9) << s.name;
    ASSERT_TRUE(r.measures.shaft_reversal_time.has_value()) << s.name;
    // The reversal time is found at the end of the step in which n changes sign, or
    // interpolated; allow one step.
    EXPECT_NEAR(*r.measures.shaft_reversal_time, ref.scalar.at("time_n_zero"), kStep) << s.name;
    for (const auto& [t, u] : ref.at.at("u")) {
      if (t >= t_stop) continue;  // the end sample is checked through the measures
      const CrashStopRow sample = sample_at(r, t);
      EXPECT_NEAR(sample.u, u, kRelative * ref.scalar.at("u0")) << s.name << " u at t = " << t;
      EXPECT_NEAR(sample.revolutions * 60, ref.at.at("n").at(t), kRelative * s.n0_rpm) << s.name << " n at t = " << t;
      EXPECT_NEAR(sample.advance, ref.at.at("x").at(t), kRelative * x_stop) << s.name << " x at t = " << t;
      EXPECT_NEAR(sample.thrust * (1 - kThrustDeduction), ref.at.at("effective_thrust").at(t) * 1e6,
                  kRelative * 1e6 * std::abs(ref.at.at("effective_thrust").at(0)))
          << s.name << " (1 - t) T at t = " << t;
    }
  }
}

// RK4 is fourth order: halving the step divides the error by about 16. The error at
// kStep, estimated as (y(dt) - y(dt/2)) 16/15, must be well inside kRelative.
TEST(CrashStopTanker, Rk4ErrorAtHalfASecondIsBelowTheTolerance) {
  const auto reference = read_reference();
  for (const Scenario& s : kScenarios) {
    const Reference& ref = reference.at(s.name);
    const CrashStopRun coarse = run(s, ref, 2 * kStep), mid = run(s, ref, kStep), fine = run(s, ref, kStep / 2);
    const double x = ref.scalar.at("head_reach");
    const double e_coarse = coarse.measures.head_reach - fine.measures.head_reach;
    const double e_mid = mid.measures.head_reach - fine.measures.head_reach;
    EXPECT_LT(std::abs(e_mid) * 16.0 / 15.0, 0.1 * kRelative * x) << s.name;
    // Against the reference the error also falls with the step.
    EXPECT_LE(std::abs(fine.measures.head_reach - x), std::abs(coarse.measures.head_reach - x) + 1e-9 * x) << s.name;
    std::printf("tanker %s: head reach dt 1 / 0.5 / 0.25 s: %.9g %.9g %.9g m (reference %.9g); "
                "time %.9g s (reference %.9g); diff ratio %.3g\n",
                s.name, coarse.measures.head_reach, mid.measures.head_reach, fine.measures.head_reach, x,
                mid.measures.time_to_stop, ref.scalar.at("time_to_stop"),
                e_mid != 0 ? e_coarse / e_mid : 0.0);
  }
}

}  // namespace
}  // namespace shipman
