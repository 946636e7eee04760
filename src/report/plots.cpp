#include "shipman/report/plots.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <mutex>
#include <plplot/plstream.h>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include "report/markup.hpp"
#include "shipman/core/atomic_file.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/prediction.hpp"

namespace shipman {
namespace fs = std::filesystem;
using units::deg;

const std::vector<PlotColor>& plot_palette() {
  static const std::vector<PlotColor> palette = {
      {255, 255, 255},  // 0 background
      {0, 0, 0},        // 1 foreground
      {210, 210, 210},  // 2 grid
      {0, 114, 178},    // 3 blue
      {213, 94, 0},     // 4 vermillion
      {0, 158, 115},    // 5 bluish green
      {204, 121, 167},  // 6 reddish purple
      {230, 159, 0},    // 7 orange
      {86, 180, 233},   // 8 sky blue
      {120, 94, 60},    // 9 brown (in place of Okabe-Ito's yellow, too pale on white)
      {90, 90, 90},     // 10 reference lines
      {110, 110, 110},  // 11 annotation grey
  };
  return palette;
}

int series_color(std::size_t i) { return kSeriesColor0 + static_cast<int>(i % kSeriesColors); }

std::string color_hex(int palette_index) {
  const auto& pal = plot_palette();
  const PlotColor c = pal.at(static_cast<std::size_t>(palette_index));
  return fmt::format("#{:02x}{:02x}{:02x}", c.r, c.g, c.b);
}

const char* plot_extension(PlotFormat f) {
  switch (f) {
    case PlotFormat::Svg: return "svg";
    case PlotFormat::Png: return "png";
    case PlotFormat::Pdf: return "pdf";
  }
  return "";
}

std::vector<const PlotLine*> Figure::series() const {
  std::vector<const PlotLine*> out;
  for (const PlotLine& l : lines)
    if (l.series) out.push_back(&l);
  return out;
}

std::pair<int, int> png_size(const Figure& figure, int png_width) {
  return {png_width, static_cast<int>(std::lround(png_width * figure.aspect))};
}

namespace {

constexpr int kReference = 10;
constexpr int kGrey = 11;
// Marker glyphs (DejaVu Sans has them all).
constexpr const char* kDot = "●";
constexpr const char* kUp = "▲";
constexpr const char* kOpenDown = "▽";
constexpr const char* kSquare = "■";
constexpr const char* kDiamond = "◆";
constexpr const char* kRing = "○";

/// Display units of lengths.
struct LengthUnit {
  double si;         // metres per display unit
  const char* name;  // "ft" or "m"
};
LengthUnit length_unit(const PlotSettings& s) {
  return s.units.imperial ? LengthUnit{units::kFoot, "ft"} : LengthUnit{1.0, "m"};
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void add(const std::vector<double>& v) {
    for (double x : v) add(x);
  }
  bool valid() const { return lo <= hi; }
  /// Widened by `fraction` of its span each side; never degenerate.
  std::pair<double, double> padded(double fraction) const {
    if (!valid()) return {0, 1};
    double a = lo, b = hi;
    if (b - a < 1e-12 * std::max(1.0, std::abs(a))) {
      const double h = std::max(1.0, std::abs(a) * 0.1);
      a -= h;
      b += h;
    }
    const double pad = (b - a) * fraction;
    return {a - pad, b + pad};
  }
};

bool usable(const Trajectory& t) { return t.size() >= 2; }

/// "35°" or "12.5°".
std::string angle_text(double radians) { return fmt::format("{:g}°", std::round(deg(radians) * 10) / 10); }

/// Samples t0..t1 (both included) at most `max_points` apart on the interpolant.
template <class F>
void sample_densely(const Trajectory& tr, double t0, double t1, F&& f, int max_points = 2000) {
  const double dt = std::max(0.25, (t1 - t0) / max_points);
  for (double t = t0;; t += dt) {
    const double tt = std::min(t, t1);
    f(tt, tr.at(tt));
    if (tt >= t1) break;
  }
}

/// The first time |psi - psi0| reaches `change` [rad], on the Hermite interpolant.
std::optional<double> time_of_heading_change(const Trajectory& tr, double change) {
  const double psi0 = tr.front().x.psi;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    const double a = std::abs(tr[i - 1].x.psi - psi0), b = std::abs(tr[i].x.psi - psi0);
    if (a < change && b >= change) {
      double t0 = tr[i - 1].t, t1 = tr[i].t;
      for (int k = 0; k < 60; ++k) {
        const double tm = 0.5 * (t0 + t1);
        (std::abs(tr.at(tm).psi - psi0) < change ? t0 : t1) = tm;
      }
      return 0.5 * (t0 + t1);
    }
  }
  return std::nullopt;
}

/// The hull outline in body axes (x forward, y starboard): parallel middle body aft of
/// 0.15 L, a parabolic entrance to a pointed bow, a slightly narrowed transom stern.
std::vector<std::pair<double, double>> hull_outline(double L, double B) {
  std::vector<std::pair<double, double>> body;
  const double xs = -0.5 * L, xp = 0.15 * L, xb = 0.5 * L, hb = 0.5 * B;
  body.emplace_back(xs, -0.75 * hb);
  body.emplace_back(xs + 0.06 * L, -hb);
  const int n = 12;
  for (int k = 0; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    body.emplace_back(xp + f * (xb - xp), -hb * (1 - f * f));
  }
  for (int k = n - 1; k >= 0; --k) {
    const double f = static_cast<double>(k) / n;
    body.emplace_back(xp + f * (xb - xp), hb * (1 - f * f));
  }
  body.emplace_back(xs + 0.06 * L, hb);
  body.emplace_back(xs, 0.75 * hb);
  body.emplace_back(xs, -0.75 * hb);
  return body;
}

double auto_outline_interval(double duration) {
  static const double nice[] = {5, 10, 15, 20, 30, 40, 60, 90, 120, 180, 240, 300, 600, 1200, 1800, 3600};
  for (double n : nice)
    if (duration / n <= 11) return n;
  return std::ceil(duration / 11 / 3600) * 3600;
}

std::string subtitle_with(const PlotSettings& s, const std::string& extra) {
  if (s.subtitle.empty()) return extra;
  if (extra.empty()) return s.subtitle;
  return s.subtitle + "  —  " + extra;
}

PlotLine marker(std::string legend, double x, double y, const char* symbol, int color = 1, double scale = 1.0) {
  PlotLine m;
  m.legend = std::move(legend);
  if (std::isfinite(x) && std::isfinite(y)) {
    m.x = {x};
    m.y = {y};
  }
  m.color = color;
  m.draw_line = false;
  m.symbol = symbol;
  m.symbol_scale = scale;
  return m;
}

/// A legend-only entry (no data).
PlotLine legend_key(std::string legend, const char* symbol, int color = 1, double scale = 1.0) {
  PlotLine m = marker(std::move(legend), NAN, NAN, symbol, color, scale);
  return m;
}

}  // namespace

