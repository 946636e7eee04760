// Writing figures to files (shipman/report/plots.hpp): each figure's SVG, PNG and PDF are
// one OutputFiles set (core/atomic_file.hpp), drawn into the temporaries it reserves.
// No PLplot here: plplot_renderer.cpp draws.

#include "shipman/report/plots.hpp"

#include <filesystem>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "report/plplot_renderer.hpp"
#include "shipman/core/atomic_file.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/prediction/results.hpp"

namespace shipman {
namespace fs = std::filesystem;

const char* plot_extension(PlotFormat f) {
  switch (f) {
    case PlotFormat::Svg: return "svg";
    case PlotFormat::Png: return "png";
    case PlotFormat::Pdf: return "pdf";
  }
  return "";
}

namespace {

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in && !in.eof()) throw OutputError("cannot read back " + file.string());
  return s.str();
}

/// The SVG document of `figure`: PLplot draws into `scratch` (an existing file), the
/// metadata is added in memory.
std::string svg_document(const Figure& figure, const fs::path& scratch) {
  const PlotFrame frame = render_figure(figure, PlotFormat::Svg, scratch, 0);
  return svg_with_metadata(read_file(scratch), figure, frame);
}

}  // namespace

void write_figure(const Figure& figure, const fs::path& dir, const std::vector<PlotFormat>& formats,
                  std::vector<fs::path>& written, int png_width) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw OutputError(fmt::format("cannot write the plots: {} is not a directory", dir.string()));
  check_plot_drivers(formats);
  // The figure's files are one OutputFiles set: PLplot draws each into a temporary the
  // set reserves beside its target, and they replace their predecessors together.
  OutputFiles files;
  std::vector<fs::path> targets;
  for (PlotFormat format : formats) {
    const fs::path target = dir / (figure.name + "." + plot_extension(format));
    const fs::path temporary = files.reserve(target);
    if (format == PlotFormat::Svg) {
      const std::string svg = svg_document(figure, temporary);
      std::FILE* out = std::fopen(temporary.c_str(), "wb");
      bool ok = out && std::fwrite(svg.data(), 1, svg.size(), out) == svg.size() && std::fflush(out) == 0;
      const int error = ok ? 0 : errno;
      if (out && std::fclose(out) != 0 && ok) ok = false;
      if (!ok)
        throw OutputError(fmt::format("cannot write {}: {}", target.string(), std::strerror(error ? error : errno)));
    } else {
      render_figure(figure, format, temporary, png_width);
    }
    targets.push_back(target);
  }
  files.commit();
  written.insert(written.end(), targets.begin(), targets.end());
}

std::string figure_svg(const Figure& figure) {
  std::error_code ec;
  const fs::path dir = fs::temp_directory_path(ec);
  if (ec) throw OutputError("cannot draw the plots: no temporary directory: " + ec.message());
  OutputFiles scratch;  // never committed: its temporary is removed when it goes
  return svg_document(figure, scratch.reserve(dir / ("shipman-" + figure.name + ".svg")));
}

std::vector<Figure> write_plots(const Prediction& p, const fs::path& dir, std::vector<fs::path>& written) {
  const std::vector<PlotFormat> formats{PlotFormat::Svg, PlotFormat::Png, PlotFormat::Pdf};
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw OutputError(fmt::format("cannot write the plots: {} is not a directory", dir.string()));
  check_plot_drivers(formats);
  std::vector<Figure> figures = prediction_figures(p);
  const int png_width = plot_settings(p).png_width;
  for (const Figure& f : figures) write_figure(f, dir, formats, written, png_width);
  return figures;
}

}  // namespace shipman
