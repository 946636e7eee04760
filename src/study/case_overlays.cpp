// What a study's overlay plots need of a case, read back from its results.json
// (docs/study.md section 8): `shipman merge` has no predictions in memory, only the files.

#include <cmath>
#include <fmt/format.h>
#include <fstream>

#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/names.hpp"
#include "shipman/study/results.hpp"
#include "study_shards.hpp"

namespace shipman {
namespace {

using nlohmann::ordered_json;

/// A number of the file; `fallback` when the key is absent or null.
double num(const ordered_json& j, const char* key, double fallback = 0) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return fallback;
  if (!it->is_number()) throw std::invalid_argument(fmt::format("\"{}\" is not a number", key));
  return it->get<double>();
}
std::optional<double> optional_num(const ordered_json& j, const char* key, double scale = 1) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  return it->get<double>() * scale;
}
std::vector<double> nums(const ordered_json& j, const char* key, double scale = 1) {
  std::vector<double> out;
  if (const auto it = j.find(key); it != j.end() && it->is_array())
    for (const auto& v : *it) out.push_back(v.is_null() ? std::nan("") : v.get<double>() * scale);
  return out;
}
double radians(double degrees) { return degrees * units::kDegree; }

RunResult run_of(const ordered_json& item) {
  RunResult r;
  const std::string status = item.contains("run") ? item.at("run").value("status", "failed") : "failed";
  r.outcome = status == "completed" ? Outcome::Completed : status == "time_limit" ? Outcome::TimeLimited : Outcome::Failed;
  return r;
}

}  // namespace

Trajectory trajectory_from_history(const ordered_json& history) {
  Trajectory tr;
  std::vector<Sample> s;
  s.reserve(history.size());
  for (const auto& row : history) {
    Sample x;
    x.t = num(row, "t_s");
    x.rudder = radians(num(row, "rudder_deg"));
    const double speed = num(row, "speed_kn") * units::kKnot, drift = radians(num(row, "drift_deg"));
    x.x.u = speed * std::cos(drift);
    x.x.v = -speed * std::sin(drift);
    x.x.r = radians(num(row, "yaw_rate_deg_s"));
    x.x.psi = radians(num(row, "heading_deg"));
    x.x.x0 = num(row, "advance_m");
    x.x.y0 = num(row, "transfer_m");
    s.push_back(x);
  }
  // The pose's rates are kinematics (exact); those of u, v and r, which the file does not
  // hold, are estimated by differences: three-point, second order on uneven steps.
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto pose = pose_rates(s[i].x.u, s[i].x.v, s[i].x.r, s[i].x.psi);
    s[i].xdot[kPsi] = pose[0];
    s[i].xdot[kX0] = pose[1];
    s[i].xdot[kY0] = pose[2];
    if (s.size() < 2) continue;
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < s.size() ? i + 1 : i;
    const StateVector xa = s[a].x.vector(), xi = s[i].x.vector(), xb = s[b].x.vector();
    const double h0 = s[i].t - s[a].t, h1 = s[b].t - s[i].t;
    for (std::size_t k : {kU, kV, kR}) {
      double d = 0;
      if (a == i && h1 > 0) d = (xb[k] - xi[k]) / h1;
      else if (b == i && h0 > 0) d = (xi[k] - xa[k]) / h0;
      else if (h0 > 0 && h1 > 0)
        d = (h0 * h0 * (xb[k] - xi[k]) + h1 * h1 * (xi[k] - xa[k])) / (h0 * h1 * (h0 + h1));
      s[i].xdot[k] = d;
    }
    if (i > 0 && s[i].t > s[i - 1].t) s[i].rudder_rate = (s[i].rudder - s[i - 1].rudder) / (s[i].t - s[i - 1].t);
  }
  for (const Sample& x : s) tr.push(x);
  return tr;
}