PlotSettings plot_settings(const Prediction& p) {
  PlotSettings s;
  s.units = p.ship.display;
  s.subtitle = p.ship.title;
  s.length = p.ship.particulars.length_between_perpendiculars;
  s.beam = p.ship.particulars.beam;
  return s;
}

// ---------------------------------------------------------------------------------------

Figure turning_circle_figure(const std::vector<TurningSeries>& series, const PlotSettings& settings) {
  if (series.empty()) throw std::invalid_argument("turning_circle_figure: no series");
  if (!(settings.length > 0)) throw std::invalid_argument("turning_circle_figure: PlotSettings::length must be > 0");
  const LengthUnit lu = length_unit(settings);
  const double L = settings.length;
  const double B = settings.beam.value_or(L / 7);
  Figure f;
  f.name = "turning_circle";
  f.group = "turning";
  f.title = "Turning circle: track of the ship's origin";
  f.x_label = fmt::format("transfer y₀ [{}]   (← port | starboard →)", lu.name);
  f.y_label = fmt::format("advance x₀ [{}]   (along the approach course)", lu.name);
  f.equal_scales = true;
  f.legend = LegendPlace::Below;

  double duration = 0;
  for (const auto& s : series)
    if (usable(s.trajectory)) duration = std::max(duration, s.trajectory.back().t - s.trajectory.front().t);
  const double interval = settings.outline_interval > 0 ? settings.outline_interval : auto_outline_interval(duration);
  f.subtitle = subtitle_with(settings, fmt::format("ship outline ({:.0f} × {:.0f} {}) every {:g} s, to scale",
                                                   L / lu.si, B / lu.si, lu.name, interval));
  Range xr, yr;
  const auto hull = hull_outline(L, B);

  // Approach course, ending at the execute point.
  PlotLine approach;
  approach.x = {0, 0};
  approach.y = {-2.0 * L / lu.si, 0};
  approach.color = kReference;
  approach.style = 2;
  approach.width = 1.6;
  approach.legend = "approach course";
  f.lines.push_back(approach);
  yr.add(approach.y);
  xr.add(0);

  std::size_t index = 0;
  bool labelled_port = false, labelled_starboard = false;
  for (const auto& s : series) {
    const int color = series_color(index++);
    if (!usable(s.trajectory)) continue;
    const Trajectory& tr = s.trajectory;
    // Outlines first, so the track is drawn over them. The first one (at the execute)
    // is shared by every series: drawn once.
    const double t0 = tr.front().t, t1 = tr.back().t;
    for (double t = index == 1 ? t0 : t0 + interval; t <= t1 + 1e-9; t += interval) {
      const State x = tr.at(t);
      const double c = std::cos(x.psi), sn = std::sin(x.psi);
      PlotLine o;
      o.color = color;
      o.width = 1.2;
      o.fill = 0;
      for (const auto& [bx, by] : hull) {
        const double X = x.x0 + bx * c - by * sn, Y = x.y0 + bx * sn + by * c;
        o.x.push_back(Y / lu.si);
        o.y.push_back(X / lu.si);
      }
      xr.add(o.x);
      yr.add(o.y);
      f.lines.push_back(std::move(o));
    }
    PlotLine track;
    track.legend = s.name;
    track.series = true;
    track.color = color;
    track.width = 2.5;
    sample_densely(tr, t0, t1, [&](double, const State& x) {
      track.x.push_back(x.y0 / lu.si);
      track.y.push_back(x.x0 / lu.si);
    });
    xr.add(track.x);
    yr.add(track.y);
    f.lines.push_back(std::move(track));

    // Advance and transfer at 90 deg, tactical diameter at 180 deg: dimension lines and
    // labels for the first series turning to each side (overlays would pile them up).
    const auto t90 = time_of_heading_change(tr, units::kPi / 2);
    const auto t180 = time_of_heading_change(tr, units::kPi);
    const State x_start = tr.front().x;
    const bool port = tr.back().x.psi < x_start.psi;
    bool& labelled = port ? labelled_port : labelled_starboard;
    const bool label = !labelled;
    labelled = true;
    auto dimension = [&](std::vector<double> xs, std::vector<double> ys) {
      PlotLine d;
      d.x = std::move(xs);
      d.y = std::move(ys);
      d.color = color;
      d.style = 2;
      d.width = 1.3;
      f.lines.push_back(std::move(d));
    };
    if (t90) {
      const State x = tr.at(*t90);
      const double adv = (x.x0 - x_start.x0) / lu.si, trn = (x.y0 - x_start.y0) / lu.si;
      f.lines.push_back(marker("", trn, adv, kUp));
      if (label) {
        const double ad = s.parameters && s.parameters->advance_90 ? *s.parameters->advance_90 / lu.si : adv;
        const double tf = s.parameters && s.parameters->transfer_90 ? *s.parameters->transfer_90 / lu.si : trn;
        dimension({0, trn}, {adv, adv});
        dimension({trn, trn}, {0, adv});
        PlotText tt{0.45 * trn, adv, fmt::format("transfer {:.0f} {}", std::abs(tf), lu.name), 0.5, color, 0.8};
        tt.dy = 1.0;  // above: the track stays below the 90 deg line there
        f.texts.push_back(tt);
        PlotText ta{trn, 0.7 * adv, fmt::format("advance {:.0f} {}", ad, lu.name), 0.5, color, 0.8};
        ta.vertical = true;
        ta.dx = trn < 0 ? 1.1 : -1.1;  // toward the approach course
        f.texts.push_back(ta);
      }
    }
    if (t180) {
      const State x = tr.at(*t180);
      const double a = (x.x0 - x_start.x0) / lu.si, d = (x.y0 - x_start.y0) / lu.si;
      f.lines.push_back(marker("", d, a, kSquare));
      if (label) {
        dimension({0, d}, {a, a});
        const double td =
            s.parameters && s.parameters->tactical_diameter ? *s.parameters->tactical_diameter / lu.si : std::abs(d);
        PlotText t{0.72 * d, a, fmt::format("tactical diameter {:.0f} {}", td, lu.name), 0.5, color, 0.8};
        t.dy = 1.0;
        f.texts.push_back(t);
      }
    }
  }
  f.lines.push_back(marker("execute (t = 0)", 0, 0, kDot));
  f.lines.push_back(legend_key("90° heading change", kUp));
  f.lines.push_back(legend_key("180° heading change", kSquare));

  auto [x0, x1] = xr.padded(0.04);
  auto [y0, y1] = yr.padded(0.04);
  f.x_min = x0;
  f.x_max = x1;
  f.y_min = y0;
  f.y_max = y1;
  // Page shape close to the data's, so equal scales waste little room.
  f.aspect = std::clamp((y1 - y0) / (x1 - x0) * 0.95 + 0.14, 0.62, 1.25);
  return f;
}

