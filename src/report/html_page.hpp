#pragma once
// The markup of report.html (docs/plots.md, "The HTML report"): the page being written,
// its tables, numbers and figures; private to the plots library.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shipman/core/units.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/report/html_report.hpp"

namespace shipman::html {

std::string esc(std::string_view s);

/// A number with `decimals` decimals, minus as U+2212; "–" when missing or not finite.
std::string num(const std::optional<double>& v, int decimals);
std::string num(double v, int decimals);
/// 4 significant digits with an exponent; "–" when undefined (results.json: null).
std::string sci(double v);
std::optional<double> scaled(const std::optional<double>& v, double unit);

/// A heading cell: "advance<br><span class=u>ft</span>".
std::string th(const std::string& name, const std::string& unit = "");

/// The run's outcome, as results.json's run.status (docs/results.md section 4).
std::string status_text(const RunResult& r);

/// The page's style sheet.
extern const char* const kStyle;

/// Units of the page: the ship file's report_units, from the display-unit table
/// (shipman/model/ship.hpp) as the text report (docs/report.md).
struct Units {
  bool imperial;
  double length;
  std::string length_name;
  double force;
  std::string force_name;
  double torque;
  std::string torque_name;
  double power;
  std::string power_name;
  explicit Units(bool imp) : Units(display_units(DisplayUnits{imp})) {}
  explicit Units(const DisplayUnitSet& u)
      : imperial(u.imperial),
        length(u.length.si),
        length_name(u.length.name),
        force(u.force.si),
        force_name(u.force.name),
        torque(u.torque.si),
        torque_name(u.torque.name),
        power(u.power.si),
        power_name(u.power.name) {}
};

class Page {
 public:
  void raw(std::string_view s) { out_ += s; }
  void line(std::string_view s) {
    out_ += s;
    out_ += '\n';
  }
  /// A table: `head` cells are HTML (units in <span class=u>); rows' cells are text.
  void table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
             const std::string& cls = "", const std::string& caption = "");
  void begin_row() { line("<div class=\"row\">"); }
  void end_row() { line("</div>"); }
  /// The plots of `group` ("" = every one) not placed yet, as figures; marks them placed.
  void figures(const std::vector<HtmlPlot>& plots, const std::string& group, std::vector<bool>& placed);
  const std::string& str() const { return out_; }

 private:
  std::string out_;
};

}  // namespace shipman::html
