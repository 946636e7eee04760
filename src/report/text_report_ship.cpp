// report.txt's pages on the ship's propulsion and model (docs/report.md): page 2, the X
// fit or the thrust polynomial's balance (docs/ship-file.md, [propulsion]); page 3, the
// coefficients or the MMG parameters (docs/mmg.md) and the stability roots (docs/model.md
// section 7).
#include <cmath>
#include <fmt/format.h>

#include "report/hull_pages.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/names.hpp"
#include "shipman/model/abkowitz.hpp"
#include "shipman/propulsion/thrust_polynomial.hpp"

namespace shipman::text {
namespace {

using units::deg;

std::string plant_sentence(const PowerPlant& plant) {
  if (plant.constant_rpm) return "CONSTANT PROPELLER REVOLUTIONS DURING MANEUVRE";
  const char* kind = plant.torque_exponent == -1 ? "TURBINE SHIP - "
                     : plant.torque_exponent == 0 ? "DIESEL SHIP - "
                                                  : "";
  return fmt::format("{}PROPELLER TORQUE VARY PROPORTIONAL TO REVOLUTIONS IN {:.3f} POWER DURING MANEUVRE",
                     kind, plant.torque_exponent);
}

/// The coefficients of the three equations in columns (1965 identifiers, in 1e-5), then
/// their units.
void abkowitz_coefficient_lines(const Prediction& p, const Printing& pr, Pages& pages) {
  const auto eq = p.coefficients.report_columns();
  pages.line(fmt::format("{:<30}{:<30}{:<30}", "X-EQUATION", "Y-EQUATION", "N-EQUATION"));
  pages.line(fmt::format("{:<10}{:<20}{:<10}{:<20}{:<10}{:<20}", "VARIABLE", "COEFFICIENT", "VARIABLE",
                         "COEFFICIENT", "VARIABLE", "COEFFICIENT"));
  const std::size_t rows = std::max({eq[0].size(), eq[1].size(), eq[2].size()});
  for (std::size_t r = 0; r < rows; ++r) {
    std::string line;
    for (const auto& column : eq) {
      if (r < column.size())
        line += fmt::format("{:<10}{:<20}", monomial_name(column[r]), e5(p.coefficients.get(column[r])));
      else
        line += fmt::format("{:30}", "");
    }
    pages.line(line);
  }
  pages.line("");
  pages.line("UNITS                 DIMENSIONAL                NON-DIMENSIONALIZED WITH");
  const char* ref_speed = p.ship.model_as<AbkowitzData>()->scaling == SpeedScaling::ForwardSpeed ? "U" : "V";
  const std::string m = pr.imperial ? "LB*SEC**2/FT" : "KG";
  const std::string f = pr.imperial ? "LB" : "N";
  const std::string fl = pr.imperial ? "LB*FT" : "N*M";
  const std::string v = pr.imperial ? "FT/SEC" : "M/SEC";
  const std::string a = pr.imperial ? "FT/SEC/SEC" : "M/SEC/SEC";
  const std::string lpp = "LPP";
  pages.line(fmt::format("  MASS                {:<27}RHO*{}**3/2", m, lpp));
  pages.line(fmt::format("  X AND Y FORCES      {:<27}RHO*{}**2*{}**2/2", f, lpp, ref_speed));
  pages.line(fmt::format("  N MOMENT            {:<27}RHO*{}**3*{}**2/2", fl, lpp, ref_speed));
  pages.line(fmt::format("  U AND V             {:<27}{}", v, ref_speed));
  pages.line(fmt::format("  R                   {:<27}{}/{}", "RADIANS/SEC", ref_speed, lpp));
  pages.line(fmt::format("  D                   {:<27}", "RADIANS"));
  pages.line(fmt::format("  UDOT AND VDOT       {:<27}{}**2/{}", a, ref_speed, lpp));
  pages.line(fmt::format("  RDOT                {:<27}{}**2/{}**2", "RADIANS/SEC/SEC", ref_speed, lpp));
}

/// The stability roots and criterion, the linear derivatives they come from when those
/// are not the table's, the slope of the r-delta curve and the neutral rudder angle.
void stability_lines(const Prediction& p, Pages& pages, const HullModel& hull) {
  const Stability& s = p.stability;
  // An undefined value (results.json: null) prints as UNDEFINED, never inf or nan.
  auto sci = [](double v) { return std::isfinite(v) ? fmt::format("{:.4E}", v) : std::string("UNDEFINED"); };
  pages.line("STABILITY ROOTS");
  if (s.complex_roots) {
    pages.line(fmt::format("  SIGMA 1 = {} + {} I", sci(s.sigma1), sci(s.sigma_imag)));
    pages.line(fmt::format("  SIGMA 2 = {} - {} I", sci(s.sigma2), sci(s.sigma_imag)));
  } else {
    pages.line(fmt::format("  SIGMA 1 = {}", sci(s.sigma1)));
    pages.line(fmt::format("  SIGMA 2 = {}", sci(s.sigma2)));
  }
  pages.line(fmt::format("  SIGMA 3 = {}", sci(s.sigma3)));
  pages.line("");
  pages.line(fmt::format("STABILITY CRITERION = {}  ({})", sci(s.C), s.C > 0 ? "STABLE" : "UNSTABLE"));
  // Hydrodynamic-only coefficients or the rudder and propulsion forms: the roots are those
  // of the model's linear derivatives, not of the table above (docs/model.md section 7).
  const std::vector<std::string> source = hull.visit([&](const auto& m) { return linear_derivative_source(p, m); });
  if (!source.empty()) {
    const Coefficients d = hull.linear_derivatives();
    using enum Coef;
    for (const std::string& line : source) pages.line(line);
    pages.line(fmt::format("  YV = {}  YR = {}  YD = {}  NV = {}  NR = {}  ND = {}", e5(d[YV]), e5(d[YR]), e5(d[YD]),
                           e5(d[NV]), e5(d[NR]), e5(d[ND])));
  }
  pages.line(std::isfinite(s.r_delta_slope)
                 ? fmt::format("SLOPE OF R-D CURVE = {:.4f} (DEG/SEC)/DEG", s.r_delta_slope)
                 : std::string("SLOPE OF R-D CURVE = UNDEFINED (THE STABILITY CRITERION IS 0)"));
  pages.line(fmt::format("NEUTRAL RUDDER ANGLE = {:.2f} DEG  (INITIAL RUDDER ANGLE OF ALL MANEUVERS {:.2f} DEG)",
                         deg(s.neutral_rudder), deg(p.initial_rudder)));
  if (p.initial_condition == InitialCondition::StraightEquilibrium)
    pages.line(fmt::format("(THE MANEUVERS START FROM THE STRAIGHT-COURSE EQUILIBRIUM: RUDDER {:.2f} DEG, DRIFT {:.3f} DEG)",
                           deg(p.initial_rudder), deg(p.initial_state.drift())));
}

}  // namespace

void xfit_page(TextReport& r) {
  const Prediction& p = r.p;
  const Printing& pr = r.pr;
  Pages& pages = r.pages;
  const XFitResult& x = *p.xfit;
  const PropulsionData& prop = *propulsion_of(p.ship);
  r.begin("CALCULATION OF COEFFICIENTS XU, XUU, AND XUUU");
  pages.line("CALCULATION OF THE NON-DIM. COEFFICIENTS XU, XUU AND XUUU");
  pages.line("ON THE BASIS OF SHIP EHP-DATA AND OPEN-WATER PROPELLER CURVES");
  pages.line("");
  pages.line("X-FORCE = PROPELLER THRUST*(1-T) - RESISTANCE = XU*DELU + XUU*DELU**2 + XUUU*DELU**3 (NON-DIM)");
  pages.line("WHERE DELU = (U-U0)/U = NON-DIM. CHANGE IN FORWARD SPEED");
  pages.line("");
  pages.line(fmt::format("APPROACH SPEED U0 = {:.2f} KNOTS   WAKE COEFFICIENT W = {:.3f}   THRUST DEDUCTION T = {:.3f}",
                         p.ship.approach_speed / units::kKnot, prop.wake_fraction, prop.thrust_deduction));
  pages.line(plant_sentence(prop.plant));
  pages.line(fmt::format("OPEN-WATER CURVES READ BY: {}", name_of(x.interpolation)));
  pages.line("");
  pages.line(fmt::format("{:>10}{:>10}{:>10}", "J", "KT", "KQ"));
  for (std::size_t i = 0; i < prop.open_water.J.size(); ++i)
    pages.line(fmt::format("{:10.3f}{:10.4f}{:10.5f}", prop.open_water.J[i], prop.open_water.KT[i], prop.open_water.KQ[i]));
  pages.line("");
  pages.line(fmt::format("{:>8}{:>9}{:>10}{:>10}{:>12}{:>8}{:>10}{:>9}{:>10}{:>10}", "SPEED", "EHP", "RESIST.",
                         "THRUST", "TORQUE", "REVS.", "X", "DELU", "X", "X FAIRED"));
  pages.line(fmt::format("{:>8}{:>9}{:>10}{:>10}{:>12}{:>8}{:>10}{:>9}{:>10}{:>10}", "KNOTS", pr.power_name,
                         pr.force_name, pr.force_name, pr.torque_name, "RPM", pr.force_name, "NON-DIM", "*10+5", "*10+5"));
  pages.line("");
  for (const XFitRow& r : x.rows)
    pages.line(fmt::format("{:8.1f}{:9.0f}{:10.4f}{:10.4f}{:12.4f}{:8.1f}{:10.4f}{:9.3f}{:10.2f}{:10.2f}",
                           r.speed / units::kKnot, r.effective_power / pr.power, r.resistance / pr.force,
                           r.thrust / pr.force, r.torque / pr.torque, r.revolutions * 60, r.x_force / pr.force,
                           r.du, r.x_prime * 1e5, r.x_prime_faired * 1e5));
  pages.line("");
  pages.line(fmt::format("COEFFICIENTS (NON-DIM)   XU = {}   XUU = {}   XUUU = {}   (X0 = {})", e5(x.XU),
                         e5(x.XUU), e5(x.XUUU), e5(x.X0)));
}

void thrust_polynomial_page(TextReport& r, const AbkowitzModel& model) {
  const Prediction& p = r.p;
  const Printing& pr = r.pr;
  Pages& pages = r.pages;
  const ThrustPolynomialPropulsion& tp = *model.forms().thrust_polynomial;
  r.begin("PROPULSION: THRUST POLYNOMIAL");
  pages.line("PROPULSION: NET THRUST AS A POLYNOMIAL IN THE SPEED U AND THE REVOLUTIONS N");
  pages.line("");
  pages.line("X-FORCE = NET THRUST T(U,N) - RESISTANCE R(U), ADDED TO THE X EQUATION AS (T - R)/(RHO/2 L**2 V**2)");
  pages.line(fmt::format("APPROACH SPEED U0 = {:.2f} KNOTS   REVOLUTIONS N0 = {:.4f} REV/S ({:.2f} RPM){}",
                         p.ship.approach_speed / units::kKnot, model.approach_revolutions(),
                         model.approach_revolutions() * 60, tp.approach_revolutions ? "" : ", SOLVED FOR T = R AT U0"));
  const RevolutionsLaw& law = model.forms().revolutions_law;
  pages.line(law.kind == RevolutionsLawKind::Constant ? std::string("REVOLUTIONS HELD CONSTANT DURING THE MANEUVERS")
             : law.kind == RevolutionsLawKind::ConstantPower
                 ? std::string("REVOLUTIONS AT CONSTANT POWER (Q*N = Q0*N0)")
                 : fmt::format("REVOLUTIONS BY THE POWER LAW Q/Q0 = (N/N0)**{:g}", law.torque_exponent));
  pages.line("");
  pages.line(fmt::format("{:>8}{:>10}{:>12}{:>12}{:>12}", "SPEED", "REVS.", "THRUST", "RESIST.", "X"));
  pages.line(fmt::format("{:>8}{:>10}{:>12}{:>12}{:>12}", "KNOTS", "RPM", pr.force_name, pr.force_name, "*10+5"));
  for (const double fraction : {1.0, 0.9, 0.8, 0.7, 0.6, 0.5}) {
    const double u = fraction * p.ship.approach_speed, n = model.revolutions(u);
    pages.line(fmt::format("{:8.2f}{:10.2f}{:12.4f}{:12.4f}{:12.2f}", u / units::kKnot, n * 60,
                           net_thrust(tp, u, n) / pr.force, resistance(tp, u) / pr.force,
                           thrust_polynomial_x_prime(tp, u, n, u) * 1e5));
  }
}

void coefficient_lines(TextReport& r, const AbkowitzModel&) {
  r.begin("COEFFICIENTS AND STABILITY ROOTS");
  r.pages.line("COEFFICIENTS (INPUT DATA) AND STABILITY ROOTS");
  r.pages.line("");
  abkowitz_coefficient_lines(r.p, r.pr, r.pages);
}

/// Whose linear derivatives the roots are when they are not the coefficient table's, one
/// overload per model (docs/model.md section 7): none for the 1965 form.
std::vector<std::string> linear_derivative_source(const Prediction& p, const AbkowitzModel& model) {
  if (p.ship.model_as<AbkowitzData>()->rigid_body.terms != RigidBodyTerms::Separate && !model.forms().any()) return {};
  return {fmt::format("  FROM THE MODEL'S LINEAR DERIVATIVES (RIGID BODY{} INCLUDED):",
                      model.forms().any() ? ", RUDDER RACE AND PROPULSION" : "")};
}


void model_pages(TextReport& r, const AbkowitzModel& model) {
  if (!r.p.xfit && thrust_polynomial_of(r.p.ship)) thrust_polynomial_page(r, model);
}

void coefficients_page(TextReport& r, const HullModel& hull) {
  hull.visit([&](const auto& model) { coefficient_lines(r, model); });
  r.pages.line("");
  stability_lines(r.p, r.pages, hull);
}

}  // namespace shipman::text
