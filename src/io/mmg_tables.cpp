// The ship file's [mmg] tables (docs/ship-file.md section 6); Fujii's f_alpha from the rudder's
// aspect ratio (docs/mmg.md section 6).
#include "io/mmg_tables.hpp"

#include <fmt/format.h>
#include <string>

#include "io/toml_text.hpp"

namespace shipman {
namespace {

using toml_reader::Problems;
using toml_reader::Section;
using units::Dimension;

/// The table `name` inside `parent`'s table, as "mmg.NAME"; a missing one is reported.
Section subsection(Problems& d, Section& parent, const toml::table* parent_table, const char* name) {
  parent.allow(name);
  const std::string key = parent.key(name);
  const toml::node* n = parent_table ? parent_table->get(name) : nullptr;
  if (!n) {
    if (parent_table) d.add(parent.line(), key, fmt::format("missing section [{}]", key));
    return Section(d, nullptr, key, parent.line());
  }
  if (!n->is_table()) {
    d.add(toml_text::line_of(*n), key, fmt::format("expected a table [{}]", key));
    return Section(d, nullptr, key, toml_text::line_of(*n));
  }
  return Section(d, n->as_table(), key, toml_text::line_of(*n));
}

void read_hull(Section& s, MmgHullDerivatives& h) {
  auto get = [&](const char* key, double& into) { into = s.number(key, true).value_or(0); };
  get("R_0", h.R0);
  get("X_vv", h.X_vv);
  get("X_vr", h.X_vr);
  get("X_rr", h.X_rr);
  get("X_vvvv", h.X_vvvv);
  get("Y_v", h.Y_v);
  get("Y_r", h.Y_r);
  get("Y_vvv", h.Y_vvv);
  get("Y_vvr", h.Y_vvr);
  get("Y_vrr", h.Y_vrr);
  get("Y_rrr", h.Y_rrr);
  get("N_v", h.N_v);
  get("N_r", h.N_r);
  get("N_vvv", h.N_vvv);
  get("N_vvr", h.N_vvr);
  get("N_vrr", h.N_vrr);
  get("N_rrr", h.N_rrr);
  s.finish();
}

void read_propeller(Problems& d, Section& s, MmgPropeller& p) {
  p.diameter = s.quantity("D_P", Dimension::Length, true).value_or(0);
  if (const auto kt = s.numbers("K_T", true)) {
    if (kt->size() != 3)
      d.add(s.key_line("K_T"), s.key("K_T"),
            fmt::format("expected the three coefficients [k0, k1, k2] of K_T = k0 + k1 J + k2 J^2, found {} numbers",
                        kt->size()));
    else
      p.kt = {(*kt)[0], (*kt)[1], (*kt)[2]};
  }
  p.thrust_deduction = s.number("t_P", true).value_or(0);
  p.wake_fraction = s.number("w_P0", true).value_or(0);
  p.position = s.number("x_P", true, "x'_P = x_P/L, a number").value_or(0);
  p.wake_c1 = s.number("C_1", true).value_or(0);
  p.wake_c2_plus = s.number("C_2_plus", true).value_or(1);
  p.wake_c2_minus = s.number("C_2_minus", true).value_or(1);
  p.revolutions = s.quantity("n_P", Dimension::RotationRate, false);
  s.finish();
}

void read_rudder(Problems& d, Section& s, MmgRudder& r) {
  r.area = s.quantity("A_R", Dimension::Area, true).value_or(0);
  r.height = s.quantity("H_R", Dimension::Length, true).value_or(0);
  r.position = s.number("x_R", true, "x'_R = x_R/L, a number").value_or(-0.5);
  r.thrust_deduction = s.number("t_R", true).value_or(0);
  r.force_increase = s.number("a_H", true).value_or(0);
  r.force_position = s.number("x_H", true, "x'_H = x_H/L, a number").value_or(0);
  const auto f_alpha = s.number("f_alpha", false);
  const auto aspect = s.number("aspect_ratio", false);
  if (f_alpha && aspect) {
    d.add(s.key_line("aspect_ratio"), s.key("aspect_ratio"),
          "give f_alpha or aspect_ratio (Fujii's f_alpha = 6.13 L/(L + 2.25)), not both");
    r.lift_gradient = *f_alpha;  // one problem, not a second one on f_alpha
  } else if (f_alpha)
    r.lift_gradient = *f_alpha;
  else if (aspect)
    r.lift_gradient = *aspect > 0 ? 6.13 * *aspect / (*aspect + 2.25) : 0;  // Fujii's formula, the paper's eq. (19)
  else
    d.add(s.line(), s.key("f_alpha"), "missing; give the rudder's lift gradient f_alpha or its aspect_ratio");
  if (aspect && !(*aspect > 0))
    d.add(s.key_line("aspect_ratio"), s.key("aspect_ratio"), fmt::format("must be positive, found {}", *aspect));
  r.flow_straightening_propeller = s.number("epsilon", true).value_or(0);
  r.propeller_race = s.number("kappa", true).value_or(0);
  r.lateral_position = s.number("l_R", true, "l'_R, a number").value_or(0);
  r.straightening_plus = s.number("gamma_R_plus", true).value_or(0);
  r.straightening_minus = s.number("gamma_R_minus", true).value_or(0);
  s.finish();
}

}  // namespace

MmgParameters read_mmg_tables(Problems& d, Section& top, const toml::table& root, std::optional<double> water_density) {
  MmgParameters p;
  Section s = toml_reader::section(d, top, root, "mmg", true);
  const toml::table* table = s.present() ? root.get("mmg")->as_table() : nullptr;
  p.draft = s.quantity("draft", Dimension::Length, true).value_or(0);
  p.displacement_volume = s.quantity("displacement_volume", Dimension::Volume, true).value_or(0);
  p.xg = s.quantity("x_G", Dimension::Length, true).value_or(0);
  p.yaw_gyradius = s.quantity("k_zz", Dimension::Length, true).value_or(0);
  p.added_mass_x = s.number("m_x", true, "m'_x, a number").value_or(0);
  p.added_mass_y = s.number("m_y", true, "m'_y, a number").value_or(0);
  p.added_inertia = s.number("J_z", true, "J'_z, a number").value_or(0);
  Section hull = subsection(d, s, table, "hull");
  read_hull(hull, p.hull);
  Section propeller = subsection(d, s, table, "propeller");
  read_propeller(d, propeller, p.propeller);
  Section rudder = subsection(d, s, table, "rudder");
  read_rudder(d, rudder, p.rudder);
  s.finish();
  if (!water_density) d.add(0, "particulars.water_density", "missing; the MMG model needs the water density rho");
  p.water_density = water_density.value_or(0);
  return p;
}

}  // namespace shipman