Figure zigzag_figure(const std::vector<ZigzagSeries>& series, const PlotSettings& settings) {
  if (series.empty()) throw std::invalid_argument("zigzag_figure: no series");
  Figure f;
  f.name = "zigzag";
  f.group = "zigzag";
  f.title = "Zig-zag: heading ψ and rudder angle δ";
  f.subtitle = subtitle_with(settings, "heading + to starboard, rudder + to port");
  f.x_label = "time after the first rudder order t [s]";
  f.y_label = "heading ψ (solid), rudder angle δ (dashed) [deg]";
  f.legend = LegendPlace::Below;
  Range xr, yr;
  std::vector<double> refs;
  bool any_overshoot = false, any_execute = false;
  std::size_t index = 0;
  const bool single = series.size() == 1;
  for (const auto& s : series) {
    const std::size_t i = index++;
    if (!usable(s.trajectory)) continue;
    PlotLine psi, rud;
    psi.legend = single ? "heading ψ" : s.name + ": heading ψ";
    rud.legend = single ? "rudder angle δ" : s.name + ": rudder δ";
    psi.series = rud.series = true;
    // One run: heading and rudder in two colours; several: one colour per run.
    psi.color = single ? series_color(0) : series_color(i);
    rud.color = single ? series_color(1) : series_color(i);
    psi.width = 2.6;
    rud.width = 1.8;
    rud.style = 2;
    const Trajectory& tr = s.trajectory;
    sample_densely(tr, tr.front().t, tr.back().t, [&](double t, const State& x) {
      psi.x.push_back(t);
      psi.y.push_back(deg(x.psi));
    });
    // The rudder moves linearly between samples: draw it at the samples themselves.
    for (const Sample& smp : tr.samples()) {
      rud.x.push_back(smp.t);
      rud.y.push_back(deg(smp.rudder));
    }
    xr.add(psi.x);
    yr.add(psi.y);
    yr.add(rud.y);
    f.lines.push_back(std::move(psi));
    f.lines.push_back(std::move(rud));
    if (s.heading > 0) {
      refs.push_back(deg(s.heading));
      refs.push_back(-deg(s.heading));
    }
    PlotLine ex = marker("", NAN, NAN, kRing, series_color(single ? 0 : i), 1.2);
    for (double t : s.execute_times) {
      if (t < tr.front().t || t > tr.back().t) continue;
      ex.x.push_back(t);
      ex.y.push_back(deg(tr.at(t).psi));
    }
    if (!ex.x.empty()) {
      any_execute = true;
      f.lines.push_back(std::move(ex));
    }
    if (s.measures) {
      PlotLine m = marker("", NAN, NAN, kDiamond, series_color(single ? 0 : i), 1.1);
      m.series = true;
      m.legend = single ? "" : s.name + ": overshoots";
      const auto& ms = *s.measures;
      for (std::size_t k = 0; k < ms.overshoots.size() && k < ms.overshoot_times.size(); ++k) {
        const double t = ms.overshoot_times[k];
        const double h = deg(tr.at(t).psi);
        m.x.push_back(t);
        m.y.push_back(h);
        PlotText label{t, h, fmt::format("{:.1f}°", deg(ms.overshoots[k])), 0.5, m.color, 0.8};
        label.dy = h >= 0 ? 1.2 : -1.5;
        f.texts.push_back(label);
      }
      if (!m.x.empty()) {
        any_overshoot = true;
        f.lines.push_back(std::move(m));
      }
    }
  }
  if (any_execute) f.lines.push_back(legend_key("rudder order (execute)", kRing, 1, 1.2));
  if (any_overshoot) f.lines.push_back(legend_key("overshoot beyond ±ψc (labelled)", kDiamond, 1, 1.1));
  std::sort(refs.begin(), refs.end());
  refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
  f.y_grid = refs;
  f.y_grid.push_back(0);
  for (double r : refs) yr.add(r);
  auto [x0, x1] = xr.padded(0.0);
  const double ymax = std::max(std::abs(yr.lo), std::abs(yr.hi)) * 1.25;
  f.x_min = x0;
  f.x_max = x1;
  f.y_min = -ymax;
  f.y_max = ymax;
  f.aspect = 0.58;
  return f;
}

