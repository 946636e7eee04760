#include "report/html_page.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>

#include "report/html_parts.hpp"
#include "report/markup.hpp"

namespace shipman::html {
namespace {

std::string base64(std::string_view bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

}  // namespace

std::string esc(std::string_view s) { return xml_escape(s); }

/// "−" for a missing value, else the formatted number (minus sign as U+2212).
std::string num(const std::optional<double>& v, int decimals) {
  if (!v || !std::isfinite(*v)) return "–";
  std::string s = fmt::format("{:.{}f}", *v, decimals);
  if (s == "-0" || s.find_first_not_of("-0.") == std::string::npos) s.erase(0, s[0] == '-' ? 1 : 0);
  if (!s.empty() && s[0] == '-') s = "−" + s.substr(1);
  return s;
}
std::string num(double v, int decimals) { return num(std::optional<double>(v), decimals); }
std::string sci(double v) { return std::isfinite(v) ? fmt::format("{:.4e}", v) : "–"; }
std::optional<double> scaled(const std::optional<double>& v, double unit) {
  if (!v) return std::nullopt;
  return *v / unit;
}

std::string th(const std::string& name, const std::string& unit) {
  return esc(name) + (unit.empty() ? "" : "<br><span class=\"u\">" + esc(unit) + "</span>");
}

std::string status_text(const RunResult& r) {
  switch (r.outcome) {
    case Outcome::Failed: return "FAILED";
    case Outcome::TimeLimited: return "time limit";
    case Outcome::Completed: return "completed";
  }
  return "FAILED";
}

void Page::table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
                 const std::string& cls, const std::string& caption) {
  line("<div class=\"block\">");
  if (!caption.empty()) line("<h3>" + esc(caption) + "</h3>");
  line(cls.empty() ? "<table>" : "<table class=\"" + cls + "\">");
  raw("<thead><tr>");
  for (const auto& h : head) raw("<th>" + h + "</th>");
  line("</tr></thead>");
  line("<tbody>");
  for (const auto& r : rows) {
    raw("<tr>");
    for (const auto& c : r) raw("<td>" + esc(c) + "</td>");
    line("</tr>");
  }
  line("</tbody></table></div>");
}

void Page::figures(const std::vector<HtmlPlot>& plots, const std::string& group, std::vector<bool>& placed) {
  bool any = false;
  for (std::size_t i = 0; i < plots.size(); ++i) {
    const HtmlPlot& pl = plots[i];
    if (placed[i] || (!group.empty() && pl.group != group)) continue;
    placed[i] = true;
    if (!any) line("<div class=\"figures\">");
    any = true;
    raw("<figure id=\"fig-" + esc(pl.name) + "\">");
    if (!pl.png.empty())
      raw(fmt::format("<img src=\"data:image/png;base64,{}\" alt=\"{}\"{}>", base64(pl.png), esc(pl.title),
                      pl.width > 0 ? fmt::format(" width=\"{}\" height=\"{}\"", pl.width, pl.height) : ""));
    raw("<figcaption>" + esc(pl.title));
    if (!pl.files.empty()) {
      raw(" <span class=\"files\">");
      for (std::size_t k = 0; k < pl.files.size(); ++k) {
        const std::string ext = std::filesystem::path(pl.files[k]).extension().string();
        raw(fmt::format("{}<a href=\"{}\">{}</a>", k ? " · " : "", esc(pl.files[k]),
                        esc(ext.empty() ? pl.files[k] : ext.substr(1))));
      }
      raw("</span>");
    }
    line("</figcaption></figure>");
  }
  if (any) line("</div>");
}

const char* const kStyle = R"(
:root { color-scheme: light; }
body { font: 15px/1.45 "DejaVu Sans", "Liberation Sans", Arial, sans-serif; color: #1b1b1b; background: #fff;
       margin: 0 auto; padding: 1.2em 2em 3em; max-width: 1500px; }
h1 { font-size: 1.6em; margin: 0.2em 0; }
h2 { font-size: 1.3em; margin: 1.8em 0 0.5em; padding-bottom: 0.2em; border-bottom: 2px solid #444; }
h3 { font-size: 1.05em; margin: 1.2em 0 0.4em; }
.meta { color: #444; margin: 0.1em 0; }
nav ol { columns: 3; padding-left: 1.4em; }
table { border-collapse: collapse; margin: 0.4em 0 1em; font-variant-numeric: tabular-nums; }
.row { display: flex; flex-wrap: wrap; gap: 0 2.5em; align-items: flex-start; }
.block { max-width: 100%; overflow-x: auto; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; }
th { background: #ececec; font-weight: 600; vertical-align: bottom; }
td { text-align: right; }
td:first-child { text-align: left; }
.u { font-weight: normal; color: #555; font-size: 0.88em; }
table.kv td:nth-child(2) { text-align: right; }
table.kv td:nth-child(3) { text-align: left; color: #555; }
table.coef td:nth-child(odd) { text-align: left; }
table.imo td { white-space: nowrap; }
table.imo td:first-child, table.imo td.note { white-space: normal; text-align: left; }
table.imo td.note { min-width: 16em; }
table.history { font-size: 0.88em; }
.pass { color: #0a6b2a; font-weight: 600; }
.fail { color: #a11; font-weight: 600; }
.na { color: #666; font-style: italic; }
.note { color: #444; font-size: 0.92em; }
.warning { color: #8a4b00; }
.figures { display: grid; grid-template-columns: minmax(0, 1100px); gap: 1.2em; margin: 0.8em 0; }
figure { margin: 0; border: 1px solid #ddd; padding: 0.4em; background: #fff; }
figure img { width: 100%; height: auto; display: block; }
figcaption { font-size: 0.9em; color: #333; padding: 0.3em 0.2em 0; }
.files a { color: #444; }
details { margin: 0.3em 0 1em; }
summary { cursor: pointer; color: #333; }
footer { margin-top: 3em; color: #555; font-size: 0.9em; }
/* Printed (docs/plots.md section 4): A4 pages; a table, a plot or a caption with its table
   never split; each chapter on a new page; the plots as wide as the text, no taller than
   half a page; the collapsed histories (in the CSV files) and the file links left out. */
@page { size: A4 portrait; margin: 14mm 13mm 15mm; }
@media print {
  body { font-size: 8.6pt; line-height: 1.3; max-width: none; margin: 0; padding: 0; }
  h1 { font-size: 15pt; }
  h2 { font-size: 12pt; margin: 0 0 0.5em; break-after: avoid-page; }
  section { break-before: page; }
  section#ship, section#warnings { break-before: auto; }
  h3, h3 + .note { break-after: avoid-page; }
  nav ol { columns: 2; }
  .row { display: block; }
  .block { overflow: visible; break-inside: avoid-page; }
  table { break-inside: avoid-page; }
  tr, th, td { break-inside: avoid-page; }
  thead { display: table-header-group; }
  table { font-size: 8pt; line-height: 1.25; }
  th, td { padding: 0.08em 0.45em; }
  table.imo td.note { min-width: 12em; }
  .figures { display: block; margin: 0.4em 0; }
  figure { break-inside: avoid-page; border: none; padding: 0; margin: 0 0 0.8em; }
  figure img { width: auto; height: auto; max-width: 100%; max-height: 112mm; margin: 0 auto; }
  figcaption { text-align: center; }
  .files, details { display: none; }
  a { color: inherit; text-decoration: none; }
  footer { margin-top: 1.5em; break-inside: avoid-page; }
}
)";

}  // namespace shipman::html

// The pieces the study's report.html shares (report/html_parts.hpp).
namespace shipman::html_parts {

std::string style() { return html::kStyle; }

std::string table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
                  const std::string& cls, const std::string& caption) {
  html::Page page;
  page.table(head, rows, cls, caption);
  return page.str();
}

std::string th(const std::string& name, const std::string& unit) { return html::th(name, unit); }

std::string figures(const std::vector<HtmlPlot>& plots) {
  html::Page page;
  std::vector<bool> placed(plots.size(), false);
  page.figures(plots, "", placed);
  return page.str();
}

std::string num(const std::optional<double>& v, int decimals) { return html::num(v, decimals); }

std::string escape(std::string_view s) { return html::esc(s); }

}  // namespace shipman::html_parts
