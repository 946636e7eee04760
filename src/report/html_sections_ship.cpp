// report.html's sections on the ship's model (docs/plots.md, "The HTML report"): the X fit
// (docs/propulsion.md), the coefficients or the MMG parameters (docs/mmg.md) and the
// stability roots (docs/model.md section 7).
#include <cctype>
#include <cmath>
#include <fmt/format.h>

#include "report/hull_pages.hpp"
#include "shipman/io/names.hpp"

namespace shipman::html {
namespace {

using units::deg;

std::string plant_text(const PowerPlant& plant) {
  if (plant.constant_rpm) return "constant propeller revolutions during the maneuver";
  const char* kind = plant.torque_exponent == -1 ? "turbine: " : plant.torque_exponent == 0 ? "diesel: " : "";
  return fmt::format("{}propeller torque proportional to revolutions to the power {:g} during the maneuver", kind,
                     plant.torque_exponent);
}

/// The coefficients of the three equations, as used (page 3).
void coefficient_table(HtmlReport& r) {
  const Prediction& p = r.p;
  Page& page = r.page;
  page.line("<section id=\"coefficients\"><h2>Coefficients and stability</h2>");
  const auto eq = p.coefficients.report_columns();
  const std::size_t n = std::max({eq[0].size(), eq[1].size(), eq[2].size()});
  std::vector<std::vector<std::string>> rows;
  for (std::size_t r = 0; r < n; ++r) {
    std::vector<std::string> row;
    for (const auto& column : eq) {
      row.push_back(r < column.size() ? monomial_name(column[r]) : "");
      row.push_back(r < column.size() ? num(p.coefficients.get(column[r]) * 1e5, 1) : "");
    }
    rows.push_back(row);
  }
  page.begin_row();
  page.table({th("X equation"), th("value", "×10⁻⁵"), th("Y equation"), th("value", "×10⁻⁵"), th("N equation"),
              th("value", "×10⁻⁵")},
             rows, "coef",
             p.xfit ? "Non-dimensional coefficients as used (fitted X coefficients in place)"
             : thrust_polynomial_of(p.ship)
                 ? "Non-dimensional coefficients as given (the propeller's thrust and the resistance come from the thrust polynomial)"
                 : "Non-dimensional coefficients as given");
}

/// The stability roots, the criterion and the neutral rudder angle; for an MMG ship the
/// linear derivatives the roots are of.
void stability_table(HtmlReport& r, const HullModel& hull) {
  const Prediction& p = r.p;
  Page& page = r.page;
  const Stability& s = p.stability;
  std::vector<std::vector<std::string>> st;
  if (s.complex_roots) {
    st.push_back({"σ₁", sci(s.sigma1) + " + " + sci(s.sigma_imag) + " i", "non-dim."});
    st.push_back({"σ₂", sci(s.sigma2) + " − " + sci(s.sigma_imag) + " i", "non-dim."});
  } else {
    st.push_back({"σ₁", sci(s.sigma1), "non-dim."});
    st.push_back({"σ₂", sci(s.sigma2), "non-dim."});
  }
  st.push_back({"σ₃", sci(s.sigma3), "non-dim."});
  st.push_back({"stability criterion C = YV·NR − NV·YR",
                fmt::format("{} ({})", sci(s.C), s.C > 0 ? "stable" : "unstable"), "non-dim."});
  hull.visit([&](const auto& model) { linear_derivative_rows(st, model); });
  st.push_back({"slope of the r–δ curve at δ = 0",
                std::isfinite(s.r_delta_slope) ? num(s.r_delta_slope, 4) : "– (undefined: C = 0)", "(deg/s)/deg"});
  st.push_back({"neutral rudder angle", num(deg(s.neutral_rudder), 2), "deg"});
  st.push_back({"initial rudder angle of all maneuvers", num(deg(p.initial_rudder), 2), "deg"});
  if (p.initial_condition == InitialCondition::StraightEquilibrium)
    st.push_back({"initial drift angle (straight-course equilibrium)", num(deg(p.initial_state.drift()), 3), "deg"});
  page.table({th("stability"), th("value"), th("unit")}, st, "kv", "Stability roots (time in L/u₀)");
  page.end_row();
  page.line("</section>");
}

}  // namespace

void xfit_section(HtmlReport& r) {
  const Prediction& p = r.p;
  const Units& u = r.u;
  Page& page = r.page;
  if (!p.xfit || !propulsion_of(p.ship)) return;
  const XFitResult& x = *p.xfit;
  const PropulsionData& prop = *propulsion_of(p.ship);
  page.line("<section id=\"xfit\"><h2>X coefficients from resistance and propeller data</h2>");
  page.line("<p>X = T(1 − t) − R = XU·Δu′ + XUU·Δu′² + XUUU·Δu′³ (non-dimensional), Δu′ = (u − u₀)/u. " +
            esc(fmt::format("Approach speed u₀ = {:.2f} kn, wake fraction w = {:.3f}, thrust deduction t = {:.3f}; ",
                            p.ship.approach_speed / units::kKnot, prop.wake_fraction, prop.thrust_deduction)) +
            esc(plant_text(prop.plant)) + "; open-water curves read by " + esc(name_of(x.interpolation)) +
            ".</p>");
  std::vector<std::vector<std::string>> ow;
  for (std::size_t i = 0; i < prop.open_water.J.size(); ++i)
    ow.push_back({num(prop.open_water.J[i], 3), num(prop.open_water.KT[i], 4), num(prop.open_water.KQ[i], 5)});
  page.begin_row();
  page.table({th("J"), th("KT"), th("KQ")}, ow, "", "Open-water curves");
  std::vector<std::vector<std::string>> rows;
  for (const XFitRow& r : x.rows)
    rows.push_back({num(r.speed / units::kKnot, 1), num(r.effective_power / u.power, 0),
                    num(r.resistance / u.force, u.imperial ? 0 : 1), num(r.thrust / u.force, u.imperial ? 0 : 1),
                    num(r.torque / u.torque, u.imperial ? 0 : 1), num(r.revolutions * 60, 1),
                    num(r.x_force / u.force, u.imperial ? 0 : 1), num(r.du, 3), num(r.x_prime * 1e5, 2),
                    num(r.x_prime_faired * 1e5, 2)});
  page.table({th("speed", "kn"), th("EHP", u.power_name), th("resistance", u.force_name),
              th("thrust", u.force_name), th("torque", u.torque_name), th("revolutions", "rpm"),
              th("X force", u.force_name), th("Δu′", "–"), th("X′", "×10⁻⁵"), th("X′ faired", "×10⁻⁵")},
             rows, "", "Operating points at the EHP speeds");
  page.table({th("coefficient"), th("value", "×10⁻⁵")},
             {{"XU", num(x.XU * 1e5, 1)}, {"XUU", num(x.XUU * 1e5, 1)}, {"XUUU", num(x.XUUU * 1e5, 1)},
              {"X0", num(x.X0 * 1e5, 3)}},
             "kv", "Fitted coefficients (non-dimensional)");
  page.end_row();
  page.line("</section>");
}

void coefficients_section(HtmlReport& r, const HullModel& hull) {
  hull.visit([&](const auto& model) { coefficient_tables(r, model); });
  stability_table(r, hull);
}

void model_contents(std::vector<std::pair<std::string, std::string>>& contents, const AbkowitzModel&) {
  contents.emplace_back("coefficients", "Coefficients and stability");
}

void model_sections(HtmlReport&, const AbkowitzModel&) {}
// Page 3's first part, one overload per model: its input data, in a row the stability
// table then joins.
void coefficient_tables(HtmlReport& r, const AbkowitzModel&) { coefficient_table(r); }

// The linear derivatives the roots are of, when they are not the table's: an MMG ship's on the
// approach course (report.html shows none for an Abkowitz ship; report.txt does with forms).
void linear_derivative_rows(std::vector<std::vector<std::string>>&, const AbkowitzModel&) {}


}  // namespace shipman::html