Figure spiral_figure(const std::vector<SpiralSeries>& series, const PlotSettings& settings, SpiralQuantity quantity,
                     const std::vector<ReverseSpiralSeries>& reverse) {
  if (series.empty() && reverse.empty()) throw std::invalid_argument("spiral_figure: no series");
  const bool lr = quantity == SpiralQuantity::LengthOverRadius;
  if (lr && !(settings.length > 0)) throw std::invalid_argument("spiral_figure: PlotSettings::length must be > 0 for L/R");
  Figure f;
  f.name = lr ? "spiral_l_over_r" : "spiral";
  f.group = "spiral";
  f.title = lr ? "Spiral: non-dimensional rate of turn L/R against rudder angle"
               : "Spiral: steady yaw rate against rudder angle";
  f.subtitle = subtitle_with(settings, "rudder + to port, turn + to starboard");
  f.x_label = "rudder angle δ [deg]   (← starboard | port →)";
  f.y_label = lr ? "L/R = L·r/U [–]   (starboard turn +)" : "steady yaw rate r [deg/s]   (starboard turn +)";
  // One ship's legend fits in the empty upper-right quadrant; an overlay's long legend
  // would cover the loops of the unstable forms near the origin: below the chart.
  f.legend = series.size() == 1 ? LegendPlace::TopRight : LegendPlace::Below;
  f.x_grid = {0};
  f.y_grid = {0};
  Range xr, yr;
  const bool single = series.size() == 1;
  PlotLine unsteady = marker("", NAN, NAN, kRing, 1, 2.0);
  std::size_t index = 0;
  for (const auto& s : series) {
    const std::size_t i = index++;
    if (s.points.empty()) continue;
    auto value = [&](const SpiralPoint& p) {
      if (!lr) return deg(p.steady_yaw_rate);
      return p.speed > 0 ? settings.length * p.steady_yaw_rate / p.speed : 0.0;
    };
    // Split into sweeps where the stepping direction changes; the turning point belongs
    // to both so the curve stays connected in the order executed.
    std::vector<std::vector<std::size_t>> sweeps{{0}};
    std::vector<int> directions{0};
    for (std::size_t k = 1; k < s.points.size(); ++k) {
      const double d = s.points[k].rudder - s.points[k - 1].rudder;
      const int dir = d < 0 ? -1 : d > 0 ? 1 : directions.back();
      if (directions.back() != 0 && dir != directions.back()) {
        sweeps.push_back({k - 1});
        directions.push_back(dir);
      }
      directions.back() = dir;
      sweeps.back().push_back(k);
    }
    for (std::size_t w = 0; w < sweeps.size(); ++w) {
      const bool down = directions[w] <= 0;
      PlotLine line;
      line.series = true;
      line.color = single ? series_color(down ? 0 : 1) : series_color(i);
      // Large open down-triangles under small filled up-triangles: where the sweeps
      // coincide (a stable ship) both stay visible.
      line.style = down ? 1 : 2;
      line.width = down ? 2.4 : 1.6;
      line.symbol = down ? kOpenDown : kUp;
      line.symbol_scale = down ? 1.5 : 0.75;
      line.symbol_dy = down ? -0.2 : 0.03;  // the glyphs' centroids on the point
      const std::string dir_name = down ? "rudder stepped down (from port)" : "rudder stepped up (from starboard)";
      const bool first_of_kind =
          std::find(directions.begin(), directions.begin() + static_cast<long>(w), directions[w]) ==
          directions.begin() + static_cast<long>(w);
      if (first_of_kind) line.legend = single ? dir_name : s.name + ": " + dir_name;
      for (std::size_t k : sweeps[w]) {
        line.x.push_back(deg(s.points[k].rudder));
        line.y.push_back(value(s.points[k]));
      }
      xr.add(line.x);
      yr.add(line.y);
      f.lines.push_back(std::move(line));
    }
    for (const auto& p : s.points)
      if (!p.steady) {
        unsteady.x.push_back(deg(p.rudder));
        unsteady.y.push_back(value(p));
      }
  }
  std::size_t rindex = 0;
  for (const auto& s : reverse) {
    const std::size_t i = rindex++;
    if (s.points.empty()) continue;
    PlotLine line;
    line.series = true;
    line.color = series_color((single || series.empty() ? 2 : series.size()) + i);
    line.style = 3;
    line.width = 1.6;
    line.symbol = kDiamond;
    line.symbol_scale = 1.0;
    line.legend = s.name;
    for (const ReversePoint& p : s.points) {
      const double y = !lr ? deg(p.mean_yaw_rate) : p.speed > 0 ? settings.length * p.mean_yaw_rate / p.speed : 0.0;
      line.x.push_back(deg(p.mean_rudder));
      line.y.push_back(y);
      if (!p.steady || p.rudder_limited) {
        unsteady.x.push_back(line.x.back());
        unsteady.y.push_back(y);
      }
    }
    xr.add(line.x);
    yr.add(line.y);
    f.lines.push_back(std::move(line));
  }
  if (!unsteady.x.empty()) {
    unsteady.legend = "not steady at the end of the step";
    f.lines.push_back(std::move(unsteady));
  }
  auto [x0, x1] = xr.padded(0.05);
  auto [y0, y1] = yr.padded(0.08);
  f.x_min = x0;
  f.x_max = x1;
  f.y_min = y0;
  f.y_max = y1;
  // A legend below takes page height: give it its own, so the chart keeps its shape.
  std::size_t legend_lines = 0;
  for (const PlotLine& l : f.lines) legend_lines += !l.legend.empty();
  f.aspect = f.legend == LegendPlace::Below ? 0.68 + 0.035 * static_cast<double>(legend_lines) : 0.68;
  return f;
}

