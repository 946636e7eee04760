#include "report/report_document.hpp"

#include <fmt/format.h>

namespace shipman::report {

std::string dotted(const std::string& name, std::size_t width) {
  std::string s = name + " ";
  while (s.size() < width) s += '.';
  return s;
}

std::string text_row(const Quantity& q) {
  const std::string value =
      q.value ? fmt::format("{:12.{}f}", *q.value / q.unit.si, q.decimals) : fmt::format("{:>12}", "-");
  return fmt::format("  {} = {}  {}", dotted(q.text_label), value, q.unit.text);
}

std::vector<std::string> render_text(const Section& s) {
  std::vector<std::string> lines;
  for (const Line& l : s.intro)
    if (l.text) lines.push_back(*l.text);
  for (const Quantity& q : s.quantities)
    if (q.in_text()) lines.push_back(text_row(q));
  for (const Line& l : s.notes)
    if (l.text) lines.push_back(*l.text);
  return lines;
}

}  // namespace shipman::report
