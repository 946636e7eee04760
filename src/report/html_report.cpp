// report.html (docs/plots.md, "The HTML report"): the header and contents, then one
// section per part of the prediction, each written by its own function
// (report/html_sections.hpp); the sections report.txt shares are built once
// (report/report_sections.hpp) and rendered here from the same rows.
#include "shipman/report/html_report.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "report/hull_pages.hpp"
#include "report/distance_decimals.hpp"
#include "report/html_sections.hpp"
#include "report/report_sections.hpp"
#include "shipman/core/atomic_file.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/report/text_report.hpp"

namespace shipman {
namespace fs = std::filesystem;

namespace html {

HtmlReport::HtmlReport(const Prediction& prediction, const std::vector<HtmlPlot>& plots_to_place)
    : p(prediction),
      u(prediction.ship.display.imperial),
      // Distances with enough decimals for a small model (report/distance_decimals.hpp).
      dd(prediction.options.printed_distances == PrintedDistances::Truncated
             ? 0
             : distance_decimals(prediction.ship.particulars.length_between_perpendiculars / u.length)),
      plots(plots_to_place),
      placed(plots_to_place.size(), false) {}

namespace {

/// The sections in the page's order, as (id, heading) for the contents.
std::vector<std::pair<std::string, std::string>> contents(const Prediction& p, const HullModel& hull) {
  std::vector<std::pair<std::string, std::string>> contents;
  contents.emplace_back("ship", "Ship data");
  if (p.xfit) contents.emplace_back("xfit", "X coefficients from resistance and propeller data");
  hull.visit([&](const auto& model) { model_contents(contents, model); });
  if (!p.turning_parameters.empty() || !p.turning_circles.empty()) contents.emplace_back("turning", "Turning circles");
  if (!p.zigzags.empty()) contents.emplace_back("zigzag", "Zig-zag maneuvers");
  if (p.spiral || p.reverse_spiral) contents.emplace_back("spiral", "Spiral");
  if (!p.pull_outs.empty()) contents.emplace_back("pull_out", "Pull-out tests");
  if (p.crash_stop && p.ship.stopping) contents.emplace_back("crash_stop", "Crash stop");
  if (p.imo) contents.emplace_back("imo", "IMO manoeuvrability criteria");
  contents.emplace_back("provenance", "Provenance");
  contents.emplace_back("warnings", "Warnings");
  return contents;
}

/// The document head, the title and what the page is, and the contents.
void head(HtmlReport& r, const HullModel& hull) {
  const Prediction& p = r.p;
  Page& page = r.page;
  page.line("<!DOCTYPE html>");
  page.line("<html lang=\"en\"><head><meta charset=\"utf-8\">");
  page.line("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">");
  page.line("<meta name=\"generator\" content=\"shipman\">");
  page.line("<title>" + esc(p.ship.title) + " — maneuvering prediction</title>");
  page.line(std::string("<style>") + kStyle + "</style>");
  page.line("</head><body>");
  page.line("<header><h1>" + esc(p.ship.title) + "</h1>");
  if (!p.ship.identification.empty()) page.line("<p class=\"meta\">" + esc(p.ship.identification) + "</p>");
  page.line("<p class=\"meta\">Prediction of the standard maneuvers by shipman (the successor of DTMB program XPMC, "
            "Report 2130, 1965). " +
            *report::integration_line(p).html +
            " Rudder angles + to port; heading, yaw rate and transfer + to starboard." +
            (p.options.plot_convention == PlotConvention::StarboardPositive
                 ? " The plots show the rudder + to starboard (plot convention starboard-positive)."
                 : "") +
            "</p>");
  page.line("</header>");
  page.line("<nav><h2 id=\"contents\">Contents</h2><ol>");
  for (const auto& [id, name] : contents(p, hull))
    page.line("<li><a href=\"#" + id + "\">" + esc(name) + "</a></li>");
  page.line("</ol></nav>");
}

/// The plots no section took, the provenance, the warnings and the footer.
void tail(HtmlReport& r) {
  const Prediction& p = r.p;
  Page& page = r.page;
  const bool rest = std::find(r.placed.begin(), r.placed.end(), false) != r.placed.end();
  if (rest) {
    page.line("<section id=\"other_plots\"><h2>Other plots</h2>");
    r.figures("");
    page.line("</section>");
  }
  page.line("<section id=\"provenance\"><h2>Provenance</h2><table class=\"provenance\">");
  for (const auto& [label, value] : provenance_rows(p))
    // Text, not numbers: left-aligned (the page's tables right-align their cells).
    page.line("<tr><th>" + esc(label) + "</th><td style=\"text-align:left\"><code>" + esc(value) +
              "</code></td></tr>");
  page.line("</table></section>");
  page.line("<section id=\"warnings\"><h2>Warnings</h2>");
  if (p.warnings.empty()) {
    page.line("<p>None.</p>");
  } else {
    page.line("<ul>");
    for (const auto& w : p.warnings) page.line("<li class=\"warning\">" + esc(w) + "</li>");
    page.line("</ul>");
  }
  page.line("</section>");
  page.line("<footer>The numbers are also in results.json and report.txt in this directory; the plots as SVG, PNG "
            "and PDF files (linked under each plot). Units: lengths in " +
            std::string(r.u.length_name) + ", speeds in knots, angles in degrees, times in seconds.</footer>");
  page.line("</body></html>");
}

}  // namespace
}  // namespace html

std::string html_report(const Prediction& p, const std::vector<HtmlPlot>& plots) {
  html::HtmlReport r(p, plots);
  const HullModel hull = prediction_model(p);
  html::head(r, hull);
  r.page.raw(report::render_html(report::ship_data_section(p, report::hull_rows(p, hull))));  // page 1
  html::xfit_section(r);                                                                        // page 2
  hull.visit([&](const auto& model) { html::model_sections(r, model); });
  html::coefficients_section(r, hull);  // page 3
  html::turning_section(r);             // pages 4-6
  html::zigzag_section(r);              // pages 7-8
  html::spiral_section(r);              // pages 9-10
  html::pull_out_section(r);
  html::crash_stop_section(r);
  html::imo_section(r);
  html::tail(r);
  return r.page.str();
}

std::vector<HtmlPlot> html_plots(const std::vector<Figure>& figures, const fs::path& dir) {
  std::vector<HtmlPlot> out;
  for (const Figure& f : figures) {
    HtmlPlot h;
    h.name = f.name;
    h.title = f.title;
    h.group = f.group;
    const fs::path png = dir / (f.name + ".png");
    std::ifstream in(png, std::ios::binary);
    if (!in) throw OutputError("cannot read " + png.string() + " back for report.html");
    std::ostringstream s;
    s << in.rdbuf();
    h.png = s.str();
    // Size from the IHDR chunk (bytes 16..23, big-endian).
    if (h.png.size() >= 24 && h.png.compare(12, 4, "IHDR") == 0) {
      auto be32 = [&](std::size_t i) {
        return (static_cast<unsigned char>(h.png[i]) << 24) | (static_cast<unsigned char>(h.png[i + 1]) << 16) |
               (static_cast<unsigned char>(h.png[i + 2]) << 8) | static_cast<unsigned char>(h.png[i + 3]);
      };
      h.width = static_cast<int>(be32(16));
      h.height = static_cast<int>(be32(20));
    }
    for (const char* ext : {"svg", "png", "pdf"})
      if (fs::exists(dir / (f.name + "." + ext))) h.files.push_back(f.name + "." + ext);
    out.push_back(std::move(h));
  }
  return out;
}

void write_plots_and_html_report(const Prediction& p, const fs::path& dir, std::vector<fs::path>& written) {
  const std::vector<Figure> drawn = write_plots(p, dir, written);
  const fs::path html = dir / "report.html";
  write_file_atomically(html, html_report(p, html_plots(drawn, dir)));
  written.push_back(html);
}

}  // namespace shipman