Figure pull_out_figure(const std::vector<PullOutSeries>& series, const PlotSettings& settings) {
  if (series.empty()) throw std::invalid_argument("pull_out_figure: no series");
  Figure f;
  f.name = "pull_out";
  f.group = "pull_out";
  f.title = "Pull-out: yaw rate after the rudder returns to its initial angle";
  f.subtitle = subtitle_with(settings, "turn + to starboard; a stable ship settles to the same rate from both sides");
  f.x_label = "time after the rudder was returned t − t_release [s]";
  f.y_label = "yaw rate r [deg/s]   (starboard turn +)";
  f.legend = LegendPlace::TopRight;
  f.x_grid = {0};
  f.y_grid = {0};
  Range xr, yr;
  std::size_t index = 0;
  for (const auto& s : series) {
    const int color = series_color(index++);
    if (!usable(s.trajectory)) continue;
    const Trajectory& tr = s.trajectory;
    const double t0 = std::max(tr.front().t, s.t_release - 120), t1 = tr.back().t;
    PlotLine l;
    l.legend = s.name;
    l.series = true;
    l.color = color;
    l.width = 2.5;
    l.style = 1 + static_cast<int>((index - 1) / kSeriesColors) % 4;
    sample_densely(tr, t0, t1, [&](double t, const State& x) {
      l.x.push_back(t - s.t_release);
      l.y.push_back(deg(x.r));
    });
    xr.add(l.x);
    yr.add(l.y);
    const double r_end = l.y.back(), t_end = l.x.back();
    PlotText residual{t_end, r_end, fmt::format("residual {:.4f} deg/s", r_end), 1.0, color, 0.8};
    // Starboard turns (r > 0 before release) above their curve, port below.
    const double r_release = deg(tr.at(s.t_release).r);
    residual.dx = -0.6;
    residual.dy = r_release >= 0 ? 1.5 : -1.5;
    f.texts.push_back(residual);
    f.lines.push_back(std::move(l));
  }
  auto [x0, x1] = xr.padded(0.0);
  auto [y0, y1] = yr.padded(0.08);
  const double ymax = std::max(std::abs(y0), std::abs(y1));
  f.x_min = x0;
  f.x_max = x1;
  f.y_min = -ymax * 1.1;
  f.y_max = ymax * 1.3;  // room for the legend
  PlotText released{0, f.y_max, "rudder returned", 0, kGrey, 0.8};
  released.dx = 0.5;
  released.dy = -1.4;
  f.texts.push_back(released);
  f.aspect = 0.58;
  return f;
}

