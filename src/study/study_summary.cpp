// The study's summary (shipman/study/results.hpp): summary.csv, the Monte-Carlo
// statistics and statistics.csv, the input columns, and the summary files written as one
// set. The report is study_report.cpp's, study.json and the merge study_json.cpp's.
// Everything here is a function of the cases sorted by index.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <map>

#include "shipman/core/atomic_file.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/study/results.hpp"
#include "io/toml_path.hpp"
#include "study_text.hpp"

namespace shipman {

using study_text::columns;
using study_text::Columns;
using study_text::csv_field;
using study_text::find_input;
using study_text::find_metric;
using study_text::number;
using toml_path::dimension_of;

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return NAN;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= sorted.size()) return sorted.back();
  const double f = pos - static_cast<double>(i);
  return sorted[i] + f * (sorted[i + 1] - sorted[i]);
}

std::string unit_suffix(std::string_view unit) {
  std::string out;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    const unsigned char ch = static_cast<unsigned char>(unit[i]);
    if (unit[i] == '/') out += "_per_";
    else if (unit[i] == '%') out += "percent";
    else if (std::isalnum(ch)) out += unit[i];
    else if (!out.empty() && out.back() != '_') out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

InputColumn input_column(const StudyResults& r, const std::string& key) {
  InputColumn col;
  col.key = key;
  col.name = key;
  bool all_numbers = true, any = false;
  for (const auto& c : r.cases) {
    const StudyInput* i = find_input(c, key);
    if (!i) continue;
    if (!any) col.unit = i->unit;
    any = true;
    if (!i->value) {
      all_numbers = false;
      continue;
    }
    // A quantity column in one unit: every value must be of the same kind.
    if (i->unit.empty() != col.unit.empty()) all_numbers = false;
    else if (!col.unit.empty() && i->unit != col.unit) {
      const auto d = dimension_of(col.unit);
      if (!d || dimension_of(i->unit) != d || !units::to_si(*d, i->unit)) all_numbers = false;
    }
  }
  col.numeric = any && all_numbers;
  if (!col.numeric) {
    col.unit.clear();
    return col;
  }
  if (!col.unit.empty()) {
    col.name = key + "_" + unit_suffix(col.unit);
  } else if (key.rfind("coefficients.", 0) == 0 && r.coefficient_scale != 1) {
    col.scale = r.coefficient_scale;
    col.name = fmt::format("{}_x{:g}", key, r.coefficient_scale);
  }
  return col;
}

std::optional<double> input_number(const StudyInput& i, const InputColumn& col) {
  if (!col.numeric || !i.value) return std::nullopt;
  if (col.unit.empty() || i.unit == col.unit) return *i.value;
  const auto d = dimension_of(col.unit);
  const auto from = d ? units::to_si(*d, i.unit) : std::nullopt;
  const auto to = d ? units::to_si(*d, col.unit) : std::nullopt;
  if (!from || !to) return std::nullopt;
  return *i.value * *from / *to;
}

bool monte_carlo(const std::string& kind) { return kind.rfind("monte_carlo", 0) == 0; }

namespace {
/// The statistics of `cases` (one point's, in index order).
std::vector<MetricStatistics> statistics_of(const std::vector<const CaseResult*>& cases, const std::vector<std::string>& metrics,
                                            const std::string& point) {
  std::vector<MetricStatistics> out;
  const CaseResult* nominal = nullptr;
  bool any_sample = false;
  for (const CaseResult* c : cases) {
    if (c->role == CaseRole::Nominal) nominal = c;
    if (c->role == CaseRole::Sample) any_sample = true;
  }
  if (!any_sample) return out;
  for (const auto& name : metrics) {
    MetricStatistics s;
    s.point = point;
    s.name = name;
    std::vector<double> v;
    for (const CaseResult* c : cases) {
      if (c->role != CaseRole::Sample) continue;
      if (const auto* m = find_metric(*c, name); m && *m) v.push_back(**m);
    }
    if (nominal)
      if (const auto* m = find_metric(*nominal, name)) s.nominal = *m;
    s.n = v.size();
    if (!v.empty()) {
      double sum = 0;
      for (double x : v) sum += x;
      s.mean = sum / static_cast<double>(v.size());
      double ss = 0;
      for (double x : v) ss += (x - s.mean) * (x - s.mean);
      s.sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
      std::sort(v.begin(), v.end());
      s.p5 = percentile(v, 0.05);
      s.p50 = percentile(v, 0.50);
      s.p95 = percentile(v, 0.95);
      s.min = v.front();
      s.max = v.back();
    }
    out.push_back(std::move(s));
  }
  return out;
}
}  // namespace

std::vector<MetricStatistics> study_statistics(const StudyResults& r) {
  const auto metrics = columns(r).metrics;
  // One point (a plain Monte-Carlo), or one per named case or grid point: the cases
  // p (count + 1) ... p (count + 1) + count, named "POINT: nominal", "POINT: sample k".
  std::map<std::size_t, std::vector<const CaseResult*>> points;
  const bool combined = monte_carlo(r.kind) && r.kind != "monte_carlo";
  for (const auto& c : r.cases) points[combined ? c.index / (r.sample_count + 1) : 0].push_back(&c);
  std::vector<MetricStatistics> out;
  for (const auto& [p, cases] : points) {
    std::string name;
    if (combined)
      for (const CaseResult* c : cases)
        if (c->role == CaseRole::Nominal) name = c->name.substr(0, c->name.size() - std::string(": nominal").size());
    for (auto& s : statistics_of(cases, metrics, name)) out.push_back(std::move(s));
  }
  return out;
}

std::string summary_csv(const StudyResults& r) {
  const Columns cols = columns(r);
  std::vector<InputColumn> inputs;
  for (const auto& k : cols.inputs) inputs.push_back(input_column(r, k));
  std::string out = "index,name,role,status,message";
  for (const auto& c : inputs) out += "," + csv_field(c.name);
  for (const auto& k : cols.metrics) out += "," + csv_field(k);
  out += "\n";
  for (const auto& c : r.cases) {
    out += fmt::format("{},{},{},{},{}", c.index, csv_field(c.name), case_role_name(c.role), c.status, csv_field(c.message));
    for (const auto& col : inputs) {
      const StudyInput* i = find_input(c, col.key);
      if (!i) {
        out += ",";
      } else if (col.numeric) {
        out += "," + number(*input_number(*i, col));
      } else {
        out += "," + csv_field(i->text);
      }
    }
    for (const auto& k : cols.metrics) {
      const auto* m = find_metric(c, k);
      out += "," + (m ? number(*m) : std::string());
    }
    out += "\n";
  }
  return out;
}

std::string statistics_csv(const StudyResults& r) {
  const bool combined = monte_carlo(r.kind) && r.kind != "monte_carlo";
  std::string out = std::string(combined ? "point," : "") + "metric,n,nominal,mean,sd,p5,p50,p95,min,max\n";
  for (const auto& s : study_statistics(r)) {
    if (combined) out += csv_field(s.point) + ",";
    if (s.n == 0) {
      out += fmt::format("{},0,{},,,,,,,\n", s.name, number(s.nominal));
      continue;
    }
    out += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", s.name, s.n, number(s.nominal), number(s.mean), number(s.sd),
                       number(s.p5), number(s.p50), number(s.p95), number(s.min), number(s.max));
  }
  return out;
}

std::vector<std::filesystem::path> write_study_summary(const StudyResults& r, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError(fmt::format("cannot create output directory {}: {}", dir.string(), ec.message()));
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  files.emplace_back(dir / "study.json", study_json(r).dump(1) + "\n");
  if (r.complete()) {
    files.emplace_back(dir / "summary.csv", summary_csv(r));
    files.emplace_back(dir / "report.txt", study_report(r));
    if (monte_carlo(r.kind)) files.emplace_back(dir / "statistics.csv", statistics_csv(r));
  }
  std::vector<std::filesystem::path> written;
  OutputFiles outputs;  // they replace the previous summary together, or not at all
  for (const auto& [path, content] : files) {
    outputs.add(path, content);
    written.push_back(path);
  }
  outputs.commit();
  return written;
}

}  // namespace shipman
