// Plots of a study (shipman/study/study_plots.hpp): the figures (src/study/study_figures.hpp)
// drawn in each format, then report.html with them. Plotting is optional: any failure is
// returned as a message, never thrown.

#include "shipman/study/study_plots.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "shipman/core/atomic_file.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/report/plots.hpp"
#include "study/study_figures.hpp"

namespace shipman {
namespace {

using namespace study_figures;

std::vector<PlotFormat> formats_of(const std::vector<std::string>& formats) {
  std::vector<PlotFormat> fmts;
  for (const auto& f : formats) {
    if (f == "svg") fmts.push_back(PlotFormat::Svg);
    else if (f == "png") fmts.push_back(PlotFormat::Png);
    else if (f == "pdf") fmts.push_back(PlotFormat::Pdf);
  }
  return fmts;
}

/// Every figure of the study: the measures against the inputs, the overlays, and the
/// Monte-Carlo histograms; what could not be drawn is added to `problem`.
std::vector<Figure> study_figures_of(const StudyResults& r, std::string& problem) {
  std::vector<Figure> figures;
  const std::vector<SweptInput> swept = swept_inputs(r);
  const std::vector<std::string> histograms = r.histograms.empty() ? default_histograms(r) : r.histograms;
  bool length_varied = false;
  for (const SweptInput& s : swept) length_varied |= s.column.key.rfind("particulars.", 0) == 0;
  const std::size_t inputs = monte_carlo(r.kind) ? std::min<std::size_t>(swept.size(), kMonteCarloInputs) : swept.size();
  for (std::size_t k = 0; k < inputs; ++k)
    for (const auto& m : response_metrics(r, histograms))
      if (auto f = response_figure(r, swept, k, m, length_varied)) figures.push_back(std::move(*f));
  for (Figure& f : overlay_figures(r, swept)) figures.push_back(std::move(f));
  if (r.kind == "monte_carlo") {  // around cases or a grid: the measures against the points instead
    for (const auto& m : histograms) {
      if (auto f = histogram_figure(r, m)) figures.push_back(std::move(*f));
      else problem += fmt::format("{}no histogram of \"{}\": not a parameter measured by two samples or more",
                                  problem.empty() ? "" : "; ", m);
    }
  }
  return figures;
}

/// The figures written to dir / "plots" in each format; those drawn are returned.
std::vector<Figure> draw(std::vector<Figure> figures, const std::filesystem::path& dir,
                         const std::vector<PlotFormat>& fmts, StudyPlots& out) {
  std::vector<Figure> drawn;
  try {
    check_plot_drivers(fmts);
    std::error_code ec;
    std::filesystem::create_directories(dir / "plots", ec);
    if (ec) throw OutputError(fmt::format("cannot create {}: {}", (dir / "plots").string(), ec.message()));
    for (Figure& f : figures) {
      write_figure(f, dir / "plots", fmts, out.written);
      drawn.push_back(std::move(f));
    }
  } catch (const std::exception& e) {
    out.problem += std::string(out.problem.empty() ? "" : "; ") +
                   "plots not written (the study's other outputs are complete): " + e.what();
  }
  return drawn;
}

/// report.html: the summary and the plots drawn (PNG inlined when drawn, the files linked).
void write_html(const StudyResults& r, const std::vector<Figure>& drawn, const std::filesystem::path& dir,
                const std::vector<PlotFormat>& fmts, StudyPlots& out) {
  try {
    std::vector<HtmlPlot> plots;
    for (const Figure& f : drawn) {
      HtmlPlot h;
      h.name = f.name;
      h.title = f.title;
      h.group = f.group;
      if (std::find(fmts.begin(), fmts.end(), PlotFormat::Png) != fmts.end()) {
        HtmlPlot read = html_plots({f}, dir / "plots").front();
        h.png = std::move(read.png);
        h.width = read.width;
        h.height = read.height;
      }
      for (PlotFormat format : fmts) h.files.push_back(std::string("plots/") + f.name + "." + plot_extension(format));
      plots.push_back(std::move(h));
    }
    const std::filesystem::path html = dir / "report.html";
    write_file_atomically(html, study_html_report(r, plots));
    out.written.push_back(html);
  } catch (const std::exception& e) {
    out.problem += std::string(out.problem.empty() ? "" : "; ") + "report.html not written: " + e.what();
  }
}

}  // namespace

StudyPlots write_study_plots(const StudyResults& r, const std::filesystem::path& dir, const std::vector<std::string>& formats) {
  StudyPlots out;
  const std::vector<PlotFormat> fmts = formats_of(formats);
  std::vector<Figure> figures;
  if (!fmts.empty()) {
    try {
      figures = study_figures_of(r, out.problem);
    } catch (const std::exception& e) {
      out.problem = std::string("plots not drawn: ") + e.what();
      figures.clear();
    }
  }
  std::vector<Figure> drawn;
  if (!figures.empty()) drawn = draw(std::move(figures), dir, fmts, out);
  write_html(r, drawn, dir, fmts, out);
  return out;
}

}  // namespace shipman