Figure speed_figure(const std::vector<TimeSeries>& series, const PlotSettings& settings, const std::string& what) {
  if (series.empty()) throw std::invalid_argument("speed_figure: no series");
  Figure f;
  f.name = "speed";
  f.group = "speed";
  f.title = "Speed loss: " + what;
  f.subtitle = settings.subtitle;
  f.x_label = "time after the first rudder order t [s]";
  f.y_label = "total speed U [kn]";
  f.legend = LegendPlace::TopRight;
  Range xr, yr;
  std::size_t index = 0;
  for (const auto& s : series) {
    const int color = series_color(index++);
    if (!usable(s.trajectory)) continue;
    PlotLine l;
    l.legend = s.name;
    l.series = true;
    l.color = color;
    l.width = 2.5;
    l.style = 1 + static_cast<int>((index - 1) / kSeriesColors) % 4;
    const Trajectory& tr = s.trajectory;
    sample_densely(tr, tr.front().t, tr.back().t, [&](double t, const State& x) {
      l.x.push_back(t);
      l.y.push_back(x.speed() / units::kKnot);
    });
    xr.add(l.x);
    yr.add(l.y);
    f.lines.push_back(std::move(l));
  }
  auto [x0, x1] = xr.padded(0.0);
  auto [y0, y1] = yr.padded(0.06);
  f.x_min = x0;
  f.x_max = x1;
  f.y_min = y0;
  // Room for the legend above the curves: one text line per entry.
  f.y_max = y1 + (y1 - y0) * (0.12 + 0.07 * static_cast<double>(std::min<std::size_t>(series.size(), 8)));
  f.aspect = 0.56;
  return f;
}

// ---------------------------------------------------------------------------------------

namespace {

std::string rudder_name(double command) {
  if (command == 0) return "0° rudder";
  return fmt::format("{} {} rudder", angle_text(std::abs(command)), command > 0 ? "port" : "starboard");
}

/// "35", "12p5": an angle in a file name.
std::string name_angle(double radians) {
  const double d = std::round(std::abs(deg(radians)) * 10) / 10;
  std::string s = fmt::format("{:g}", d);
  std::replace(s.begin(), s.end(), '.', 'p');
  return s;
}

}  // namespace

