// Every figure of a prediction, and its plot settings (docs/plots.md).

#include "shipman/report/maneuver_figures.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "report/figure_parts.hpp"
#include "shipman/core/units.hpp"
#include "shipman/prediction/results.hpp"

namespace shipman {
using namespace figure_parts;
using units::deg;

PlotSettings plot_settings(const Prediction& p) {
  PlotSettings s;
  s.units = p.ship.display;
  s.subtitle = p.ship.title;
  s.length = p.ship.particulars.length_between_perpendiculars;
  s.beam = p.ship.particulars.beam;
  s.convention = p.options.plot_convention;
  return s;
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
  if (p.crash_stop && p.crash_stop->trajectory.size() >= 2 && p.ship.stopping)
    for (Figure& f : crash_stop_figures(*p.crash_stop, settings,
                                        fmt::format("full astern from {:.1f} kn, rudder {:g}°",
                                                    p.ship.approach_speed / units::kKnot, deg(p.ship.stopping->rudder))))
      figures.push_back(std::move(f));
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

}  // namespace shipman
