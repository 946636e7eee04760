// Port/starboard mirror symmetry of the MMG model (docs/mmg.md): the MMG hull is symmetric,
// and only the propeller's wake (C_2 for beta_P > 0 and < 0) and the rudder's flow
// straightening (gamma_R for beta_R > 0 and < 0) tell the sides apart. Made equal, the
// 35 deg turns and the zig-zags to either side are mirror images; with the KVLCC2 values
// (C_2 1.6 / 1.1, gamma_R 0.640 / 0.395) they are not.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"

using namespace shipman;

namespace {

ShipData kvlcc2() { return load_ship_file(std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/kvlcc2-model.toml").ship; }

/// KVLCC2 with one C_2 and one gamma_R for both signs: the side-blind model.
ShipData symmetric_kvlcc2() {
  ShipData s = kvlcc2();
  s.model_as<MmgParameters>()->propeller.wake_c2_minus = s.model_as<MmgParameters>()->propeller.wake_c2_plus;
  s.model_as<MmgParameters>()->rudder.straightening_minus = s.model_as<MmgParameters>()->rudder.straightening_plus;
  return s;
}

PredictionSpec turns_35() {
  PredictionSpec spec;
  spec.turning_parameter_rudders = {units::rad(35.0)};  // to port, then to starboard
  return spec;
}

/// |a - b| relative to the scale of the quantity (its largest magnitude over the run).
void expect_close(double a, double b, double scale, const char* what, std::size_t k) {
  EXPECT_LE(std::abs(a - b), 1e-9 * scale) << what << " at sample " << k << ": " << a << " against " << b;
}

}  // namespace

class MmgMirror : public ::testing::TestWithParam<IntegratorKind> {};

TEST_P(MmgMirror, TurnsToEitherSideMirrorWhenC2AndGammaRAreSideBlind) {
  PredictionOptions o;
  o.integrator.kind = GetParam();
  const ShipData ship = symmetric_kvlcc2();
  const Prediction p = predict(ship, turns_35(), o);
  EXPECT_EQ(p.initial_rudder, 0.0);
  ASSERT_EQ(p.turning_parameters.size(), 2u);
  const auto& port = p.turning_parameters[0].run.trajectory;
  const auto& stbd = p.turning_parameters[1].run.trajectory;
  ASSERT_EQ(port.size(), stbd.size());
  ASSERT_GT(port.size(), 10u);
  const double L = ship.particulars.length_between_perpendiculars, U0 = ship.approach_speed;
  double r_scale = 0, psi_scale = 0;
  for (std::size_t k = 0; k < port.size(); ++k) {
    r_scale = std::max(r_scale, std::abs(port[k].x.r));
    psi_scale = std::max(psi_scale, std::abs(port[k].x.psi));
  }
  ASSERT_GT(psi_scale, units::rad(180));  // the turn went round
  for (std::size_t k = 0; k < port.size(); ++k) {
    EXPECT_NEAR(port[k].t, stbd[k].t, 1e-9 * port.back().t);
    expect_close(port[k].x.x0, stbd[k].x.x0, L, "x0", k);
    expect_close(port[k].x.y0, -stbd[k].x.y0, L, "y0", k);
    expect_close(port[k].x.psi, -stbd[k].x.psi, psi_scale, "psi", k);
    expect_close(port[k].x.u, stbd[k].x.u, U0, "u", k);
    expect_close(port[k].x.v, -stbd[k].x.v, U0, "v", k);
    expect_close(port[k].x.r, -stbd[k].x.r, r_scale, "r", k);
  }
  const auto& a = p.turning_parameters[0].parameters;
  const auto& b = p.turning_parameters[1].parameters;
  ASSERT_TRUE(a.tactical_diameter && b.tactical_diameter);
  EXPECT_NEAR(*a.tactical_diameter, *b.tactical_diameter, 1e-9 * L);
}

TEST_P(MmgMirror, ZigzagsStartedToEitherSideMirrorWhenSideBlind) {
  PredictionOptions o;
  o.integrator.kind = GetParam();
  PredictionSpec spec;
  spec.zigzags = {{units::rad(10.0), units::rad(10.0), -1, 200}, {units::rad(10.0), units::rad(10.0), 1, 200}};
  const Prediction p = predict(symmetric_kvlcc2(), spec, o);
  const auto& a = p.zigzags[0].measures.overshoots;
  const auto& b = p.zigzags[1].measures.overshoots;
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 2u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9 * std::abs(a[i]));
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, MmgMirror, ::testing::Values(IntegratorKind::Classic, IntegratorKind::Adaptive));

TEST(MmgMirror, Kvlcc2sSidedCoefficientsMakeTheSidesDiffer) {
  // The bundled KVLCC2: a starboard turn runs at beta_P, beta_R > 0 (C_2 1.6, gamma_R 0.640),
  // a port turn at < 0 (1.1, 0.395). The independent reference script gives the steady
  // turning diameters 2.317 L (starboard) and 2.250 L (port), the tactical diameters
  // 3.114 L and 3.100 L, the first 10/10 overshoots 4.98 and 7.11 deg
  // (tests/golden/reference, d = 0.455 m): asserted here only that they differ, by more
  // than a tenth of those differences.
  const Prediction p = predict(kvlcc2(), turns_35(), PredictionOptions{});
  const auto& port = p.turning_parameters[0].parameters;
  const auto& stbd = p.turning_parameters[1].parameters;
  ASSERT_TRUE(port.steady_radius && stbd.steady_radius && port.tactical_diameter && stbd.tactical_diameter);
  EXPECT_GT(std::abs(*stbd.steady_radius - *port.steady_radius) / *port.steady_radius, 0.003);
  EXPECT_GT(std::abs(*stbd.tactical_diameter - *port.tactical_diameter) / *port.tactical_diameter, 0.0005);
  PredictionSpec spec;
  spec.zigzags = {{units::rad(10.0), units::rad(10.0), -1, 200}, {units::rad(10.0), units::rad(10.0), 1, 200}};
  const Prediction z = predict(kvlcc2(), spec, PredictionOptions{});
  ASSERT_FALSE(z.zigzags[0].measures.overshoots.empty());
  ASSERT_FALSE(z.zigzags[1].measures.overshoots.empty());
  EXPECT_GT(std::abs(z.zigzags[0].measures.overshoots[0] - z.zigzags[1].measures.overshoots[0]), units::rad(0.2));
}
