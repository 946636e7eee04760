#include "shipman/report/output_set.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/crash_stop_history.hpp"
#include "shipman/io/history_csv.hpp"
#include "shipman/io/results_json.hpp"
#include "shipman/report/text_report.hpp"

namespace shipman {
namespace fs = std::filesystem;

namespace {

std::string angle_tag(double radians) { return fmt::format("{:+.1f}", units::deg(radians)); }

/// `degrees` as a file-name part: up to six decimals, no trailing zeros ("20", "7.5").
double name_degrees(double radians) { return std::round(units::deg(radians) * 1e6) / 1e6; }

}  // namespace

std::vector<NamedOutput> prediction_text_outputs(const Prediction& p) {
  std::vector<NamedOutput> files;
  auto add = [&](std::string name, PiecewiseContent content) {
    const auto stem = fs::path(name).stem().string(), ext = fs::path(name).extension().string();
    for (int k = 2; std::any_of(files.begin(), files.end(), [&](const NamedOutput& f) { return f.name == name; }); ++k)
      name = fmt::format("{}_{}{}", stem, k, ext);
    files.push_back({std::move(name), std::move(content)});
  };
  auto whole = [](std::function<std::string()> render) {
    return PiecewiseContent{1, [render](std::size_t, std::string& text) { text += render(); }};
  };
  // Histories as docs/results.md section 5 says: every sample, or at the interval asked for.
  const HistorySampling sampling = history_sampling(p.options.history.interval, p.options.integrator);
  const auto table = [&](const Trajectory& tr) { return history_csv_pieces(HistoryTable{history_rows(tr, sampling)}); };
  add("report.txt", whole([&p] { return text_report(p); }));
  add("results.json", whole([&p] { return results_json(p).dump(1) + "\n"; }));
  for (const auto& t : p.turning_circles)
    add(fmt::format("turning_{}.csv", angle_tag(t.run.command)), table(t.run.trajectory));
  for (const auto& z : p.zigzags)
    add(fmt::format("zigzag_{:g}_{:g}_{}.csv", name_degrees(z.run.spec.rudder), name_degrees(z.run.spec.heading),
                    z.run.spec.first_side < 0 ? "starboard" : "port"),
        table(z.run.trajectory));
  if (p.spiral)
    add("spiral.csv", history_csv_pieces(spiral_history(
                          p.spiral->run, p.spec.spiral.value_or(SpiralSpec{}).steady_window, sampling)));
  for (const auto& r : p.pull_outs)
    add(fmt::format("pull_out_{}.csv", angle_tag(r.run.rudder)), history_csv_pieces(pull_out_history(r.run, sampling)));
  if (p.reverse_spiral)
    add("reverse_spiral.csv",
        history_csv_pieces(reverse_spiral_history(
            *p.reverse_spiral, history_sampling(p.options.history.reverse_spiral_interval, p.options.integrator))));
  if (p.crash_stop) {
    const CrashStopRun* run = &*p.crash_stop;
    const double interval = p.options.history.interval;
    add("crash_stop.csv", whole([run, interval] { return crash_stop_csv(crash_stop_rows(*run, interval)); }));
  }
  return files;
}

std::vector<fs::path> write_text_outputs(const Prediction& p, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(fmt::format("cannot create output directory {}: {}", dir.string(), ec.message()));
  std::vector<std::pair<fs::path, PiecewiseContent>> files;
  std::vector<fs::path> paths;
  for (auto& f : prediction_text_outputs(p)) {
    paths.push_back(dir / f.name);
    files.emplace_back(dir / f.name, std::move(f.content));
  }
  OutputFiles outputs;
  outputs.add(files);  // the long part, interruptible: an interrupt leaves only hidden temporaries
  const DeferredSignals defer;  // the renames only: milliseconds
  outputs.commit();
  return paths;
}

}  // namespace shipman
