// Writing figures to files (shipman/report/plots.hpp). A PNG or PDF is drawn into a
// temporary beside its target (temporary_for) and renamed over it (rename_into_place); an
// SVG is drawn into a scratch file beside its target, completed in memory and written by
// write_file_atomically. Those are the three steps a run's OutputFiles set
// (core/atomic_file.hpp) can take over: reserve(target), commit(), add(target, svg).
// No PLplot here: plplot_renderer.cpp draws.

#include "shipman/report/plots.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include "report/plplot_renderer.hpp"
#include "shipman/core/atomic_file.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/prediction.hpp"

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

/// Creates an empty file ".NAME.tmp-XXXXXX" (mode 0644) beside `target`, proving its
/// directory writable. Throws OutputError naming `target`.
fs::path create_beside(const fs::path& target) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::string name = ".";  // appended piecewise: "." + string trips GCC 12's -Wrestrict
  name += target.filename().string();
  name += ".tmp-XXXXXX";
  std::string tmpl = (dir / name).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw OutputError("cannot write " + target.string() + ": " + std::strerror(errno));
  ::fchmod(fd, 0644);
  ::close(fd);
  return tmpl;
}

/// The temporary a PNG or PDF `target` is drawn into before it replaces the target.
fs::path temporary_for(const fs::path& target) { return create_beside(target); }

/// Renames a finished temporary over its target; not forced to disk, as for every output
/// (core/atomic_file.hpp). Throws fs::filesystem_error.
void rename_into_place(const fs::path& temporary, const fs::path& target) { fs::rename(temporary, target); }

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in && !in.eof()) throw OutputError("cannot read back " + file.string());
  return s.str();
}

/// The SVG document of `figure`, drawn into `scratch` (an existing file, removed after).
std::string svg_document(const Figure& figure, const fs::path& scratch) {
  std::error_code ec;
  try {
    const PlotFrame frame = render_figure(figure, PlotFormat::Svg, scratch, 0);
    std::string svg = svg_with_metadata(read_file(scratch), figure, frame);
    fs::remove(scratch, ec);
    return svg;
  } catch (...) {
    fs::remove(scratch, ec);
    throw;
  }
}

}  // namespace

void write_figure(const Figure& figure, const fs::path& dir, const std::vector<PlotFormat>& formats,
                  std::vector<fs::path>& written, int png_width) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw OutputError(fmt::format("cannot write the plots: {} is not a directory", dir.string()));
  check_plot_drivers(formats);
  for (PlotFormat format : formats) {
    const fs::path target = dir / (figure.name + "." + plot_extension(format));
    try {
      if (format == PlotFormat::Svg) {
        // Drawn beside the target, completed in memory, written atomically in one piece.
        write_file_atomically(target, svg_document(figure, create_beside(target)));
      } else {
        const fs::path tmp = temporary_for(target);
        try {
          render_figure(figure, format, tmp, png_width);
          rename_into_place(tmp, target);
        } catch (...) {
          fs::remove(tmp, ec);
          throw;
        }
      }
    } catch (const fs::filesystem_error& e) {
      throw OutputError(fmt::format("cannot write {}: {}", target.string(), e.code().message()));
    }
    written.push_back(target);
  }
}

std::string figure_svg(const Figure& figure) {
  std::error_code ec;
  const fs::path dir = fs::temp_directory_path(ec);
  if (ec) throw OutputError("cannot draw the plots: no temporary directory: " + ec.message());
  return svg_document(figure, create_beside(dir / ("shipman-" + figure.name + ".svg")));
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
