#include "shipman/io/mmg_parameter_list.hpp"

namespace shipman {

std::vector<MmgParameterRow> mmg_parameter_rows(const MmgParameters& p, double revolutions) {
  using enum MmgParameterGroup;
  const MmgHullDerivatives& h = p.hull;
  const MmgPropeller& pr = p.propeller;
  const MmgRudder& r = p.rudder;
  return {
      {Ship, "mmg", "draft", "d", p.draft, "m", "_m"},
      {Ship, "mmg", "displacement_volume", "nabla", p.displacement_volume, "m3", "_m3"},
      {Ship, "mmg", "x_G", "x_G", p.xg, "m", "_m"},
      {Ship, "mmg", "k_zz", "k_zz", p.yaw_gyradius, "m", "_m"},
      {AddedMass, "mmg", "m_x", "m'_x", p.added_mass_x, "", ""},
      {AddedMass, "mmg", "m_y", "m'_y", p.added_mass_y, "", ""},
      {AddedMass, "mmg", "J_z", "J'_z", p.added_inertia, "", ""},
      {Hull, "mmg.hull", "R_0", "R'_0", h.R0, "", ""},
      {Hull, "mmg.hull", "X_vv", "X'_vv", h.X_vv, "", ""},
      {Hull, "mmg.hull", "X_vr", "X'_vr", h.X_vr, "", ""},
      {Hull, "mmg.hull", "X_rr", "X'_rr", h.X_rr, "", ""},
      {Hull, "mmg.hull", "X_vvvv", "X'_vvvv", h.X_vvvv, "", ""},
      {Hull, "mmg.hull", "Y_v", "Y'_v", h.Y_v, "", ""},
      {Hull, "mmg.hull", "Y_r", "Y'_r", h.Y_r, "", ""},
      {Hull, "mmg.hull", "Y_vvv", "Y'_vvv", h.Y_vvv, "", ""},
      {Hull, "mmg.hull", "Y_vvr", "Y'_vvr", h.Y_vvr, "", ""},
      {Hull, "mmg.hull", "Y_vrr", "Y'_vrr", h.Y_vrr, "", ""},
      {Hull, "mmg.hull", "Y_rrr", "Y'_rrr", h.Y_rrr, "", ""},
      {Hull, "mmg.hull", "N_v", "N'_v", h.N_v, "", ""},
      {Hull, "mmg.hull", "N_r", "N'_r", h.N_r, "", ""},
      {Hull, "mmg.hull", "N_vvv", "N'_vvv", h.N_vvv, "", ""},
      {Hull, "mmg.hull", "N_vvr", "N'_vvr", h.N_vvr, "", ""},
      {Hull, "mmg.hull", "N_vrr", "N'_vrr", h.N_vrr, "", ""},
      {Hull, "mmg.hull", "N_rrr", "N'_rrr", h.N_rrr, "", ""},
      {Propeller, "mmg.propeller", "D_P", "D_P", pr.diameter, "m", "_m"},
      {Propeller, "mmg.propeller", "K_T", "k_0", pr.kt[0], "", ""},
      {Propeller, "mmg.propeller", "K_T", "k_1", pr.kt[1], "", ""},
      {Propeller, "mmg.propeller", "K_T", "k_2", pr.kt[2], "", ""},
      {Propeller, "mmg.propeller", "t_P", "t_P", pr.thrust_deduction, "", ""},
      {Propeller, "mmg.propeller", "w_P0", "w_P0", pr.wake_fraction, "", ""},
      {Propeller, "mmg.propeller", "x_P", "x'_P", pr.position, "", ""},
      {Propeller, "mmg.propeller", "C_1", "C_1", pr.wake_c1, "", ""},
      {Propeller, "mmg.propeller", "C_2_plus", "C_2+", pr.wake_c2_plus, "", ""},
      {Propeller, "mmg.propeller", "C_2_minus", "C_2-", pr.wake_c2_minus, "", ""},
      {Propeller, "mmg.propeller", "n_P", "n_P", revolutions, "rev/s", "_rev_s"},
      {Rudder, "mmg.rudder", "A_R", "A_R", r.area, "m2", "_m2"},
      {Rudder, "mmg.rudder", "H_R", "H_R", r.height, "m", "_m"},
      {Rudder, "mmg.rudder", "x_R", "x'_R", r.position, "", ""},
      {Rudder, "mmg.rudder", "t_R", "t_R", r.thrust_deduction, "", ""},
      {Rudder, "mmg.rudder", "a_H", "a_H", r.force_increase, "", ""},
      {Rudder, "mmg.rudder", "x_H", "x'_H", r.force_position, "", ""},
      {Rudder, "mmg.rudder", "f_alpha", "f_alpha", r.lift_gradient, "1/rad", ""},
      {Rudder, "mmg.rudder", "epsilon", "epsilon", r.flow_straightening_propeller, "", ""},
      {Rudder, "mmg.rudder", "kappa", "kappa", r.propeller_race, "", ""},
      {Rudder, "mmg.rudder", "l_R", "l'_R", r.lateral_position, "", ""},
      {Rudder, "mmg.rudder", "gamma_R_plus", "gamma_R+", r.straightening_plus, "", ""},
      {Rudder, "mmg.rudder", "gamma_R_minus", "gamma_R-", r.straightening_minus, "", ""},
  };
}

std::string_view mmg_group_name(MmgParameterGroup g) { return name_of(g); }

}  // namespace shipman