namespace {

/// The turning circles: their parameters from the table when it ran the same turn (the
/// prediction reuses that run), else measured on the history read back.
void turning_circles_from_json(const ordered_json& j, Prediction& p, CaseOverlay& out) {
  EventLocation events = EventLocation::Interpolated;
  if (const auto o = j.find("options"); o != j.end() && o->contains("events"))
    events = parse_name<EventLocation>(o->at("events").get<std::string>()).value_or(events);
  for (const auto& c : j.value("turning_circles", ordered_json::array())) {
    if (!c.contains("history")) {
      out.missing_histories = true;
      continue;
    }
    TurningResult t;
    t.run.command = radians(num(c, "rudder_deg"));
    t.run.trajectory = trajectory_from_history(c.at("history"));
    t.run.result = run_of(c);
    t.parameters = unmeasured_turn(t.run.command);
    bool found = false;
    for (const auto& q : j.value("turning_parameters", ordered_json::array()))
      if (num(q, "rudder_deg") == num(c, "rudder_deg")) {
        TurningParameters& m = t.parameters;
        m.advance_90 = optional_num(q, "advance_90_m");
        m.transfer_90 = optional_num(q, "transfer_90_m");
        m.max_advance = optional_num(q, "max_advance_m");
        m.tactical_diameter = optional_num(q, "tactical_diameter_m");
        m.time_90 = optional_num(q, "time_90_s");
        m.time_180 = optional_num(q, "time_180_s");
        m.max_transfer = optional_num(q, "max_transfer_m");
        m.steady_radius = optional_num(q, "steady_radius_m");
        m.steady_drift = optional_num(q, "steady_drift_deg", units::kDegree);
        m.steady_speed = optional_num(q, "steady_speed_kn", units::kKnot);
        found = true;
        break;
      }
    if (!found && t.run.result.ok() && !t.run.trajectory.empty())
      t.parameters = turning_parameters(t.run.trajectory, t.run.command, events);
    p.turning_circles.push_back(std::move(t));
  }
}

void zigzags_from_json(const ordered_json& j, Prediction& p, CaseOverlay& out) {
  for (const auto& z : j.value("zigzags", ordered_json::array())) {
    if (!z.contains("history")) {
      out.missing_histories = true;
      continue;
    }
    ZigzagResult r;
    r.run.spec.rudder = radians(num(z, "rudder_deg"));
    r.run.spec.heading = radians(num(z, "heading_deg"));
    r.run.spec.first_side = num(z, "first_rudder_deg") < 0 ? -1 : 1;
    r.run.execute_times = nums(z, "execute_times_s");
    r.run.trajectory = trajectory_from_history(z.at("history"));
    r.run.result = run_of(z);
    r.measures.overshoots = nums(z, "overshoots_deg", units::kDegree);
    r.measures.overshoot_times = nums(z, "overshoot_times_s");
    r.measures.reach_times = nums(z, "reach_times_s");
    r.measures.period = optional_num(z, "period_s");
    p.zigzags.push_back(std::move(r));
  }
}

SpiralResult spiral_from_json(const ordered_json& s) {
  SpiralResult spiral;
  spiral.run.result = run_of(s);
  for (const auto& row : s.value("steps", ordered_json::array())) {
    SpiralPoint q;
    q.rudder = radians(num(row, "rudder_deg"));
    q.steady_yaw_rate = radians(num(row, "steady_yaw_rate_deg_s"));
    q.time_to_steady = num(row, "time_to_steady_s");
    q.speed = num(row, "speed_kn") * units::kKnot;
    q.drift = radians(num(row, "drift_deg"));
    q.radius = optional_num(row, "radius_m");
    q.steady = row.value("steady", false);
    spiral.points.push_back(q);
  }
  return spiral;
}

/// The X fit's rows as the rpm overlay reads them: speed and revolutions.
XFitResult xfit_from_json(const ordered_json& x) {
  XFitResult fit;
  for (const auto& row : x.value("rows", ordered_json::array())) {
    XFitRow q;
    q.speed = num(row, "speed_kn") * units::kKnot;
    q.revolutions = num(row, "rpm") / 60;
    fit.rows.push_back(q);
  }
  return fit;
}

}  // namespace

CaseOverlay case_overlay_from_results_json(const ordered_json& j, DisplayUnits display, const std::string& source) {
  CaseOverlay out;
  auto p = std::make_shared<Prediction>();
  try {
    p->ship.title = j.value("title", "");
    p->ship.display = display;
    if (const auto s = j.find("ship"); s != j.end()) {
      p->ship.particulars.length_between_perpendiculars = num(*s, "length_between_perpendiculars_m");
      p->ship.particulars.beam = num(*s, "beam_m");
    }
    turning_circles_from_json(j, *p, out);
    zigzags_from_json(j, *p, out);
    if (const auto s = j.find("spiral"); s != j.end() && s->is_object()) p->spiral = spiral_from_json(*s);
    if (const auto x = j.find("xfit"); x != j.end() && x->is_object()) p->xfit = xfit_from_json(*x);
  } catch (const std::exception& e) {
    throw InputError({{source, 0, "", std::string("not a results.json of shipman (") + e.what() + ")"}});
  }
  out.prediction = std::move(p);
  return out;
}

std::size_t read_case_overlays(StudyResults& results, const std::filesystem::path& dir, std::uintmax_t* budget) {
  if (results.total_cases > results.overlay_limit) return 0;
  std::size_t without = 0;
  const std::filesystem::path root = study_shards::resolved_directory(dir);
  for (CaseResult& c : results.cases) {
    if (c.results_file.empty() || c.status == "invalid") continue;
    // Only a regular file inside the shard, of bounded size and depth (docs/bad-input.md).
    const std::filesystem::path path =
        study_shards::checked_file(dir, c.results_file, fmt::format("study.json (case {} \"{}\")", c.index, c.name), &root);
    const std::string text = study_shards::read_bounded(path, study_shards::kMaxResultsJsonBytes);
    // The overlays are kept for the plots (about the text's size): bounded over the merge.
    if (budget && text.size() > *budget)
      throw InputError({{path.string(), 0, "",
                         fmt::format("the overlays of case {} \"{}\" would take the cases' results.json read for the "
                                     "plots past the bound of this merge (half SHIPMAN_MEMORY_LIMIT_GB); draw fewer "
                                     "overlays ([output] overlay_limit) or merge with --no-plots",
                                     c.index, c.name)}});
    if (budget) *budget -= text.size();
    study_shards::check_json_depth(text, path.string());
    ordered_json j;
    try {
      j = ordered_json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw InputError({{path.string(), 0, "", std::string("not valid JSON: ") + e.what()}});
    }
    CaseOverlay o = case_overlay_from_results_json(j, results.display, path.string());
    without += o.missing_histories;
    c.prediction = std::move(o.prediction);
  }
  return without;
}

std::string missing_histories_note(std::size_t cases) {
  if (!cases) return "";
  return fmt::format(
      "the overlays of the turning circles and zig-zags (tracks, headings, speed) are not drawn: {} case{} "
      "ha{} no time histories in results.json (the study did not keep them: set [output] histories = true)",
      cases, cases == 1 ? "" : "s", cases == 1 ? "s" : "ve");
}

}  // namespace shipman
