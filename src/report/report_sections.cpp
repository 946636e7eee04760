// The sections built once for both reports (report/report_sections.hpp).
#include "report/report_sections.hpp"

#include <cmath>
#include <fmt/format.h>

#include "report/markup.hpp"
#include "shipman/core/units.hpp"
#include "report/hull_pages.hpp"

namespace shipman::report {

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

}  // namespace shipman::report
