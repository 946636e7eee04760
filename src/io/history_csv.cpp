#include "shipman/io/history_csv.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/compile.h>
#include <fmt/format.h>
#include <memory>

#include "shipman/core/units.hpp"

namespace shipman {
namespace {

constexpr std::size_t kPieceRows = 1024;

HistoryRow row_of(const Sample& s) { return {s.t, s.x, s.rudder, 0, {}}; }

void append_rows(const HistoryTable& table, std::size_t begin, std::size_t end, std::string& text) {
  fmt::memory_buffer row;
  auto out = std::back_inserter(row);
  if (begin == 0) {
    fmt::format_to(out, FMT_COMPILE("{}"),
                   "t [s],rudder [deg],advance [m],transfer [m],speed [m/s],heading [deg],yaw rate [deg/s],"
                   "drift [deg],u [m/s],v [m/s]");
    if (table.step_column) fmt::format_to(out, FMT_COMPILE("{}"), ",step");
    if (table.phase_column) fmt::format_to(out, FMT_COMPILE("{}"), ",phase");
    row.push_back('\n');
  }
  for (std::size_t i = begin; i < end; ++i) {
    const HistoryRow& s = table.rows[i];
    fmt::format_to(out, FMT_COMPILE("{},{},{},{},{},{},{},{},{},{}"), s.t, units::deg(s.rudder), s.x.x0, s.x.y0,
                   s.x.speed(), units::deg(s.x.psi), units::deg(s.x.r), units::deg(s.x.drift()), s.x.u, s.x.v);
    if (table.step_column) fmt::format_to(out, FMT_COMPILE(",{}"), s.step);
    if (table.phase_column) fmt::format_to(out, FMT_COMPILE(",{}"), s.phase);
    row.push_back('\n');
    if (row.size() > 16384) {
      text.append(row.data(), row.size());
      row.clear();
    }
  }
  text.append(row.data(), row.size());
}

HistoryTable plain(const Trajectory& trajectory) {
  HistoryTable table;
  table.rows.reserve(trajectory.size());
  for (const Sample& s : trajectory.samples()) table.rows.push_back(row_of(s));
  return table;
}

}  // namespace

HistorySampling history_sampling(double interval, const IntegratorOptions& integrator) {
  HistorySampling s{interval, {}};
  if (integrator.kind == IntegratorKind::Classic) s.classic_step = integrator.classic_step;
  return s;
}

double classic_interval(double interval, double step) {
  return std::max(1.0, std::round(interval / step)) * step;
}

std::vector<HistoryRow> history_rows(const Trajectory& trajectory, const HistorySampling& sampling) {
  std::vector<HistoryRow> rows;
  if (trajectory.empty()) return rows;
  const double t0 = trajectory.front().t, t1 = trajectory.back().t;
  if (!(sampling.interval > 0)) {
    rows.reserve(trajectory.size());
    for (const Sample& s : trajectory.samples()) rows.push_back(row_of(s));
    return rows;
  }
  if (sampling.classic_step) {
    // The classic integrator's samples are its steps: keep every k-th step as it is.
    const double dt = *sampling.classic_step, every = classic_interval(sampling.interval, dt);
    for (const Sample& s : trajectory.samples()) {
      const double k = std::round((s.t - t0) / every);
      if (std::abs(s.t - t0 - k * every) <= 1e-6 * dt) rows.push_back(row_of(s));
    }
    return rows;
  }
  const auto n = static_cast<std::size_t>(std::floor((t1 - t0) / sampling.interval * (1 + 1e-12)));
  rows.reserve(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = std::min(t1, t0 + static_cast<double>(k) * sampling.interval);
    rows.push_back({t, trajectory.at(t), trajectory.rudder_at(t), 0, {}});
  }
  return rows;
}

HistoryTable spiral_history(const SpiralRun& run, double steady_window, const HistorySampling& sampling) {
  HistoryTable table{history_rows(run.trajectory, sampling), true, true};
  std::size_t k = 0;
  for (HistoryRow& row : table.rows) {
    // A step holds the rows from its order up to (not including) the next one's.
    while (k + 1 < run.steps.size() && row.t >= run.steps[k + 1].t_start) ++k;
    if (run.steps.empty()) {
      row.phase = "settling";
      continue;
    }
    const SpiralStepRun& s = run.steps[k];
    row.step = static_cast<int>(k + 1);
    row.phase = s.steady && row.t >= s.t_end - steady_window ? "steady" : "settling";
  }
  return table;
}

HistoryTable pull_out_history(const PullOutRun& run, const HistorySampling& sampling) {
  HistoryTable table{history_rows(run.trajectory, sampling), false, true};
  for (HistoryRow& row : table.rows) row.phase = row.t < run.t_release ? "turn" : "release";
  return table;
}

HistoryTable reverse_spiral_history(const ReverseSpiralRun& run, const HistorySampling& sampling) {
  HistoryTable table{history_rows(run.trajectory, sampling), true, false};
  // The points run one after another from t = 0, each for its `time`.
  std::vector<double> ends;
  double t = run.trajectory.empty() ? 0 : run.trajectory.front().t;
  for (const ReversePoint& p : run.points) ends.push_back(t += p.time);
  std::size_t k = 0;
  for (HistoryRow& row : table.rows) {
    while (k + 1 < ends.size() && row.t >= ends[k]) ++k;
    row.step = ends.empty() ? 0 : static_cast<int>(k + 1);
  }
  return table;
}

std::string history_csv(const HistoryTable& table) {
  std::string text;
  text.reserve(200 * (table.rows.size() + 1));  // a row is about 170 characters
  append_rows(table, 0, table.rows.size(), text);
  return text;
}

std::string history_csv(const Trajectory& trajectory) { return history_csv(plain(trajectory)); }

PiecewiseContent history_csv_pieces(HistoryTable table) {
  auto shared = std::make_shared<const HistoryTable>(std::move(table));
  const std::size_t rows = shared->rows.size();
  return {std::max<std::size_t>(1, (rows + kPieceRows - 1) / kPieceRows),
          [shared, rows](std::size_t piece, std::string& text) {
            append_rows(*shared, piece * kPieceRows, std::min(rows, (piece + 1) * kPieceRows), text);
          }};
}

PiecewiseContent history_csv_pieces(const Trajectory& trajectory) { return history_csv_pieces(plain(trajectory)); }

}  // namespace shipman
