// report.html's rendering of a document section (report/report_document.hpp).
#include "report/html_page.hpp"
#include "report/report_document.hpp"

namespace shipman::report {

std::string render_html(const Section& s) {
  html::Page page;
  page.line("<section id=\"" + s.id + "\"><h2>" + html::esc(s.html_title) + "</h2>");
  for (const Line& l : s.intro)
    if (l.html) page.line(*l.html);
  std::vector<std::vector<std::string>> rows;
  for (const Quantity& q : s.quantities)
    if (q.in_html())
      rows.push_back({q.html_label, html::num(html::scaled(q.value, q.unit.si), q.decimals_in_html()), q.unit.html});
  if (!rows.empty()) page.table({html::th("quantity"), html::th("value"), html::th("unit")}, rows, "kv", s.caption);
  for (const Line& l : s.notes)
    if (l.html) page.line(*l.html);
  page.line("</section>");
  return page.str();
}

}  // namespace shipman::report
