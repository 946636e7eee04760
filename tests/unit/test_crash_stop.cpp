// The crash stop's engine, propeller and hull reduced to cases with known answers
// (docs/stopping.md section 6).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "../support/reference.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/stopping/crash_stop.hpp"
#include <filesystem>

namespace shipman {
namespace {

// A stop reduced to the closed form: R = k u^2, the thrust c n|n| with the revolutions
// imposed, reversed at once to a constant astern thrust T. Then
//   M du/dt = -k u^2 - T,  x = M / (2k) ln(1 + k u0^2 / T),  t = M / sqrt(k T) atan(u0 sqrt(k / T)).
struct ClosedFormStop {
  ShipFile file = load_ship_file(std::filesystem::path(SHIPMAN_SOURCE_DIR) / "data/ships/mariner.toml");
  HullModel hull = hull_model(file.ship, symmetric(file.ship.model_as<AbkowitzData>()->coefficients));
  // Without the propeller's asymmetry (Y0 = N0 = 0) the straight stop stays straight.
  static Coefficients symmetric(Coefficients c) {
    c[Coef::Y0] = 0;
    c[Coef::N0] = 0;
    return c;
  }
  StoppingData data;
  double k = 0;  // R / u^2 [kg/m]

  explicit ClosedFormStop(double astern_fraction, double reversal_time = 0) {
    const double u0 = hull.approach_speed();
    data.water_density = 1025;
    data.hull.draft = 7.3;
    data.hull.cross_flow_drag = 0.8;
    data.hull.blend_low = 0.25;
    data.hull.blend_high = 0.5;
    data.hull.resistance_speeds = {u0};
    data.hull.resistance = {5e5};
    k = 5e5 / (u0 * u0);
    data.propeller.form = StoppingPropellerForm::ThrustPolynomial;
    data.propeller.polynomial.length = hull.length();
    data.propeller.polynomial.water_density = 1025;
    data.propeller.polynomial.thrust.coefficients = {0, 0, 1e-3};
    data.propeller.polynomial.torque = PropellerPolynomial{PropellerPolynomialKind::SpeedRevolutions, {0, 0, 1e-4}};
    data.engine.kind = EngineKind::Revolutions;
    data.engine.revolutions.astern_revolutions = astern_fraction;
    data.engine.revolutions.reversal_time = reversal_time;
    data.time_limit = 5000;
  }
};

TEST(CrashStop, StraightStopMatchesTheClosedForm) {
  for (double fraction : {0.5, 1.0}) {
    ClosedFormStop s(fraction);
    const StoppingModel model(s.hull, s.data);
    const double u0 = s.hull.approach_speed();
    const double n0 = model.approach().revolutions;
    const double T = s.k * u0 * u0 * fraction * fraction;  // astern thrust magnitude: c (f n0)^2 = f^2 R(u0)
    const double M = model.surge_mass();
    const auto run = run_crash_stop(model, State{u0, 0, 0, 0, 0, 0}, 0, SteeringGear{1, 0, 1});
    ASSERT_TRUE(run.measures.stopped) << run.result.message;
    const double x = M / (2 * s.k) * std::log(1 + s.k * u0 * u0 / T);
    const double t = M / std::sqrt(s.k * T) * std::atan(u0 * std::sqrt(s.k / T));
    EXPECT_NEAR(run.measures.head_reach, x, 1e-6 * x) << "astern " << fraction;
    EXPECT_NEAR(run.measures.track_reach, x, 1e-6 * x);
    EXPECT_NEAR(run.measures.time_to_stop, t, 1e-6 * t);
    EXPECT_NEAR(run.measures.lateral_deviation, 0, 1e-9);
    EXPECT_GT(n0, 0);
  }
}

// The same stop with the revolutions ramped linearly from n0 to -f n0 over t_r (shipman's
// `revolutions` engine): the thrust c n|n| then falls as a quadratic, not linearly, so the
// thrust-ramp series of closed_form_stop.py does not apply. Compared instead with the
// independent integration tests/golden/data/revolutions_ramp_stop.csv
// (tests/golden/reference/revolutions_ramp_stop.py, DOP853 at rtol 1e-12), which is
// non-dimensional: x = X M/k, t = S M/(k u0), t_r = eps M/(k u0). The step is t_r/100, so
// the ramp's kink at t_r is a step end and RK4 keeps its fourth order (error below 1e-9
// relative at this step); 1e-7 relative is the tolerance. The first-order value
// x0 + u0 t_r m (m the ramp's equivalent delay, 1/2 for f = 1) is checked at the error the
// table states for it, which falls as eps^2.
TEST(CrashStop, RevolutionsRampMatchesTheIndependentIntegration) {
  const auto table = [] {
    std::vector<test::Row> rows;
    std::ifstream in(std::string(SHIPMAN_REFERENCE_DIR) + "/revolutions_ramp_stop.csv");
    std::string line;
    std::vector<std::string> header;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      const auto cells = test::split_csv_line(line);
      if (header.empty()) {
        header = cells;
        continue;
      }
      test::Row row;
      for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = cells.at(i);
      rows.push_back(row);
    }
    return rows;
  }();
  ASSERT_EQ(table.size(), 6u);
  for (const auto& row : table) {
    const double f = test::num(row, "f"), eps = test::num(row, "eps");
    ClosedFormStop probe(f);
    const StoppingModel probe_model(probe.hull, probe.data);
    const double M = probe_model.surge_mass(), u0 = probe.hull.approach_speed();
    const double t_r = eps * M / (probe.k * u0);
    ClosedFormStop s(f, t_r);
    const StoppingModel model(s.hull, s.data);
    CrashStopOptions options;
    options.time_step = t_r / 100;
    const auto run = run_crash_stop(model, State{u0, 0, 0, 0, 0, 0}, 0, SteeringGear{1, 0, 1}, options);
    ASSERT_TRUE(run.measures.stopped) << run.result.message;
    const double x = test::num(row, "X_numeric") * M / s.k, t = test::num(row, "S_numeric") * M / (s.k * u0);
    EXPECT_NEAR(run.measures.head_reach, x, 1e-7 * x) << "f " << f << " eps " << eps;
    EXPECT_NEAR(run.measures.time_to_stop, t, 1e-7 * t) << "f " << f << " eps " << eps;
    // The first-order estimate, at the error the table gives it (plus the integration's).
    const double x1 = test::num(row, "X_first_order") * M / s.k;
    EXPECT_NEAR(x1, run.measures.head_reach, (std::abs(test::num(row, "X_rel_err_first_order")) * 1.01 + 1e-7) * x);
    std::printf("revolutions ramp f %.2f eps %.3f (t_r %.1f s): head reach %.4f m (reference %.4f), "
                "first order x0 + %.3f u0 t_r %.4f m\n",
                f, eps, t_r, run.measures.head_reach, x, test::num(row, "m"), x1);
  }
}

TEST(CrashStop, AStopNotEndedInTheTimeLimitSaysSoAndWhatToCheck) {
  ClosedFormStop s(0.5);
  s.data.time_limit = 10;  // the closed-form stop takes minutes
  const StoppingModel model(s.hull, s.data);
  const auto run = run_crash_stop(model, State{s.hull.approach_speed(), 0, 0, 0, 0, 0}, 0, SteeringGear{1, 0, 1});
  EXPECT_FALSE(run.measures.stopped);
  EXPECT_EQ(run.result.outcome, Outcome::TimeLimited);
  EXPECT_NE(run.result.message.find("after 10 s of full astern (stopping.time_limit)"), std::string::npos)
      << run.result.message;
  EXPECT_NE(run.result.message.find("[stopping.engine]"), std::string::npos) << run.result.message;
}

}  // namespace
}  // namespace shipman
