// report.txt (docs/report.md): the contents page, then the pages in the order of the
// 1965 report's pages 1-10 and those shipman adds after them. Each part is written by its
// own function (report/text_pages.hpp); the sections both reports share are built once
// (report/report_sections.hpp).
#include "shipman/report/text_report.hpp"

#include <cctype>
#include <fmt/format.h>

#include "report/hull_pages.hpp"
#include "report/distance_decimals.hpp"
#include "report/report_sections.hpp"
#include "report/text_pages.hpp"

namespace shipman {
namespace text {

int Pages::begin() {
  pages_.emplace_back();
  const int n = static_cast<int>(pages_.size());
  line(fmt::format("{:<96}PAGE {}", title_, n));
  line("");
  return n;
}

std::string Pages::join() const {
  std::string out;
  for (std::size_t i = 0; i < pages_.size(); ++i) {
    if (i > 0) out += "\f\n";
    out += pages_[i];
  }
  return out;
}

TextReport::TextReport(const Prediction& prediction)
    : p(prediction),
      pr(prediction.ship.display.imperial),
      at_steps(prediction.options.events == EventLocation::FirstSample),
      truncated(prediction.options.printed_distances == PrintedDistances::Truncated),
      // Distances with enough decimals for a small model; the XPMC truncation is of whole units.
      decimals(truncated ? 0 : distance_decimals(prediction.ship.particulars.length_between_perpendiculars / pr.length)),
      pages(prediction.ship.title) {}

void TextReport::section(const report::Section& s) {
  begin(s.text_contents);
  for (const std::string& l : report::render_text(s)) pages.line(l);
}

void TextReport::lines(const std::string& block) {
  std::size_t start = 0;
  for (std::size_t end; (end = block.find('\n', start)) != std::string::npos; start = end + 1)
    pages.line(block.substr(start, end - start));
  pages.line(block.substr(start));
}

std::string e5(double v) { return fmt::format("{:.1f}E-5", v * 1e5); }

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

namespace {

/// The first page: the title, the contents and the provenance.
std::string contents_page(const TextReport& r) {
  const Prediction& p = r.p;
  std::string head = fmt::format("{:<96}\n\nCONTENTS\n\n", p.ship.title);
  if (!p.ship.identification.empty()) head = fmt::format("{}\n{}\n\nCONTENTS\n\n", p.ship.title, p.ship.identification);
  for (const auto& [name, page] : r.contents) head += fmt::format("  {} PAGE {}\n", report::dotted(name, 48), page);
  head += "\nPROVENANCE\n\n";
  for (const auto& [label, value] : provenance_rows(p)) head += fmt::format("  {:<16}{}\n", label, value);
  return head;
}

}  // namespace
}  // namespace text

std::string text_report(const Prediction& p) {
  text::TextReport r(p);
  const HullModel hull = prediction_model(p);
  r.section(report::ship_data_section(p, report::hull_rows(p, hull)));  // page 1
  if (p.xfit) text::xfit_page(r);                                        // page 2
  hull.visit([&](const auto& model) { text::model_pages(r, model); });
  text::coefficients_page(r, hull);  // page 3
  text::turning_parameters_page(r);  // page 4
  text::turning_circle_pages(r);     // pages 5-6
  text::zigzag_pages(r);             // pages 7-8
  text::spiral_pages(r);             // pages 9-10
  text::pull_out_page(r);
  text::reverse_spiral_pages(r);
  text::crash_stop_pages(r);
  text::imo_page(r);
  return text::contents_page(r) + "\f\n" + r.pages.join();
}

std::string integrator_description(const IntegratorOptions& o) {
  if (o.kind == IntegratorKind::Classic)
    return fmt::format("classic (1965) semi-implicit Euler, step_s {:g}", o.classic_step);
  return fmt::format("adaptive Dormand-Prince 5(4), rel_tol {:g}, abs_tol {:g}, max_step_s {:g}", o.rel_tol,
                     o.abs_tol, o.max_step);
}

std::vector<std::pair<std::string, std::string>> provenance_rows(const Prediction& p) {
  const Provenance& v = p.provenance;
  std::vector<std::pair<std::string, std::string>> rows;
  auto add = [&](const char* label, const std::string& value) {
    if (!value.empty()) rows.emplace_back(label, value);
  };
  add("SHIPMAN", v.shipman_version);
  add("DATE (UTC)", v.date_utc);
  add("SHIP FILE", v.input_file);
  add("SHA-256", v.input_sha256);
  add("COMMAND", v.command_line);
  add("INTEGRATOR", integrator_description(p.options.integrator));
  return rows;
}

}  // namespace shipman