std::vector<Figure> prediction_figures(const Prediction& p) {
  const PlotSettings settings = plot_settings(p);
  std::vector<Figure> figures;
  // Turning circles, grouped by rudder magnitude; the opposite turn from the
  // turning-parameter runs joins when it was run.
  std::vector<TimeSeries> turning_speed;
  std::vector<double> magnitudes;
  for (const auto& tc : p.turning_circles) {
    const double a = std::abs(tc.run.command);
    if (std::none_of(magnitudes.begin(), magnitudes.end(), [&](double m) { return std::abs(m - a) < 1e-9; }))
      magnitudes.push_back(a);
  }
  for (double a : magnitudes) {
    std::vector<const TurningResult*> runs;
    auto take = [&](const std::vector<TurningResult>& from) {
      for (const auto& t : from) {
        if (std::abs(std::abs(t.run.command) - a) > 1e-9) continue;
        if (std::any_of(runs.begin(), runs.end(),
                        [&](const TurningResult* r) { return std::abs(r->run.command - t.run.command) < 1e-9; }))
          continue;
        runs.push_back(&t);
      }
    };
    take(p.turning_circles);
    take(p.turning_parameters);
    std::sort(runs.begin(), runs.end(), [](auto* x, auto* y) { return x->run.command > y->run.command; });
    std::vector<TurningSeries> series;
    for (const auto* r : runs) {
      if (!usable(r->run.trajectory)) continue;
      series.push_back(
          {rudder_name(r->run.command) + (r->run.result.ok() ? "" : " (FAILED)"), r->run.trajectory, r->parameters});
      turning_speed.push_back({series.back().name, r->run.trajectory});
    }
    if (series.empty()) continue;
    Figure f = turning_circle_figure(series, settings);
    f.name = "turning_circle_" + name_angle(a);
    f.title = fmt::format("Turning circle, {} rudder: track of the ship's origin", angle_text(a));
    figures.push_back(std::move(f));
  }
  if (!turning_speed.empty()) {
    Figure f = speed_figure(turning_speed, settings, "turning circles");
    f.name = "speed_turning";
    f.group = "turning";
    figures.push_back(std::move(f));
  }
  std::vector<TimeSeries> zigzag_speed;
  for (const auto& z : p.zigzags) {
    if (!usable(z.run.trajectory)) continue;
    const std::string side = z.run.spec.first_side < 0 ? "starboard" : "port";
    const std::string what = fmt::format("{}/{}, first rudder to {}", angle_text(z.run.spec.rudder),
                                         angle_text(z.run.spec.heading), side);
    ZigzagSeries s{what, z.run.trajectory, z.run.spec.heading, z.run.execute_times, z.measures};
    Figure f = zigzag_figure({s}, settings);
    f.name = "zigzag_" + name_angle(z.run.spec.rudder) + "_" + name_angle(z.run.spec.heading) + "_" + side;
    f.title = "Zig-zag " + what + (z.run.result.ok() ? "" : " (FAILED)");
    figures.push_back(std::move(f));
    zigzag_speed.push_back({what, z.run.trajectory});
  }
  if (!zigzag_speed.empty()) {
    Figure f = speed_figure(zigzag_speed, settings, "zig-zags");
    f.name = "speed_zigzag";
    f.group = "zigzag";
    figures.push_back(std::move(f));
  }
  std::vector<SpiralSeries> spiral;
  if (p.spiral && !p.spiral->points.empty()) spiral.push_back({"spiral", p.spiral->points});
  std::vector<ReverseSpiralSeries> reverse;
  if (p.reverse_spiral && !p.reverse_spiral->points.empty())
    reverse.push_back({"reverse spiral (autopilot holds r)", p.reverse_spiral->points});
  if (!spiral.empty() || !reverse.empty()) {
    figures.push_back(spiral_figure(spiral, settings, SpiralQuantity::YawRate, reverse));
    figures.push_back(spiral_figure(spiral, settings, SpiralQuantity::LengthOverRadius, reverse));
  }
  std::vector<PullOutSeries> pull;
  for (const auto& r : p.pull_outs)
    if (usable(r.run.trajectory))
      pull.push_back({"from " + rudder_name(r.run.rudder) + (r.run.result.ok() ? "" : " (FAILED)"), r.run.trajectory,
                      r.run.t_release});
  if (!pull.empty()) figures.push_back(pull_out_figure(pull, settings));
  // Unique names (a zig-zag run twice): _2, _3, ... as the CSV files.
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const std::string base = figures[i].name;
    for (int k = 2; std::any_of(figures.begin(), figures.begin() + static_cast<long>(i),
                                [&](const Figure& g) { return g.name == figures[i].name; });
         ++k)
      figures[i].name = fmt::format("{}_{}", base, k);
  }
  return figures;
}

// ---------------------------------------------------------------------------------------
// Rendering with PLplot.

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

/// Where the axes box is on the page and the world window it shows.
struct Frame {
  double left = 0, top = 0, right = 0, bottom = 0;  ///< page units (SVG: pt), origin top left
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;            ///< world coordinates (equal scales applied)
};

/// Draws `f` on an initialised stream whose page is `width` x `height` device units
/// (72 per inch); `scale` multiplies text, symbols, line widths and dashes (1 for a
/// 900-unit-wide page).
Frame draw(plstream& pls, const Figure& f, double width, double height, double scale) {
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
  double vy0 = (x_label_disp + 1.3 + legend_h + (legend_h > 0 ? 0.6 : 0)) * line_y;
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
  const Frame frame{vx0 * width, (1 - vy1) * height, vx1 * width, (1 - vy0) * height, x0, x1, y0, y1};
  // World units per mm on the page, for text offsets.
  const double wx_per_mm = (x1 - x0) / ((vx1 - vx0) * page_w), wy_per_mm = (y1 - y0) / ((vy1 - vy0) * page_h);

  // Grid and reference lines under the data.
  pls.col0(2);
  pls.width(0.6 * scale);
  set_style(pls, 1, scale);
  pls.box("g", 0, 0, "g", 0, 0);
  pls.col0(kReference);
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
  pls.schr(ch, 1.0);

  // Legend.
  if (entries.empty()) return frame;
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
  }
  if (f.legend != LegendPlace::Below) {
    ncol = 1;
    nrow = ne;
  }
  pls.width(1.0 * scale);
  pls.legend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX | (ncol > 1 ? PL_LEGEND_ROW_MAJOR : 0), position,
             lx, ly, kLegendPlotWidth, 0, 2, 1, nrow, ncol, ne, opt.data(), 1.0, kLegendText, kLegendSpacing, 0.0,
             text_colors.data(), texts.data(), box_colors.data(), box_patterns.data(), box_scales.data(),
             box_widths.data(), line_colors.data(), line_styles.data(), line_widths.data(), symbol_colors.data(),
             symbol_scales.data(), symbol_numbers.data(), symbols.data());
  return frame;
}

