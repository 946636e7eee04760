// Drawing a Figure with PLplot's cairo drivers (SVG, PNG, PDF; no X server): devices,
// page layout, legend, and the SVG's metadata. The one file that includes PLplot.

#include "report/plplot_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <mutex>
#include <plplot/plstream.h>
#include <unistd.h>

#include "report/markup.hpp"
#include "report/value_range.hpp"
#include "shipman/core/errors.hpp"

namespace shipman {
namespace fs = std::filesystem;

std::pair<int, int> png_size(const Figure& figure, int png_width) {
  return {png_width, static_cast<int>(std::lround(png_width * figure.aspect))};
}

namespace {

/// PLplot keeps global state: one figure at a time.
std::mutex& plplot_mutex() {
  static std::mutex m;
  return m;
}

const char* device_of(PlotFormat f) {
  switch (f) {
    case PlotFormat::Svg: return "svgcairo";
    case PlotFormat::Png: return "pngcairo";
    case PlotFormat::Pdf: return "pdfcairo";
  }
  return "";
}

/// PLplot calls this instead of exit() on a fatal error; thrown through the C library
/// (built with unwind tables), it becomes an OutputError. The checks before plinit make
/// this a last resort.
int plplot_exit_handler(const char* message) {
  throw OutputError(std::string("PLplot failed: ") + (message ? message : "unknown error"));
}

/// The messages of PLplot's plabort() during one drawing (it goes on after them, with
/// the call that failed skipped: the drawing is wrong, so it is a failure).
std::string& plplot_aborts() {
  static std::string text;
  return text;
}
void plplot_abort_handler(const char* message) {
  plplot_aborts() += message ? message : "unknown error";
  plplot_aborts() += "; ";
}

/// Holds what PLplot prints to stderr (plwarn() writes there directly, with no handler)
/// while it draws one figure: file descriptor 2 goes to an unlinked temporary file, and
/// text() gives back what was written, trimmed. Plotting runs on one thread, under the
/// PLplot mutex; shipman writes nothing else to stderr meanwhile.
class StderrCapture {
 public:
  StderrCapture() {
    std::fflush(stderr);
    char name[] = "/tmp/shipman-plplot-XXXXXX";
    file_ = ::mkstemp(name);
    if (file_ < 0) return;  // nothing captured: PLplot's lines would show, the checks still apply
    ::unlink(name);
    saved_ = ::dup(2);
    if (saved_ < 0 || ::dup2(file_, 2) < 0) restore();
  }
  ~StderrCapture() {
    restore();
    if (file_ >= 0) ::close(file_);
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  /// Ends the capture; what PLplot wrote, with its blank lines and "***" banners removed.
  std::string text() {
    restore();
    std::string all;
    if (file_ < 0) return all;
    char buf[4096];
    for (off_t at = 0;;) {
      const ssize_t n = ::pread(file_, buf, sizeof buf, at);
      if (n <= 0 || all.size() > 65536) break;
      all.append(buf, static_cast<std::size_t>(n));
      at += n;
    }
    std::string out;
    std::size_t start = 0;
    while (start < all.size()) {
      std::size_t end = all.find('\n', start);
      if (end == std::string::npos) end = all.size();
      std::string line = all.substr(start, end - start);
      start = end + 1;
      if (line.empty() || line.rfind("***", 0) == 0) continue;
      out += (out.empty() ? "" : "; ") + line;
    }
    return out;
  }

 private:
  void restore() {
    if (saved_ >= 0) {
      std::fflush(stderr);
      ::dup2(saved_, 2);
      ::close(saved_);
      saved_ = -1;
    }
  }
  int file_ = -1, saved_ = -1;
};

std::vector<std::string> available_devices() {
  // PLplot exits the process when it finds no driver at all: look first, and route any
  // fatal error of plgDevs through the handler.
  if (const char* dir = std::getenv("PLPLOT_DRV_DIR")) {
    std::error_code ec;
    bool any = false;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      any |= it->path().extension() == ".driver_info";
    if (!any) return {};
  }
  plsexit(plplot_exit_handler);
  struct Reset {
    ~Reset() { plsexit(nullptr); }
  } reset;
  std::vector<const char*> menus(256), names(256);
  int n = static_cast<int>(names.size());
  const char** mp = menus.data();
  const char** np = names.data();
  plgDevs(&mp, &np, &n);
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i)
    if (np[i]) out.emplace_back(np[i]);
  return out;
}

void require_devices(const std::vector<PlotFormat>& formats) {
  static const std::vector<std::string> devices = available_devices();
  for (PlotFormat f : formats) {
    const std::string dev = device_of(f);
    if (std::find(devices.begin(), devices.end(), dev) == devices.end()) {
      const char* dir = std::getenv("PLPLOT_DRV_DIR");
      throw OutputError(fmt::format(
          "cannot draw the {} plots: the PLplot driver \"{}\" is not installed (Debian package "
          "plplot-driver-cairo{})",
          plot_extension(f), dev, dir ? fmt::format("; PLPLOT_DRV_DIR is set to {}", dir) : ""));
    }
  }
}

void set_palette(plstream& pls) {
  const auto& pal = plot_palette();
  std::vector<PLINT> r, g, b;
  for (const auto& c : pal) {
    r.push_back(c.r);
    g.push_back(c.g);
    b.push_back(c.b);
  }
  pls.scmap0(r.data(), g.data(), b.data(), static_cast<PLINT>(pal.size()));
}

/// Line styles in micrometres at the 900 pt reference page, scaled with it.
void set_style(plstream& pls, int style, double scale) {
  auto apply = [&](std::vector<PLINT> marks, std::vector<PLINT> spaces) {
    for (auto& m : marks) m = static_cast<PLINT>(m * scale);
    for (auto& s : spaces) s = static_cast<PLINT>(s * scale);
    pls.styl(static_cast<PLINT>(marks.size()), marks.data(), spaces.data());
  };
  switch (style) {
    case 2: apply({3600}, {2000}); break;            // dashed
    case 3: apply({600}, {1400}); break;             // dotted
    case 4: apply({3600, 600}, {1400, 1400}); break;  // dash-dot
    default: pls.styl(0, nullptr, nullptr); break;   // solid
  }
}

/// Number of characters (UTF-8 code points) of a label.
std::size_t text_chars(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

/// Width of the longest tick label of an axis [characters], as PLplot's fixed-point
/// labels will print it.
std::size_t tick_label_chars(double lo, double hi) {
  const double span = std::abs(hi - lo);
  const int decimals = span <= 0 ? 0 : std::max(0, -static_cast<int>(std::floor(std::log10(span / 5))));
  const auto len = [&](double v) { return fmt::format("{:.{}f}", v, decimals).size(); };
  return std::max(len(lo), len(hi));
}

constexpr double kCharMm = 4.0;          // axis-label character height on the 900 pt page [mm]
constexpr double kLegendText = 0.9;      // legend text, relative
constexpr double kLegendSpacing = 1.8;   // legend rows [character heights]
constexpr double kLegendPlotWidth = 0.07;  // legend sample line [normalised viewport width]

/// Draws `f` on an initialised stream whose page is `width` x `height` device units
/// (72 per inch); `scale` multiplies text, symbols, line widths and dashes (1 for a
/// 900-unit-wide page).
PlotFrame draw(plstream& pls, const Figure& f, double width, double height, double scale) {
  pls.adv(0);
  const double ch = kCharMm * scale;  // character height [mm]
  pls.schr(ch, 1.0);
  const double mm_per_unit = 25.4 / 72.0;
  const double page_w = width * mm_per_unit, page_h = height * mm_per_unit;  // [mm]
  const double line_y = ch / page_h, line_x = ch / page_w;  // one character height, normalised

  std::vector<const PlotLine*> entries;
  for (const PlotLine& l : f.lines)
    if (!l.legend.empty()) entries.push_back(&l);

  // Margins: y tick labels and label left; x tick labels and label below, and the
  // legend when it is below; two title lines above.
  const double y_tick_chars = static_cast<double>(tick_label_chars(f.y_min, f.y_max));
  const double y_label_disp = 1.2 + 0.62 * y_tick_chars + 1.0;
  const double x_label_disp = 3.2;
  double vx0 = (y_label_disp + 1.2) * line_x, vx1 = 1 - 2.0 * line_x;
  // Room right of the axes: a legend there, then the colour bar.
  const bool legend_right = f.legend == LegendPlace::Right && !entries.empty();
  double legend_sample_mm = 0, legend_w_mm = 0, bar_w_mm = 0, bar_total_mm = 0;
  std::size_t bar_tick_chars = 0;
  if (legend_right) {
    std::size_t longest = 0;
    for (const PlotLine* l : entries) longest = std::max(longest, text_chars(l->legend));
    legend_sample_mm = 2.8 * ch;
    legend_w_mm = legend_sample_mm + (0.62 * static_cast<double>(std::min<std::size_t>(longest, 48)) + 2.6) * ch * kLegendText;
  }
  if (f.color_bar) {
    bar_tick_chars = tick_label_chars(f.color_bar->min, f.color_bar->max);
    bar_w_mm = 1.4 * ch;
    bar_total_mm = 1.5 * ch + bar_w_mm + (0.62 * static_cast<double>(bar_tick_chars) + 3.4) * ch;
  }
  vx1 -= (legend_w_mm + bar_total_mm) / page_w;
  // Legend below: as many columns as the longest entry allows.
  int ncol = 1, nrow = static_cast<int>(entries.size());
  if (f.legend == LegendPlace::Below && !entries.empty()) {
    std::size_t longest = 0;
    for (const PlotLine* l : entries) longest = std::max(longest, text_chars(l->legend));
    const double text_mm = 0.75 * static_cast<double>(longest) * ch * kLegendText;
    const double vp_mm = (vx1 - vx0) * page_w;
    const double entry = kLegendPlotWidth + (1.5 * ch * kLegendText + text_mm) / vp_mm;
    ncol = std::clamp(static_cast<int>(0.92 / entry), 1, std::min<int>(3, static_cast<int>(entries.size())));
    nrow = (static_cast<int>(entries.size()) + ncol - 1) / ncol;
  }
  const double legend_h =
      f.legend == LegendPlace::Below && !entries.empty() ? (nrow * 2.1 + 1.6) : 0.0;
  constexpr double kNoteSize = 0.7;  // the convention note at the page's foot, relative
  const double note_h = f.convention_note.empty() ? 0.0 : 1.3 * kNoteSize + 0.3;
  double vy0 = (x_label_disp + 1.3 + legend_h + (legend_h > 0 ? 0.6 : 0) + note_h) * line_y;
  double vy1 = 1 - (f.subtitle.empty() ? 2.6 : 4.0) * line_y;
  pls.vpor(vx0, vx1, vy0, vy1);
  double x0 = f.x_min, x1 = f.x_max, y0 = f.y_min, y1 = f.y_max;
  if (f.equal_scales) {
    const double phys = ((vy1 - vy0) * height) / ((vx1 - vx0) * width);
    const double data = (y1 - y0) / (x1 - x0);
    if (data < phys) {
      const double grow = (x1 - x0) * phys - (y1 - y0);
      y0 -= grow / 2;
      y1 += grow / 2;
    } else {
      const double grow = (y1 - y0) / phys - (x1 - x0);
      x0 -= grow / 2;
      x1 += grow / 2;
    }
  }
  pls.wind(x0, x1, y0, y1);
  const PlotFrame frame{vx0 * width, (1 - vy1) * height, vx1 * width, (1 - vy0) * height, x0, x1, y0, y1};
  // World units per mm on the page, for text offsets.
  const double wx_per_mm = (x1 - x0) / ((vx1 - vx0) * page_w), wy_per_mm = (y1 - y0) / ((vy1 - vy0) * page_h);

  // Grid and reference lines under the data.
  pls.col0(2);
  pls.width(0.6 * scale);
  set_style(pls, 1, scale);
  pls.box("g", 0, 0, "g", 0, 0);
  pls.col0(kReferenceColor);
  pls.width(1.0 * scale);
  for (double x : f.x_grid) pls.join(x, y0, x, y1);
  for (double y : f.y_grid) {
    set_style(pls, y == 0 ? 1 : 2, scale);
    pls.join(x0, y, x1, y);
  }
  set_style(pls, 1, scale);

  for (const PlotLine& l : f.lines) {
    if (l.x.empty()) continue;
    const PLINT n = static_cast<PLINT>(l.x.size());
    if (l.fill) {
      pls.col0(*l.fill);
      pls.fill(n, l.x.data(), l.y.data());
    }
    pls.col0(l.color);
    if (l.draw_line && n >= 2) {
      set_style(pls, l.style, scale);
      pls.width(l.width * scale);
      pls.line(n, l.x.data(), l.y.data());
      set_style(pls, 1, scale);
    }
    if (!l.symbol.empty()) {
      const double h = ch * 0.9 * l.symbol_scale;
      pls.schr(h, 1.0);
      std::vector<double> ys = l.y;
      for (double& y : ys) y += l.symbol_dy * h * wy_per_mm;
      pls.string(n, l.x.data(), ys.data(), l.symbol.c_str());
      pls.schr(ch, 1.0);
    }
  }
  for (const PlotText& t : f.texts) {
    pls.col0(t.color);
    const double h = ch * t.scale;
    pls.schr(h, 1.0);
    const double x = t.x + t.dx * h * wx_per_mm, y = t.y + t.dy * h * wy_per_mm;
    if (t.vertical)
      pls.ptex(x, y, 0.0, 1.0, t.just, t.text.c_str());
    else
      pls.ptex(x, y, 1.0, 0.0, t.just, t.text.c_str());
  }
  pls.schr(ch, 1.0);

  // Axes on top; fixed-point tick labels ("2000", never "2 (x10^3)").
  pls.col0(1);
  pls.width(1.2 * scale);
  pls.box("bcnstf", 0, 0, "bcnstvf", 0, 0);
  pls.mtex("b", x_label_disp, 0.5, 0.5, f.x_label.c_str());
  pls.mtex("l", y_label_disp, 0.5, 0.5, f.y_label.c_str());
  // Titles: shrunk to the page width when long (a long ship title).
  auto fitting = [&](const std::string& text, double size) {
    const double est = 0.75 * static_cast<double>(text_chars(text)) * ch * size;  // [mm]
    return est > 0.96 * page_w ? size * 0.96 * page_w / est : size;
  };
  const double title_size = fitting(f.title, 1.15), subtitle_size = fitting(f.subtitle, 0.85);
  pls.schr(ch * title_size, 1.0);
  pls.mtex("t", f.subtitle.empty() ? 1.0 : 2.3 * 1.15 / title_size, 0.5, 0.5, f.title.c_str());
  pls.schr(ch * subtitle_size, 1.0);
  if (!f.subtitle.empty()) pls.mtex("t", 0.9 * 0.85 / subtitle_size, 0.5, 0.5, f.subtitle.c_str());
  // The signs the plot is drawn in, right-aligned at the page's foot.
  if (!f.convention_note.empty()) {
    pls.col0(kAnnotationColor);
    const double size = fitting(f.convention_note, kNoteSize);
    pls.schr(ch * size, 1.0);
    // mtex's displacement is in character heights of the current size, from the box.
    const double foot = vy0 / line_y - 0.75 * kNoteSize;  // [axis-label heights] to the baseline
    pls.mtex("b", foot / size, 1.0, 1.0, f.convention_note.c_str());
    pls.col0(1);
  }
  pls.schr(ch, 1.0);

  // The colour bar: the scale's steps as filled boxes, ticks and label on its right.
  auto draw_color_bar = [&] {
    if (!f.color_bar) return;
    double lo = f.color_bar->min, hi = f.color_bar->max;
    if (!(hi > lo)) hi = lo + 1;
    const double bx0 = vx1 + (legend_w_mm + 1.5 * ch) / page_w, bx1 = bx0 + bar_w_mm / page_w;
    pls.vpor(bx0, bx1, vy0, vy1);
    pls.wind(0, 1, lo, hi);
    for (int k = 0; k < kScaleColors; ++k) {
      const double y0k = lo + (hi - lo) * k / kScaleColors, y1k = lo + (hi - lo) * (k + 1) / kScaleColors;
      PLFLT xs[4] = {0, 1, 1, 0}, ys[4] = {y0k, y0k, y1k, y1k};
      pls.col0(kScaleColor0 + k);
      pls.fill(4, xs, ys);
    }
    pls.col0(1);
    pls.width(1.0 * scale);
    pls.schr(ch * 0.85, 1.0);
    pls.box("bc", 0, 0, "bcmstvf", 0, 0);
    pls.mtex("r", 0.62 * static_cast<double>(bar_tick_chars) / 0.85 + 1.6, 0.5, 0.5, f.color_bar->label.c_str());
    pls.schr(ch, 1.0);
  };

  // Legend.
  if (entries.empty()) {
    draw_color_bar();
    return frame;
  }
  const PLINT ne = static_cast<PLINT>(entries.size());
  std::vector<PLINT> opt(ne), text_colors(ne, 1), line_colors(ne), line_styles(ne, 1), symbol_colors(ne),
      symbol_numbers(ne, 1), box_colors(ne, 0), box_patterns(ne, 0);
  std::vector<PLFLT> line_widths(ne), symbol_scales(ne), box_scales(ne, 0), box_widths(ne, 0);
  std::vector<const char*> texts(ne), symbols(ne);
  for (PLINT i = 0; i < ne; ++i) {
    const PlotLine& l = *entries[i];
    opt[i] = (l.draw_line ? PL_LEGEND_LINE : 0) | (l.symbol.empty() ? 0 : PL_LEGEND_SYMBOL);
    if (opt[i] == 0) opt[i] = PL_LEGEND_NONE;
    line_colors[i] = l.color;
    // pllegend draws with PLplot's built-in styles: 2 = short dashes, 3 = long dashes,
    // 8 = dotted-ish; close enough to ours at legend size.
    line_styles[i] = l.style == 2 ? 3 : l.style == 3 ? 2 : l.style == 4 ? 6 : 1;
    line_widths[i] = l.width * scale;
    symbol_colors[i] = l.color;
    symbol_scales[i] = 0.9 * l.symbol_scale;
    texts[i] = l.legend.c_str();
    symbols[i] = l.symbol.empty() ? "" : l.symbol.c_str();
  }
  PLFLT lw = 0, lh = 0;
  PLINT position = PL_POSITION_INSIDE;
  PLFLT lx = 0.015, ly = 0.02;
  switch (f.legend) {
    case LegendPlace::TopRight: position |= PL_POSITION_TOP | PL_POSITION_RIGHT; break;
    case LegendPlace::TopLeft: position |= PL_POSITION_TOP | PL_POSITION_LEFT; break;
    case LegendPlace::BottomRight: position |= PL_POSITION_BOTTOM | PL_POSITION_RIGHT; break;
    case LegendPlace::BottomLeft: position |= PL_POSITION_BOTTOM | PL_POSITION_LEFT; break;
    case LegendPlace::Below:
      position = PL_POSITION_OUTSIDE | PL_POSITION_BOTTOM;
      lx = 0;
      ly = (x_label_disp + 1.0) * line_y / (vy1 - vy0);
      break;
    case LegendPlace::Right:
      position = PL_POSITION_OUTSIDE | PL_POSITION_RIGHT;
      lx = 0.6 * ch / ((vx1 - vx0) * page_w);
      ly = 0;
      break;
  }
  const PLFLT legend_plot_width =
      legend_right ? legend_sample_mm / ((vx1 - vx0) * page_w) : static_cast<PLFLT>(kLegendPlotWidth);
  if (f.legend != LegendPlace::Below) {
    ncol = 1;
    nrow = ne;
  }
  pls.width(1.0 * scale);
  pls.legend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX | (ncol > 1 ? PL_LEGEND_ROW_MAJOR : 0), position,
             lx, ly, legend_plot_width, 0, 2, 1, nrow, ncol, ne, opt.data(), 1.0, kLegendText, kLegendSpacing, 0.0,
             text_colors.data(), texts.data(), box_colors.data(), box_patterns.data(), box_scales.data(),
             box_widths.data(), line_colors.data(), line_styles.data(), line_widths.data(), symbol_colors.data(),
             symbol_scales.data(), symbol_numbers.data(), symbols.data());
  draw_color_bar();
  return frame;
}

}  // namespace

void check_plot_drivers(const std::vector<PlotFormat>& formats) {
  std::lock_guard lock(plplot_mutex());
  require_devices(formats);
}

std::string figure_drawing_problem(const Figure& f) {
  // PLplot works in 32-bit device coordinates and prints its own warnings for a window it
  // cannot use: such a figure is refused before PLplot sees it.
  static constexpr double kLargest = 1e15;
  auto axis = [](const char* name, double lo, double hi) -> std::string {
    if (!std::isfinite(lo) || !std::isfinite(hi))
      return fmt::format("the {} axis range {:g} .. {:g} is not finite", name, lo, hi);
    if (!(lo < hi)) return fmt::format("the {} axis range {:g} .. {:g} is empty", name, lo, hi);
    if (std::max(std::abs(lo), std::abs(hi)) > kLargest)
      return fmt::format("the {} axis range {:.3g} .. {:.3g} is beyond what can be drawn (|limit| <= {:g})", name,
                         lo, hi, kLargest);
    if ((hi - lo) <= 1e-12 * std::max(std::abs(lo), std::abs(hi)))
      return fmt::format("the {} axis range {:.17g} .. {:.17g} is too narrow to draw", name, lo, hi);
    return {};
  };
  std::string why = axis("x", f.x_min, f.x_max);
  if (why.empty()) why = axis("y", f.y_min, f.y_max);
  if (why.empty() && !(f.aspect > 0.05 && f.aspect < 20))
    why = fmt::format("its aspect ratio {:g} is outside 0.05 .. 20", f.aspect);
  // A plot of nothing would be a blank page that looks like a result.
  const bool any_point = std::any_of(f.lines.begin(), f.lines.end(), [](const PlotLine& l) {
    for (std::size_t k = 0; k < l.x.size() && k < l.y.size(); ++k)
      if (std::isfinite(l.x[k]) && std::isfinite(l.y[k])) return true;
    return false;
  });
  if (why.empty() && !any_point) why = "it has no finite point to draw";
  return why;
}

PlotFrame render_figure(const Figure& f, PlotFormat format, const fs::path& file, int png_width) {
  std::lock_guard lock(plplot_mutex());
  require_devices({format});
  if (const std::string why = figure_drawing_problem(f); !why.empty())
    throw OutputError(fmt::format("cannot draw the plot {} (\"{}\"): {}", f.name, f.title, why));
  const double ref_width = 900;  // page width of SVG/PDF [pt]
  const auto [pw, ph] = png_size(f, png_width);
  const double width = format == PlotFormat::Png ? pw : ref_width;
  const double height = format == PlotFormat::Png ? ph : std::round(ref_width * f.aspect);
  const double scale = width / ref_width;
  plsexit(plplot_exit_handler);
  plsabort(plplot_abort_handler);
  plplot_aborts().clear();
  struct Reset {
    ~Reset() {
      plsexit(nullptr);
      plsabort(nullptr);
    }
  } reset;
  PlotFrame frame;
  StderrCapture captured;
  {
    plstream pls;
    PLINT error_code = 0;
    char error_message[320] = "";
    pls.sError(&error_code, error_message);  // plabort() then writes here, not to stderr
    pls.sdev(device_of(format));
    pls.sfnam(file.c_str());
    pls.spage(0, 0, static_cast<PLINT>(width), static_cast<PLINT>(height), 0, 0);
    pls.setopt("drvopt", "text_anti_aliasing=1,graphics_anti_aliasing=1");
    set_palette(pls);
    pls.sfont(PL_FCI_SANS, PL_FCI_UPRIGHT, PL_FCI_MEDIUM);
    pls.init();
    frame = draw(pls, f, width, height, scale);
  }  // ~plstream ends the stream and closes the file
  std::string printed = captured.text();
  if (!plplot_aborts().empty() || !printed.empty()) {
    std::string said = plplot_aborts();
    if (!printed.empty()) said += printed;
    else said.resize(said.size() - 2);
    throw OutputError(fmt::format("cannot draw the plot {} (\"{}\") as {}: PLplot: {}", f.name, f.title,
                                  file.filename().string(), said));
  }
  std::error_code ec;
  if (fs::file_size(file, ec) == 0 || ec)
    throw OutputError(fmt::format("cannot write {}: PLplot produced no output with the {} driver", file.string(),
                                  device_of(format)));
  return frame;
}

std::string svg_with_metadata(std::string svg, const Figure& f, const PlotFrame& fr) {
  const std::size_t start = svg.find("<svg");
  const std::size_t end = start == std::string::npos ? start : svg.find('>', start);
  if (end == std::string::npos) throw OutputError("PLplot wrote an SVG without an <svg> element for " + f.name);
  std::string meta = "\n<title>" + xml_escape(f.title) + "</title>\n<metadata id=\"shipman-plot\">\n";
  meta += fmt::format(R"(<plot xmlns="urn:shipman:plot:1" name="{}" group="{}" title="{}" x_label="{}" y_label="{}" )"
                      R"(convention="{}" convention_note="{}" equal_scales="{}" box="{:.3f} {:.3f} {:.3f} {:.3f}" window="{:.17g} {:.17g} {:.17g} {:.17g}">)",
                      xml_escape(f.name), xml_escape(f.group), xml_escape(f.title), xml_escape(f.x_label),
                      xml_escape(f.y_label), plot_convention_name(f.convention), xml_escape(f.convention_note), f.equal_scales ? "true" : "false", fr.left, fr.top, fr.right, fr.bottom,
                      fr.x0, fr.x1, fr.y0, fr.y1);
  meta += "\n";
  for (const PlotLine* l : f.series()) {
    ValueRange xr, yr;
    xr.add(l->x);
    yr.add(l->y);
    meta += fmt::format(R"(<series legend="{}" color="{}" points="{}" line="{}" symbol="{}" )"
                        R"(x_min="{:.17g}" x_max="{:.17g}" y_min="{:.17g}" y_max="{:.17g}"/>)",
                        xml_escape(l->legend), color_hex(l->color), l->x.size(), l->draw_line ? "true" : "false",
                        xml_escape(l->symbol), xr.valid() ? xr.lo : 0.0, xr.valid() ? xr.hi : 0.0,
                        yr.valid() ? yr.lo : 0.0, yr.valid() ? yr.hi : 0.0) +
            "\n";
  }
  meta += "</plot>\n</metadata>";
  svg.insert(end + 1, meta);
  return svg;
}

}  // namespace shipman
