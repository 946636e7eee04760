// The MMG model's part of report.html (docs/mmg.md sections 2-8), its overloads of
// report/hull_pages.hpp's html ones: the contents, the self-propulsion section, page 3's
// parameter tables and the linear derivatives the stability roots are of.
#include <cctype>
#include <fmt/format.h>

#include "report/hull_pages.hpp"
#include "shipman/io/mmg_parameter_list.hpp"
#include "shipman/io/names.hpp"

namespace shipman {

namespace html {

/// The MMG parameters in one table per group, the paper's symbols (page 3 of an MMG ship).
static void mmg_parameter_tables(HtmlReport& r, const MmgModel& mmg) {
  Page& page = r.page;
  page.line("<section id=\"coefficients\"><h2>MMG parameters and stability</h2>");
  page.line("<p class=\"note\">The paper's symbols (ship-file keys in the [mmg] tables). X′_H, Y′_H = X_H, Y_H / "
            "(½ ρ L d U²); N′_H = N_H / (½ ρ L² d U²); v′_m = v_m/U, r′ = r L/U with U = √(u² + v_m²); "
            "m′_x, m′_y = m_x, m_y / (½ ρ L² d); J′_z = J_z / (½ ρ L⁴ d); x′_P, x′_R, x′_H, l′_R over L, "
            "from midship, + forward (eqs. 7, 8). C_2+, γ_R+: for β_P, β_R &gt; 0; C_2−, γ_R−: for &lt; 0. "
            "Dimensional values in SI.</p>");
  const std::vector<MmgParameterRow> params = mmg_parameter_rows(mmg.parameters(), mmg.revolutions());
  page.begin_row();
  using enum MmgParameterGroup;
  for (const MmgParameterGroup g : {AddedMass, Hull, Propeller, Rudder}) {
    std::vector<std::vector<std::string>> rows;
    for (const MmgParameterRow& row : params)
      if (row.group == g)
        rows.push_back({std::string(row.symbol), fmt::format("{:.6g}", row.value), std::string(row.unit)});
    std::string name(mmg_group_name(g));
    for (std::size_t i = 1; i < name.size(); ++i) name[i] = static_cast<char>(std::tolower(name[i]));
    page.table({th("parameter"), th("value"), th("unit")}, rows, "kv", name);
  }
  page.end_row();
}

void coefficient_tables(HtmlReport& r, const MmgModel& model) {
  mmg_parameter_tables(r, model);
  r.page.begin_row();
}

void linear_derivative_rows(std::vector<std::vector<std::string>>& st, const MmgModel& model) {
  const Coefficients d = model.linear_derivatives();
  using enum Coef;
  for (const auto& [name, c] : {std::pair{"YV", YV}, {"YR", YR}, {"YD", YD}, {"NV", NV}, {"NR", NR}, {"ND", ND}})
    st.push_back({fmt::format("{} of the linear derivatives (½ ρ L² u², rigid body, propeller and rudder included)", name),
                  num(d[c] * 1e5, 1), "×10⁻⁵"});
}

void model_contents(std::vector<std::pair<std::string, std::string>>& contents, const MmgModel&) {
  contents.emplace_back("self_propulsion", "Self-propulsion point");
  contents.emplace_back("coefficients", "MMG parameters and stability");
}

void model_sections(HtmlReport& r, const MmgModel& model) {
  r.page.raw(report::render_html(report::self_propulsion_section(r.p, model)));
}

}  // namespace html
}  // namespace shipman
