// The inputs a study sweeps and the measures its plots draw (src/study/study_figures.hpp).

#include "study/study_figures.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string_view>

#include "shipman/core/units.hpp"
#include "study_text.hpp"

namespace shipman::study_figures {

using study_text::ends_with;

std::string SweptInput::label() const {
  if (!column.unit.empty()) return fmt::format("{} [{}]", column.key, column.unit);
  if (column.scale != 1) return fmt::format("{} [{:g}]", column.key, column.scale);
  return column.key;
}

std::string SweptInput::short_name() const {
  const auto dot = column.key.rfind('.');
  return dot == std::string::npos ? column.key : column.key.substr(dot + 1);
}

std::string SweptInput::value_text(double v) const {
  return fmt::format("{}={:g}{}", short_name(), v, column.unit.empty() ? "" : " " + column.unit);
}

std::vector<SweptInput> swept_inputs(const StudyResults& r) {
  // Monte-Carlo around cases or a grid: the points' inputs only (the sampling lines are
  // "KEY: distribution ...").
  std::vector<std::string> sampled;
  if (monte_carlo(r.kind) && r.kind != "monte_carlo")
    for (const auto& line : r.sampling) sampled.push_back(line.substr(0, line.find(": ")));
  std::vector<std::string> keys;
  for (const auto& c : r.cases)
    for (const auto& i : c.inputs)
      if (std::find(keys.begin(), keys.end(), i.key) == keys.end() &&
          std::find(sampled.begin(), sampled.end(), i.key) == sampled.end())
        keys.push_back(i.key);
  std::vector<SweptInput> out;
  for (const auto& k : keys) {
    SweptInput s;
    s.column = input_column(r, k);
    if (!s.column.numeric) continue;
    bool any = false;
    for (const auto& c : r.cases) {
      const StudyInput* i = study_text::find_input(c, k);
      s.values.push_back(i ? input_number(*i, s.column) : std::nullopt);
      if (const auto& v = s.values.back()) {
        s.lo = any ? std::min(s.lo, *v) : *v;
        s.hi = any ? std::max(s.hi, *v) : *v;
        any = true;
      }
    }
    if (any && s.hi > s.lo) out.push_back(std::move(s));
  }
  return out;
}

std::string tag(double rad) {
  const double d = std::round(units::deg(rad) * 1e6) / 1e6;
  return fmt::format("{}{:g}", d > 0 ? "+" : "", d);
}

std::string metric_label(const std::string& metric, const DisplayUnits& display) {
  const study_text::Display shown = study_text::display_of(metric, display);
  std::string bare = metric;
  for (const char* suffix : {"_m", "_deg_s", "_deg", "_kn", "_rpm", "_s", "_L"})
    if (ends_with(bare, suffix)) {
      bare.resize(bare.size() - std::string_view(suffix).size());
      break;
    }
  return shown.unit.empty() ? metric : fmt::format("{} [{}]", bare, shown.unit);
}

std::optional<double> metric_of(const CaseResult& c, const std::string& name) {
  for (const auto& [n, v] : c.metrics)
    if (n == name) return v;
  return std::nullopt;
}

std::vector<std::string> response_metrics(const StudyResults& r, const std::vector<std::string>& histograms,
                                          bool key_measures) {
  if (monte_carlo(r.kind) && !key_measures) return histograms;
  std::vector<std::string> all;
  for (const auto& c : r.cases)
    for (const auto& [n, v] : c.metrics)
      if (std::find(all.begin(), all.end(), n) == all.end()) all.push_back(n);
  auto has = [&](const std::string& m) { return std::find(all.begin(), all.end(), m) != all.end(); };
  std::vector<std::string> out;
  std::string turn;
  for (const auto& m : all)
    for (const std::string suffix : {"_advance_90_m", "_tactical_diameter_m"})
      if (m.rfind("turn_", 0) == 0 && ends_with(m, suffix)) {
        const std::string pre = m.substr(0, m.size() - suffix.size());
        if (turn.empty() || pre == "turn_+35") turn = pre;
      }
  if (!turn.empty())
    for (const char* suffix : {"_advance_90_m", "_tactical_diameter_m", "_steady_radius_m", "_steady_speed_kn"})
      if (has(turn + suffix)) out.push_back(turn + suffix);
  for (const auto& m : all)
    if (m.rfind("zigzag_", 0) == 0 && ends_with(m, "_overshoot_1_deg")) {
      const std::string zig = m.substr(0, m.size() - std::string("_overshoot_1_deg").size());
      for (const char* suffix : {"_overshoot_1_deg", "_overshoot_2_deg", "_period_s", "_min_speed_kn"})
        if (has(zig + suffix)) out.push_back(zig + suffix);
      break;
    }
  for (const char* m : {"spiral_loop_width_deg", "spiral_loop_height_deg_s", "stability_C", "crash_stop_track_reach_L",
                        "crash_stop_head_reach_L", "crash_stop_lateral_deviation_L", "crash_stop_time_to_stop_s"})
    if (has(m)) out.push_back(m);
  for (const auto& m : all)
    if (m.rfind("imo_", 0) == 0 && ends_with(m, "_value")) out.push_back(m);
  return out;
}

std::vector<std::string> default_histograms(const StudyResults& r) {
  std::vector<std::string> names;
  std::vector<std::string> all;
  for (const auto& c : r.cases)
    for (const auto& [n, v] : c.metrics)
      if (std::find(all.begin(), all.end(), n) == all.end()) all.push_back(n);
  auto first = [&](std::string_view prefix, std::string_view suffix) {
    for (const auto& n : all)
      if (n.rfind(prefix, 0) == 0 && ends_with(n, suffix)) {
        names.push_back(n);
        return;
      }
  };
  first("turn_+35", "_tactical_diameter_m");
  if (names.empty()) first("turn_", "_tactical_diameter_m");
  first("turn_+35", "_advance_90_m");
  first("zigzag_20_20", "_overshoot_1_deg");
  if (names.size() < 3) first("zigzag_", "_overshoot_1_deg");
  first("zigzag_20_20", "_overshoot_2_deg");
  return names;
}

}  // namespace shipman::study_figures