/// Creates an empty temporary file next to `target` (proving the directory writable).
fs::path make_temp_next_to(const fs::path& target) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw OutputError("cannot write " + target.string() + ": " + std::strerror(errno));
  ::fchmod(fd, 0644);
  ::close(fd);
  return tmpl;
}

/// Renders one figure to `file` (which must exist and be writable).
Frame render_to(const Figure& f, PlotFormat format, const fs::path& file, int png_width) {
  std::lock_guard lock(plplot_mutex());
  require_devices({format});
  const double ref_width = 900;  // page width of SVG/PDF [pt]
  const auto [pw, ph] = png_size(f, png_width);
  const double width = format == PlotFormat::Png ? pw : ref_width;
  const double height = format == PlotFormat::Png ? ph : std::round(ref_width * f.aspect);
  const double scale = width / ref_width;
  plsexit(plplot_exit_handler);
  Frame frame;
  {
    plstream pls;
    pls.sdev(device_of(format));
    pls.sfnam(file.c_str());
    pls.spage(0, 0, static_cast<PLINT>(width), static_cast<PLINT>(height), 0, 0);
    pls.setopt("drvopt", "text_anti_aliasing=1,graphics_anti_aliasing=1");
    set_palette(pls);
    pls.sfont(PL_FCI_SANS, PL_FCI_UPRIGHT, PL_FCI_MEDIUM);
    pls.init();
    frame = draw(pls, f, width, height, scale);
  }  // ~plstream ends the stream and closes the file
  plsexit(nullptr);
  std::error_code ec;
  if (fs::file_size(file, ec) == 0 || ec)
    throw OutputError(fmt::format("cannot write {}: PLplot produced no output with the {} driver", file.string(),
                                  device_of(format)));
  return frame;
}


/// Adds a <title> and the series metadata (docs/plots.md) after the <svg> start tag.
std::string with_metadata(std::string svg, const Figure& f, const Frame& fr) {
  const std::size_t start = svg.find("<svg");
  const std::size_t end = start == std::string::npos ? start : svg.find('>', start);
  if (end == std::string::npos) throw OutputError("PLplot wrote an SVG without an <svg> element for " + f.name);
  std::string meta = "\n<title>" + xml_escape(f.title) + "</title>\n<metadata id=\"shipman-plot\">\n";
  meta += fmt::format(R"(<plot xmlns="urn:shipman:plot:1" name="{}" group="{}" title="{}" x_label="{}" y_label="{}" )"
                      R"(equal_scales="{}" box="{:.3f} {:.3f} {:.3f} {:.3f}" window="{:.17g} {:.17g} {:.17g} {:.17g}">)",
                      xml_escape(f.name), xml_escape(f.group), xml_escape(f.title), xml_escape(f.x_label),
                      xml_escape(f.y_label), f.equal_scales ? "true" : "false", fr.left, fr.top, fr.right, fr.bottom,
                      fr.x0, fr.x1, fr.y0, fr.y1);
  meta += "\n";
  for (const PlotLine* l : f.series()) {
    Range xr, yr;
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

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in && !in.eof()) throw OutputError("cannot read back " + file.string());
  return s.str();
}

}  // namespace

void check_plot_drivers(const std::vector<PlotFormat>& formats) {
  std::lock_guard lock(plplot_mutex());
  require_devices(formats);
}

void write_figure(const Figure& figure, const fs::path& dir, const std::vector<PlotFormat>& formats,
                  std::vector<fs::path>& written, int png_width) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw OutputError(fmt::format("cannot write the plots: {} is not a directory", dir.string()));
  check_plot_drivers(formats);
  for (PlotFormat format : formats) {
    const fs::path target = dir / (figure.name + "." + plot_extension(format));
    const fs::path tmp = make_temp_next_to(target);
    try {
      const Frame frame = render_to(figure, format, tmp, png_width);
      if (format == PlotFormat::Svg) {
        // The SVG is completed in memory and written atomically in one piece.
        const std::string svg = with_metadata(read_file(tmp), figure, frame);
        fs::remove(tmp, ec);
        write_file_atomically(target, svg);
      } else {
        fs::rename(tmp, target);  // not forced to disk: as for every output (core/atomic_file.hpp)
      }
    } catch (const fs::filesystem_error& e) {
      fs::remove(tmp, ec);
      throw OutputError(fmt::format("cannot write {}: {}", target.string(), e.code().message()));
    } catch (...) {
      fs::remove(tmp, ec);
      throw;
    }
    written.push_back(target);
  }
}

std::string figure_svg(const Figure& figure) {
  std::error_code ec;
  const fs::path dir = fs::temp_directory_path(ec);
  if (ec) throw OutputError("cannot draw the plots: no temporary directory: " + ec.message());
  const fs::path tmp = make_temp_next_to(dir / ("shipman-" + figure.name + ".svg"));
  try {
    const Frame frame = render_to(figure, PlotFormat::Svg, tmp, 0);
    std::string svg = with_metadata(read_file(tmp), figure, frame);
    fs::remove(tmp, ec);
    return svg;
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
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
