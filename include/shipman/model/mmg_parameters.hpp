#pragma once
/// The MMG standard method's data as a ship file's `[mmg]` tables give it (docs/mmg.md
/// sections 2-5, Yasukawa & Yoshimura 2015 eqs. 7-25), in SI. Plain data, one alternative of
/// HullData; the model is model/mmg.hpp.

#include <array>
#include <optional>
#include <string_view>

namespace shipman {

/// The hull's resistance and manoeuvring derivatives, the paper's eq. (7): X'_H, Y'_H over
/// 1/2 rho L d U^2, N'_H over 1/2 rho L^2 d U^2, in v'_m = v_m/U and r' = r L/U.
struct MmgHullDerivatives {
  double R0 = 0;  ///< R'_0, straight-ahead resistance coefficient (X'_H = -R'_0 + ...)
  double X_vv = 0, X_vr = 0, X_rr = 0, X_vvvv = 0;
  double Y_v = 0, Y_r = 0, Y_vvv = 0, Y_vvr = 0, Y_vrr = 0, Y_rrr = 0;
  double N_v = 0, N_r = 0, N_vvv = 0, N_vvr = 0, N_vrr = 0, N_rrr = 0;
};

/// The propeller, the paper's eqs. (8)-(16).
struct MmgPropeller {
  double diameter = 0;                ///< D_P [m]
  std::array<double, 3> kt{};         ///< k0, k1, k2 of K_T(J_P) = k0 + k1 J_P + k2 J_P^2
  double thrust_deduction = 0;        ///< t_P
  double wake_fraction = 0;           ///< w_P0, on a straight course
  double position = 0;                ///< x'_P = x_P / L, from midship, + forward
  double wake_c1 = 0;                 ///< C_1 of the wake change with beta_P
  double wake_c2_plus = 1;            ///< C_2 for beta_P > 0
  double wake_c2_minus = 1;           ///< C_2 for beta_P < 0
  std::optional<double> revolutions;  ///< n_P [rev/s], constant; unset: the self-propulsion point at U0
};

/// The rudder, the paper's eqs. (18)-(25).
struct MmgRudder {
  double area = 0;                 ///< A_R [m^2]
  double height = 0;               ///< H_R, rudder span [m]
  double position = -0.5;          ///< x'_R = x_R / L (-0.5: the aft perpendicular)
  double thrust_deduction = 0;     ///< t_R, steering resistance deduction
  double force_increase = 0;       ///< a_H, the hull's share of the rudder force
  double force_position = 0;       ///< x'_H = x_H / L, where that share acts
  double lift_gradient = 0;        ///< f_alpha, normal-force lift gradient [1/rad]
  double flow_straightening_propeller = 0;  ///< epsilon = (1 - w_R) / (1 - w_P)
  double propeller_race = 0;       ///< kappa, the race's acceleration at the rudder
  double lateral_position = 0;     ///< l'_R, the effective longitudinal position for v_R
  double straightening_plus = 0;   ///< gamma_R for beta_R > 0
  double straightening_minus = 0;  ///< gamma_R for beta_R < 0
};

/// Everything of the MMG model beyond L, U0: the ship file's `[mmg]` tables, in SI.
struct MmgParameters {
  static constexpr std::string_view kType = "mmg";  ///< its `[model] type`
  /// Its propeller is [mmg.propeller]: the ship file's [propeller] keys are not its.
  static constexpr bool kOwnPropeller = true;
  double draft = 0;                ///< d [m]
  double displacement_volume = 0;  ///< nabla [m^3]; m = rho nabla
  double water_density = 0;        ///< rho [kg/m^3]
  double xg = 0;                   ///< x_G, centre of gravity from midship, + forward [m]
  double yaw_gyradius = 0;         ///< k_zz: I_zG = m k_zz^2 [m]
  double added_mass_x = 0;         ///< m'_x = m_x / (1/2 rho L^2 d)
  double added_mass_y = 0;         ///< m'_y = m_y / (1/2 rho L^2 d)
  double added_inertia = 0;        ///< J'_z = J_z / (1/2 rho L^4 d)
  MmgHullDerivatives hull;
  MmgPropeller propeller;
  MmgRudder rudder;
};

}  // namespace shipman
