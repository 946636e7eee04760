// The MMG model's part of the reports (docs/mmg.md sections 2-8), its overloads of
// report/hull_pages.hpp's: page 1's particulars, the self-propulsion point (page 2), page 3's
// parameters and the linear derivatives the stability roots are of, in report.txt (report.html's
// are mmg_html.cpp's, in the plots library beside the rest of report.html).
#include <cmath>
#include <fmt/format.h>

#include "report/hull_pages.hpp"
#include "report/markup.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/mmg_parameter_list.hpp"
#include "shipman/io/names.hpp"

namespace shipman {

namespace report {

HullRows hull_rows(const Prediction& p, const MmgModel& mmg) {
  const ShownUnits u(p);
  const QuantityUnit len = u.length();
  const MmgParameters& m = mmg.parameters();
  const MmgSelfPropulsion sp = mmg.self_propulsion();
  const double L = p.ship.particulars.length_between_perpendiculars, U0 = p.ship.approach_speed;
  const double froude = U0 / std::sqrt(kStandardGravity * L);
  const std::string speed_unit = fmt::format("KNOTS ({:.3f} {}, FN {:.3f})", U0 / len.si,
                                             u.set.imperial ? "FT/SEC" : "M/SEC", froude);
  HullRows rows;
  rows.particulars = {
      {"LENGTH BETWEEN PERPENDICULARS L", "length between perpendiculars L", L, len},
      {"BEAM (MOULDED) B", "beam (moulded) B", p.ship.particulars.beam, len},
      {"DRAFT D", "draft d", m.draft, len, 3},
      {"DISPLACEMENT VOLUME NABLA", "displacement volume ∇", m.displacement_volume, u.volume(), 3},
      {"DISPLACEMENT M = RHO NABLA", "displacement m = ρ∇", mmg.mass(), u.mass(), 3},
      {"WATER DENSITY RHO", "water density ρ", m.water_density, {1.0, "KG/M**3", "kg/m³"}, 1},
      {"C.G. X_G (FROM MIDSHIP, POSITIVE FORWARD)", "centre of gravity x_G from midship (+ forward)", m.xg, len, 3},
      {"YAW RADIUS OF GYRATION K_ZZ", "yaw radius of gyration k_zz", m.yaw_gyradius, len, 3},
      {"PROPELLER DIAMETER D_P", "propeller diameter D_P", m.propeller.diameter, len, 3},
      text_only({sp.solved ? "REVOLUTIONS N_P (SOLVED FOR X = 0 AT U0)" : "REVOLUTIONS N_P (GIVEN)", "",
                 sp.revolutions * 60, {1.0, fmt::format("RPM ({:.3f} REV/SEC, CONSTANT)", sp.revolutions), ""}, 1}),
      html_only({"", sp.solved ? "propeller revolutions n_P (solved for X = 0 at u₀; constant)"
                               : "propeller revolutions n_P (given; constant)",
                 sp.revolutions, {1.0, "", "rev/s"}, 3}),
      {"RUDDER AREA A_R", "rudder area A_R", m.rudder.area, u.area(), 4},
      {"APPROACH SPEED U0", "approach speed u₀", U0, {units::kKnot, speed_unit, "kn"}},
      html_only({"", "approach speed u₀", U0, {len.si, "", len.html + "/s"}, 3}),
      html_only({"", "Froude number u₀/√(gL)", froude, kNumber, 3}),
  };
  rows.notes = {
      text_line("  MODEL: MMG STANDARD METHOD (YASUKAWA & YOSHIMURA 2015), FORCES AT MIDSHIP"),
      text_line("  NON-DIMENSIONAL BY: TOTAL SPEED U = SQRT(U**2+V**2), L AND D (THE PAPER'S PRIMES, PAGE 3)"),
      html_line("<p class=\"note\">Model: the MMG standard method (Yasukawa &amp; Yoshimura 2015), forces at "
                "midship; non-dimensionalised by the total speed U = √(u² + v_m²), L and d (the paper's primes).</p>"),
  };
  return rows;
}

Section self_propulsion_section(const Prediction& p, const MmgModel& mmg) {
  const MmgSelfPropulsion sp = mmg.self_propulsion();
  const MmgParameters& m = mmg.parameters();
  const double t_p = m.propeller.thrust_deduction;
  Section s{"self_propulsion", "Self-propulsion point", "SELF-PROPULSION POINT"};
  s.intro = {
      text_line("SELF-PROPULSION POINT: THE STRAIGHT COURSE AT U0 WITH THE CONSTANT REVOLUTIONS N_P"),
      text_line(""),
      text_line("X = (1 - T_P) T - R_0 ON THE STRAIGHT COURSE (YASUKAWA & YOSHIMURA 2015, EQS. 8-15), WHERE"),
      text_line("T = RHO N_P**2 D_P**4 K_T(J_P), K_T = K0 + K1 J_P + K2 J_P**2, J_P = U0 (1 - W_P0) / (N_P D_P),"),
      text_line("R_0 = 1/2 RHO L D U0**2 R'_0"),
      text_line(""),
      html_line("<p>The straight course at u₀ with the constant revolutions n_P: X = (1 − t_P) T − R₀, "
                "T = ρ n_P² D_P⁴ K_T(J_P), K_T = k₀ + k₁ J_P + k₂ J_P², J_P = u₀ (1 − w_P0) / (n_P D_P), "
                "R₀ = ½ ρ L d u₀² R′₀ (Yasukawa &amp; Yoshimura 2015, eqs. 8–15). The revolutions are held "
                "constant through every maneuver, as the MMG standard method assumes.</p>"),
  };
  const double surge = std::abs(sp.surge_force) < 1e-9 * sp.resistance ? 0.0 : sp.surge_force;
  s.quantities = {
      {"APPROACH SPEED U0", "approach speed u₀", p.ship.approach_speed, {1.0, "M/SEC", "m/s"}, 4},
      {sp.solved ? "REVOLUTIONS N_P (SOLVED FOR X = 0)" : "REVOLUTIONS N_P (GIVEN)",
       sp.solved ? "revolutions n_P (solved for X = 0)" : "revolutions n_P (given)", sp.revolutions,
       {1.0, fmt::format("REV/SEC ({:.1f} RPM)", sp.revolutions * 60), "rev/s"}, 4},
      html_only({"", "revolutions n_P", sp.revolutions * 60, {1.0, "", "rpm"}, 1}),
      {"ADVANCE RATIO J_P", "advance ratio J_P", sp.advance, kNumber, 4},
      {"THRUST COEFFICIENT K_T(J_P)", "thrust coefficient K_T(J_P)", sp.kt, kNumber, 4},
      {"WAKE 1 - W_P0", "wake 1 − w_P0", sp.wake, kNumber, 4},
      {"THRUST DEDUCTION T_P", "thrust deduction t_P", t_p, kNumber, 4},
      {"THRUST T", "thrust T", sp.thrust, kNewton, 4},
      {"NET THRUST (1 - T_P) T", "net thrust (1 − t_P) T", (1 - t_p) * sp.thrust, kNewton, 4},
      {"RESISTANCE R_0 (R'_0 = " + fmt::format("{:g}", m.hull.R0) + ")",
       fmt::format("resistance R₀ (R′₀ = {:g})", m.hull.R0), sp.resistance, kNewton, 4},
      {"SURGE FORCE X ON THE STRAIGHT COURSE", "surge force X on the straight course", surge, kNewton, 4},
  };
  s.caption = "Self-propulsion point (SI units, as the paper)";
  s.notes = {text_line(""), text_line("REVOLUTIONS HELD CONSTANT DURING THE MANEUVERS (AS THE MMG STANDARD METHOD ASSUMES)"),
             text_line("(FORCES IN NEWTONS, THE PAPER'S SI UNITS, WHATEVER THE REPORT UNITS)")};
  return s;
}

}  // namespace report

namespace text {

/// Page 3 of an MMG ship: its parameters in four columns by group, the paper's symbols,
/// and how they are made non-dimensional.
static void mmg_parameter_lines(Pages& pages, const MmgModel& model) {
  const std::vector<MmgParameterRow> rows = mmg_parameter_rows(model.parameters(), model.revolutions());
  using enum MmgParameterGroup;
  const MmgParameterGroup groups[] = {AddedMass, Hull, Propeller, Rudder};
  std::vector<std::vector<std::string>> columns;
  std::string heading;
  for (const MmgParameterGroup g : groups) {
    heading += fmt::format("{:<26}", mmg_group_name(g));
    auto& column = columns.emplace_back();
    for (const MmgParameterRow& r : rows)
      if (r.group == g)
        column.push_back(fmt::format("{:<9}{:>10} {:<6}", r.symbol, fmt::format("{:.6g}", r.value), r.unit));
  }
  while (!heading.empty() && heading.back() == ' ') heading.pop_back();
  pages.line(heading);
  std::size_t n = 0;
  for (const auto& c : columns) n = std::max(n, c.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::string line;
    for (const auto& c : columns) line += fmt::format("{:<26}", i < c.size() ? c[i] : "");
    while (!line.empty() && line.back() == ' ') line.pop_back();
    pages.line(line);
  }
  pages.line("");
  pages.line("(C_2+, GAMMA_R+: FOR BETA_P, BETA_R > 0; C_2-, GAMMA_R-: FOR < 0. K_T = K_0 + K_1 J_P + K_2 J_P**2.");
  pages.line(" N_P: THE REVOLUTIONS USED. DIMENSIONAL VALUES IN SI; THE PRIMED ONES NON-DIMENSIONAL, AS BELOW)");
  pages.line("");
  pages.line("NON-DIMENSIONALIZED AS IN YASUKAWA & YOSHIMURA 2015 (EQS. 7, 8), U = SQRT(U**2+V_M**2) THE TOTAL SPEED");
  pages.line("  X'_H, Y'_H          X_H, Y_H / (1/2 RHO L D U**2)");
  pages.line("  N'_H                N_H / (1/2 RHO L**2 D U**2)");
  pages.line("  V'_M, R'            V_M / U, R L / U (V_M THE SWAY VELOCITY AT MIDSHIP)");
  pages.line("  M'_X, M'_Y          M_X, M_Y / (1/2 RHO L**2 D)");
  pages.line("  J'_Z                J_Z / (1/2 RHO L**4 D)");
  pages.line("  X'_P, X'_R, X'_H, L'_R   X_P, X_R, X_H, L_R / L (FROM MIDSHIP, POSITIVE FORWARD)");
}

void coefficient_lines(TextReport& r, const MmgModel& model) {
  r.begin("MMG PARAMETERS AND STABILITY ROOTS");
  r.pages.line("MMG PARAMETERS (INPUT DATA) AND STABILITY ROOTS");
  r.pages.line("");
  mmg_parameter_lines(r.pages, model);
}

std::vector<std::string> linear_derivative_source(const Prediction&, const MmgModel&) {
  return {"  FROM THE MMG MODEL'S LINEAR DERIVATIVES ON THE APPROACH COURSE (1965 IDENTIFIERS, OVER 1/2 RHO L**2 U**2;",
          "  HULL, PROPELLER, RUDDER AND RIGID BODY INCLUDED):"};
}

void model_pages(TextReport& r, const MmgModel& model) { r.section(report::self_propulsion_section(r.p, model)); }

}  // namespace text

}  // namespace shipman
