// The MMG model (docs/mmg.md): each hull derivative multiplies its own monomial, the
// propeller's wake and the rudder's inflow take the branch the paper's signs choose, the
// rudder turns the ship the way shipman's sign says, the accelerations solve the motion
// equations at midship, and the linear derivatives handed to the stability analysis carry
// the MMG's d/L scale and the rigid body.

#include <gtest/gtest.h>

#include <cmath>

#include "shipman/core/units.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/model/mmg.hpp"

using namespace shipman;

namespace {

constexpr double kL = 7.0, kU0 = 1.179;

/// The KVLCC2 L7 parameters of data/ships/kvlcc2-model.toml (Yasukawa & Yoshimura 2015).
MmgParameters kvlcc2() {
  MmgParameters p;
  p.draft = 0.46;
  p.displacement_volume = 3.27;
  p.water_density = 1000;
  p.xg = 0.25;
  p.yaw_gyradius = 1.75;
  p.added_mass_x = 0.022;
  p.added_mass_y = 0.223;
  p.added_inertia = 0.011;
  p.hull = {0.022, -0.040, 0.002, 0.011, 0.771, -0.315, 0.083, -1.607, 0.379, -0.391, 0.008,
            -0.137, -0.049, -0.030, -0.294, 0.055, -0.013};
  p.propeller.diameter = 0.216;
  p.propeller.kt = {0.2931, -0.2753, -0.1385};
  p.propeller.thrust_deduction = 0.220;
  p.propeller.wake_fraction = 0.40;
  p.propeller.position = -0.48;
  p.propeller.wake_c1 = 2.0;
  p.propeller.wake_c2_plus = 1.6;
  p.propeller.wake_c2_minus = 1.1;
  MmgRudder& r = p.rudder;
  r.area = 0.0539;
  r.height = 0.345;
  r.position = -0.5;
  r.thrust_deduction = 0.387;
  r.force_increase = 0.312;
  r.force_position = -0.464;
  r.lift_gradient = 2.747;
  r.flow_straightening_propeller = 1.09;
  r.propeller_race = 0.50;
  r.lateral_position = -0.710;
  r.straightening_plus = 0.640;
  r.straightening_minus = 0.395;
  return p;
}

TEST(MmgModel, EachHullDerivativeMultipliesItsOwnMonomial) {
  const double u = 1.1, v = -0.12, r = 0.03;
  const double U = std::hypot(u, v), vp = v / U, rp = r * kL / U;
  const MmgParameters base = kvlcc2();
  const double q = 0.5 * base.water_density * kL * base.draft * U * U;
  struct Case {
    double MmgHullDerivatives::*field;
    char equation;
    double monomial;
  };
  const Case cases[] = {
      {&MmgHullDerivatives::X_vv, 'X', vp * vp},          {&MmgHullDerivatives::X_vr, 'X', vp * rp},
      {&MmgHullDerivatives::X_rr, 'X', rp * rp},          {&MmgHullDerivatives::X_vvvv, 'X', std::pow(vp, 4)},
      {&MmgHullDerivatives::Y_v, 'Y', vp},                {&MmgHullDerivatives::Y_r, 'Y', rp},
      {&MmgHullDerivatives::Y_vvv, 'Y', std::pow(vp, 3)}, {&MmgHullDerivatives::Y_vvr, 'Y', vp * vp * rp},
      {&MmgHullDerivatives::Y_vrr, 'Y', vp * rp * rp},    {&MmgHullDerivatives::Y_rrr, 'Y', std::pow(rp, 3)},
      {&MmgHullDerivatives::N_v, 'N', vp},                {&MmgHullDerivatives::N_r, 'N', rp},
      {&MmgHullDerivatives::N_vvv, 'N', std::pow(vp, 3)}, {&MmgHullDerivatives::N_vvr, 'N', vp * vp * rp},
      {&MmgHullDerivatives::N_vrr, 'N', vp * rp * rp},    {&MmgHullDerivatives::N_rrr, 'N', std::pow(rp, 3)},
  };
  for (const Case& k : cases) {
    MmgParameters p = base;
    p.hull = {};
    p.hull.*k.field = 0.37;
    const Forces h = MmgModel(p, kL, kU0).force_parts(u, v, r, 0.1).hull;
    const double expected = 0.37 * k.monomial * q * (k.equation == 'N' ? kL : 1.0);
    const double got = k.equation == 'X' ? h.X : k.equation == 'Y' ? h.Y : h.N;
    EXPECT_NEAR(got, expected, 1e-12 * std::abs(expected)) << k.equation;
    // and nothing in the other equations
    if (k.equation != 'X') EXPECT_EQ(h.X, 0.0);
    if (k.equation != 'Y') EXPECT_EQ(h.Y, 0.0);
    if (k.equation != 'N') EXPECT_EQ(h.N, 0.0);
  }
  MmgParameters p = base;
  p.hull = {};
  p.hull.R0 = 0.022;
  EXPECT_NEAR(MmgModel(p, kL, kU0).force_parts(u, v, r, 0).hull.X, -0.022 * q, 1e-12 * q);
}

TEST(MmgModel, SelfPropulsionBalancesTheResistance) {
  const MmgModel m(kvlcc2(), kL, kU0);
  const MmgSelfPropulsion s = m.self_propulsion();
  EXPECT_TRUE(s.solved);
  EXPECT_GT(s.revolutions, 5.0);
  EXPECT_LT(s.revolutions, 30.0);
  EXPECT_NEAR((1 - 0.220) * s.thrust, s.resistance, 1e-9 * s.resistance);
  EXPECT_NEAR(s.surge_force, 0.0, 1e-9 * s.resistance);
  EXPECT_NEAR(s.wake, 0.60, 1e-15);
  EXPECT_NEAR(s.advance, kU0 * 0.60 / (s.revolutions * 0.216), 1e-12);
  // The straight course is then an equilibrium with the rudder amidships.
  const auto a = m.accelerations(kU0, 0, 0, 0);
  for (double x : a) EXPECT_NEAR(x, 0.0, 1e-12);
  EXPECT_NEAR(m.neutral_rudder(), 0.0, 1e-12);
  // Given revolutions are used as given.
  MmgParameters p = kvlcc2();
  p.propeller.revolutions = 12.5;
  EXPECT_EQ(MmgModel(p, kL, kU0).revolutions(), 12.5);
  EXPECT_FALSE(MmgModel(p, kL, kU0).self_propulsion().solved);
}

TEST(MmgModel, WakeAndRudderInflowTakeTheBranchOfTheirAngle) {
  // A huge C_1 saturates the wake change: (1 - w_P) = (1 - w_P0) C_2 of the side of beta_P.
  MmgParameters p = kvlcc2();
  p.propeller.wake_c1 = 1e9;
  const MmgModel m(p, kL, kU0);
  // v > 0 (to starboard) at r = 0: beta = atan(-v/u) < 0, beta_P = beta < 0: C_2_minus.
  EXPECT_NEAR(m.flow(kU0, 0.1, 0, 0).wake, 0.6 * 1.1, 1e-12);
  EXPECT_NEAR(m.flow(kU0, -0.1, 0, 0).wake, 0.6 * 1.6, 1e-12);
  // beta_R = beta - l'_R r': gamma_R_plus for beta_R > 0 (v < 0), gamma_R_minus below.
  const double U = std::hypot(kU0, 0.1), beta = std::atan2(0.1, kU0);
  EXPECT_NEAR(m.flow(kU0, -0.1, 0, 0).rudder_inflow_v, U * 0.640 * beta, 1e-12);
  EXPECT_NEAR(m.flow(kU0, 0.1, 0, 0).rudder_inflow_v, -U * 0.395 * beta, 1e-12);
  // A yaw rate alone: beta_P = -x'_P r' (> 0 for r > 0 with x'_P < 0), beta_R = -l'_R r'.
  const double r = 0.05, rp = r * kL / kU0;
  EXPECT_NEAR(m.flow(kU0, 0, r, 0).rudder_inflow_v, kU0 * 0.640 * (0.710 * rp), 1e-12);
  EXPECT_NEAR(m.flow(kU0, 0, r, 0).wake, 0.6 * 1.6, 1e-12);
}

TEST(MmgModel, APortRudderTurnsTheShipToPort) {
  // shipman's rudder angle is + to port (docs/conventions.md); the paper's delta is + to
  // starboard. A port rudder pushes the stern to starboard (+Y) and the bow to port (-N).
  const MmgModel m(kvlcc2(), kL, kU0);
  const MmgForceParts f = m.force_parts(kU0, 0, 0, units::rad(10));
  EXPECT_GT(f.rudder.Y, 0);
  EXPECT_LT(f.rudder.N, 0);
  EXPECT_LT(f.rudder.X, 0);  // the rudder's drag, either side
  EXPECT_LT(m.force_parts(kU0, 0, 0, units::rad(-10)).rudder.X, 0);
  EXPECT_LT(m.accelerations(kU0, 0, 0, units::rad(10))[2], 0);
  EXPECT_GT(m.accelerations(kU0, 0, 0, units::rad(-10))[2], 0);
  // F_N = 1/2 rho A_R U_R^2 f_alpha sin(alpha_R); on the straight course alpha_R = the paper's delta.
  const MmgFlow fl = m.flow(kU0, 0, 0, units::rad(10));
  EXPECT_NEAR(fl.rudder_incidence, units::rad(-10), 1e-15);
  EXPECT_NEAR(fl.normal_force, 0.5 * 1000 * 0.0539 * fl.rudder_inflow_u * fl.rudder_inflow_u * 2.747 * std::sin(units::rad(-10)),
              1e-12);
}

TEST(MmgModel, AccelerationsSolveTheMotionEquationsAtMidship) {
  const MmgParameters p = kvlcc2();
  const MmgModel m(p, kL, kU0);
  const double u = 1.0, v = 0.08, r = -0.04, delta = units::rad(-20);
  const auto a = m.accelerations(u, v, r, delta);
  const Forces f = m.forces(u, v, r, delta);
  const double mass = p.water_density * p.displacement_volume;
  const double scale = 0.5 * p.water_density * kL * kL * p.draft;
  const double mx = p.added_mass_x * scale, my = p.added_mass_y * scale, jz = p.added_inertia * scale * kL * kL;
  const double izg = mass * p.yaw_gyradius * p.yaw_gyradius, xg = p.xg;
  // The paper's eq. (4).
  EXPECT_NEAR((mass + mx) * a[0] - (mass + my) * v * r - xg * mass * r * r, f.X, 1e-9 * std::abs(f.X));
  EXPECT_NEAR((mass + my) * a[1] + (mass + mx) * u * r + xg * mass * a[2], f.Y, 1e-9 * std::abs(f.Y));
  EXPECT_NEAR((izg + xg * xg * mass + jz) * a[2] + xg * mass * (a[1] + u * r), f.N, 1e-9 * std::abs(f.N));
  EXPECT_DOUBLE_EQ(m.mass(), mass);
}

TEST(MmgModel, LinearDerivativesCarryTheDraftScaleAndTheRigidBody) {
  // Without the rudder's and the propeller's side forces (a vanishing rudder), the 1965
  // linear derivatives are the MMG ones times d/L, with -(m + m_x) in YR and -m x_G in NR.
  MmgParameters p = kvlcc2();
  p.rudder.area = 1e-12;
  const MmgModel m(p, kL, kU0);
  const Coefficients c = m.linear_derivatives();
  const double dl = p.draft / kL, mass_scale = 0.5 * p.water_density * std::pow(kL, 3);
  const double mass = p.water_density * p.displacement_volume / mass_scale;
  const double mx = p.added_mass_x * dl, my = p.added_mass_y * dl;
  EXPECT_NEAR(c[Coef::YV], p.hull.Y_v * dl, 1e-7);
  EXPECT_NEAR(c[Coef::NV], p.hull.N_v * dl, 1e-7);
  EXPECT_NEAR(c[Coef::YR], p.hull.Y_r * dl - (mass + mx), 1e-7);
  EXPECT_NEAR(c[Coef::NR], p.hull.N_r * dl - mass * p.xg / kL, 1e-7);
  EXPECT_NEAR(c[Coef::YVDOT], mass + my, 1e-12);
  EXPECT_NEAR(c[Coef::XUDOT], mass + mx, 1e-12);
  EXPECT_NEAR(c[Coef::YRDOT], mass * p.xg / kL, 1e-12);
  EXPECT_NEAR(std::abs(c[Coef::YD]), 0.0, 1e-9);
  // With the rudder: YD > 0 and ND < 0 in shipman's sign, as for every Abkowitz set.
  const Coefficients with = MmgModel(kvlcc2(), kL, kU0).linear_derivatives();
  EXPECT_GT(with[Coef::YD], 0);
  EXPECT_LT(with[Coef::ND], 0);
}

TEST(HullModel, DispatchesToTheModelItHolds) {
  const MmgModel mmg(kvlcc2(), kL, kU0);
  const HullModel hull = mmg;
  EXPECT_NE(hull.get_if<MmgModel>(), nullptr);
  EXPECT_EQ(hull.get_if<AbkowitzModel>(), nullptr);
  EXPECT_EQ(hull.length(), kL);
  EXPECT_EQ(hull.approach_speed(), kU0);
  EXPECT_EQ(hull.approach_revolutions(), mmg.revolutions());
  const auto a = hull.accelerations(1.0, 0.05, 0.01, 0.2), b = mmg.accelerations(1.0, 0.05, 0.01, 0.2);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a[i], b[i]);
}

}  // namespace
