#pragma once
// What each hull model puts in the reports: one block of overloads per model of HullData
// (model/hull_data.hpp), each model's in a file of its own (abkowitz: report_sections.cpp,
// text_report_ship.cpp, html_sections_ship.cpp, beside the 1965 pages; mmg: mmg_pages.cpp and
// mmg_html.cpp).
// The reports call them through HullModel::visit, so a model without them does not compile.
// Private to the report layer.

#include <string>
#include <utility>
#include <vector>

#include "report/html_sections.hpp"
#include "report/report_sections.hpp"
#include "report/text_pages.hpp"

namespace shipman {

using HtmlContents = std::vector<std::pair<std::string, std::string>>;  ///< (id, heading)
using HtmlRows = std::vector<std::vector<std::string>>;

// Page 1's particulars and notes; the pages after page 2 (report.txt); page 3's title and input
// data, and whose linear derivatives the stability roots are when not the table's (empty: the
// table's); report.html's contents entries after the X fit's, its sections after page 2, page 3's
// tables and its rows of linear derivatives.
// The Abkowitz model (the 1965 pages).
namespace report {
HullRows hull_rows(const Prediction& p, const AbkowitzModel& model);
}  // namespace report
namespace text {
void model_pages(TextReport& r, const AbkowitzModel& model);
void coefficient_lines(TextReport& r, const AbkowitzModel& model);
std::vector<std::string> linear_derivative_source(const Prediction& p, const AbkowitzModel& model);
}  // namespace text
namespace html {
void model_contents(HtmlContents& contents, const AbkowitzModel& model);
void model_sections(HtmlReport& r, const AbkowitzModel& model);
void coefficient_tables(HtmlReport& r, const AbkowitzModel& model);
void linear_derivative_rows(HtmlRows& rows, const AbkowitzModel& model);
}  // namespace html

// The MMG model (mmg_pages.cpp).
namespace report {
HullRows hull_rows(const Prediction& p, const MmgModel& model);
}  // namespace report
namespace text {
void model_pages(TextReport& r, const MmgModel& model);
void coefficient_lines(TextReport& r, const MmgModel& model);
std::vector<std::string> linear_derivative_source(const Prediction& p, const MmgModel& model);
}  // namespace text
namespace html {
void model_contents(HtmlContents& contents, const MmgModel& model);
void model_sections(HtmlReport& r, const MmgModel& model);
void coefficient_tables(HtmlReport& r, const MmgModel& model);
void linear_derivative_rows(HtmlRows& rows, const MmgModel& model);
}  // namespace html

namespace report {
/// Page 2 of an MMG ship: the self-propulsion point, the straight course at U0 with the
/// constant revolutions (Yasukawa & Yoshimura 2015, eqs. 8-15; docs/mmg.md section 7).
Section self_propulsion_section(const Prediction& p, const MmgModel& mmg);
}  // namespace report

}  // namespace shipman
