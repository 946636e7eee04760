// The sections built once for both reports (report/report_sections.hpp).
#include "report/report_sections.hpp"

#include <cmath>
#include <fmt/format.h>

#include "report/markup.hpp"
#include "shipman/core/units.hpp"
#include "shipman/model/mmg.hpp"

namespace shipman::report {
namespace {

/// The display units of the ship file as quantity units, in both outputs' spellings.
struct ShownUnits {
  const DisplayUnitSet& set;
  explicit ShownUnits(const Prediction& p) : set(display_units(p.ship.display)) {}
  QuantityUnit length() const { return {set.length.si, std::string(set.length.report_name), std::string(set.length.name)}; }
  QuantityUnit area() const {
    return {set.length.si * set.length.si, std::string(set.length.report_name) + "**2",
            std::string(set.length.name) + "²"};
  }
  QuantityUnit volume() const {
    return {std::pow(set.length.si, 3), std::string(set.length.report_name) + "**3", std::string(set.length.name) + "³"};
  }
  QuantityUnit mass() const {
    return {set.displacement.si, std::string(set.displacement.report_name), std::string(set.displacement.name)};
  }
};

const QuantityUnit kNumber{1.0, "", ""};
const QuantityUnit kNewton{1.0, "N", "N"};

Quantity text_only(Quantity q) {
  q.target = Target::Text;
  return q;
}
Quantity html_only(Quantity q) {
  q.target = Target::Html;
  return q;
}

}  // namespace

HullRows hull_rows(const Prediction& p, const AbkowitzModel& model) {
  const ShownUnits u(p);
  const ThrustPolynomialPropulsion* tp = thrust_polynomial_of(p.ship);
  const auto& pp = p.ship.particulars;
  const QuantityUnit len = u.length();
  std::optional<double> rpm;
  if (p.xfit) rpm = p.xfit->n0 * 60;
  else if (tp) rpm = model.approach_revolutions() * 60;
  const bool given = tp && tp->approach_revolutions;
  HullRows rows;
  rows.particulars = {
      {"LENGTH BETWEEN PERPENDICULARS", "length between perpendiculars L", pp.length_between_perpendiculars, len},
      {"LENGTH ON WATERLINE", "length on waterline", pp.length_waterline, len},
      {"BEAM (MOULDED)", "beam (moulded)", pp.beam, len},
      {"DRAFT AT F.P.", "draft at F.P.", pp.draft_forward, len},
      {"DRAFT AT A.P.", "draft at A.P.", pp.draft_aft, len},
      {"L.C.G. (FROM ORIGIN, POSITIVE FORWARD)", "L.C.G. from the origin (+ forward)", pp.lcg, len},
      {"RADIUS OF GYRATION", "radius of gyration", pp.radius_of_gyration, len},
      {"DISPLACEMENT", "displacement", pp.displacement, u.mass(), 0},
      {"NUMBER OF PROPELLERS", "number of propellers", static_cast<double>(pp.propeller_count), kNumber, 0},
      {"PROPELLER DIAMETER", "propeller diameter", pp.propeller_diameter, len},
      {"PITCH RATIO AT 0.7 R", "pitch ratio at 0.7 R", pp.pitch_ratio, kNumber, 2, 3},
      {"PROJECTED AREA / DISC AREA", "projected area / disc area", pp.area_ratio, kNumber, 2, 3},
      // report.html shows the fit's revolutions only (not a thrust polynomial's).
      text_only({given ? "REVOLUTIONS (GIVEN)" : "REVOLUTIONS (COMPUTED)", "", rpm, {1.0, "RPM", ""}, 1}),
      html_only({"", "revolutions at the approach speed (computed)",
                 p.xfit ? std::optional<double>(p.xfit->n0 * 60) : std::nullopt, {1.0, "", "rpm"}, 1}),
      {"APPROACH SPEED", "approach speed u₀", p.ship.approach_speed, {units::kKnot, "KNOTS", "kn"}},
  };
  const bool forward = model.scaling() == SpeedScaling::ForwardSpeed;
  rows.notes = {
      text_line(fmt::format("  NON-DIMENSIONAL BY: {}",
                            forward ? "FORWARD SPEED U (AS IN 1965)" : "TOTAL SPEED V = SQRT(U**2+V**2)")),
      html_line("<p class=\"note\">Non-dimensionalised by " +
                std::string(forward ? "the forward speed u (as in 1965)" : "the total speed V = √(u² + v²)") + ".</p>"),
  };
  return rows;
}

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

HullRows hull_rows(const Prediction& p, const HullModel& hull) {
  return hull.visit([&](const auto& model) { return hull_rows(p, model); });
}

std::vector<Quantity> steering_rows(const Prediction& p) {
  const SteeringGear& s = p.ship.steering;
  return {
      {"RUDDER RATE", "rudder rate", s.rate, {units::kDegree, "DEG/SEC", "deg/s"}},
      {"TIME LAG OF RUDDER SYSTEM", "time lag of the rudder system", s.time_lag, {1.0, "SEC", "s"}},
      {"MAXIMUM RUDDER ANGLE", "maximum rudder angle", s.max_angle, {units::kDegree, "DEG", "deg"}, 2, 1},
  };
}

Line integration_line(const Prediction& p) {
  const IntegratorOptions& o = p.options.integrator;
  if (o.kind == IntegratorKind::Classic)
    return {fmt::format("  INTEGRATION: CLASSIC (1965) SEMI-IMPLICIT EULER, STEP {:g} SEC", o.classic_step),
            xml_escape(fmt::format("Integration: classic 1965 semi-implicit Euler, step {:g} s.", o.classic_step))};
  return {fmt::format("  INTEGRATION: ADAPTIVE DORMAND-PRINCE 5(4), REL. TOL. {:.0e}", o.rel_tol),
          xml_escape(fmt::format("Integration: adaptive Dormand–Prince 5(4), tolerance {:.0e}.", o.rel_tol))};
}

Section ship_data_section(const Prediction& p, HullRows hull) {
  Section s{"ship", "Ship data", "PRINCIPAL SHIP DATA (IN CONDITION TESTED)"};
  s.intro = {text_line("PRINCIPAL SHIP DATA (IN CONDITION TESTED)"), text_line("")};
  s.quantities = std::move(hull.particulars);
  for (Quantity& q : steering_rows(p)) s.quantities.push_back(std::move(q));
  s.notes = {text_line(""), text_line(*integration_line(p).text)};  // report.html says it in its header
  for (Line& l : hull.notes) s.notes.push_back(std::move(l));
  for (const auto& w : p.warnings) s.notes.push_back(text_line("  WARNING: " + w));
  return s;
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

}  // namespace shipman::report
