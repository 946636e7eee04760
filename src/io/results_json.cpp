#include "shipman/io/results_json.hpp"

#include "io/hull_json.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include "shipman/core/units.hpp"
#include "shipman/io/crash_stop_history.hpp"
#include "shipman/io/history_csv.hpp"
#include "shipman/io/names.hpp"
#include "shipman/model/hull_model.hpp"

namespace shipman {
namespace {

using nlohmann::ordered_json;
using units::deg;
using namespace results_json_detail;

/// The run's outcome, as the maneuver decided it (maneuver/simulator.hpp, Outcome).
ordered_json run_status(const RunResult& r) {
  ordered_json j;
  j["status"] = outcome_name(r.outcome);
  if (!r.message.empty()) j["message"] = r.message;
  return j;
}

/// The keys every zig-zag object starts with: its orders and its overshoots.
ordered_json zigzag_json_head(const ZigzagResult& z) {
  ordered_json o;
  o["rudder_deg"] = given_degrees(z.run.spec.rudder);
  o["heading_deg"] = given_degrees(z.run.spec.heading);
  o["first_rudder_deg"] = given_degrees(z.run.spec.first_side * z.run.spec.rudder);
  o["overshoots_deg"] = numbers(z.measures.overshoots, 1.0 / units::kDegree);
  return o;
}

}  // namespace

ordered_json imo_json(const ImoResult& imo) {
  const imo::Assessment& a = imo.assessment;
  ordered_json o;
  o["standard"] = "IMO Resolution MSC.137(76), explanatory notes MSC/Circ.1053";
  o["length_m"] = number(a.length);
  o["speed_m_s"] = number(a.speed);
  o["l_over_v_s"] = number(a.l_over_v());
  // A verdict needs every criterion within the model's scope assessed: null when not.
  o["passes"] = a.verdict() == imo::Verdict::Incomplete ? ordered_json(nullptr) : ordered_json(a.passes());
  o["verdict"] = imo::verdict_name(a.verdict());
  o["criteria_within_scope"] = a.within_scope();
  o["criteria_assessed"] = a.assessed();
  o["summary"] = a.summary();
  ordered_json criteria = ordered_json::array();
  for (const imo::Criterion& c : a.criteria) {
    ordered_json k;
    k["name"] = c.name;
    k["paragraph"] = c.reference;
    k["unit"] = c.unit;
    k["value"] = number(c.value);
    k["limit"] = number(c.limit);
    k["margin"] = c.assessed() ? number(c.margin()) : ordered_json(nullptr);
    k["verdict"] = !c.assessed() ? "not assessed" : c.passes() ? "pass" : "fail";
    k["note"] = c.note;
    criteria.push_back(std::move(k));
  }
  o["criteria"] = criteria;
  ordered_json initial = ordered_json::array();
  for (const InitialTurningResult& r : imo.initial) {
    ordered_json k;
    k["rudder_deg"] = given_degrees(r.measures.rudder);
    k["time_s"] = number(r.measures.time);
    k["distance_m"] = number(r.measures.distance);
    k["advance_m"] = number(r.measures.advance);
    k["run"] = run_status(r.run.result);
    initial.push_back(std::move(k));
  }
  o["initial_turning"] = initial;
  ordered_json turns = ordered_json::array();
  for (const TurningResult& t : imo.turns) {
    ordered_json k;
    k["rudder_deg"] = given_degrees(t.parameters.rudder);
    k["advance_90_m"] = number(t.parameters.advance_90);
    k["tactical_diameter_m"] = number(t.parameters.tactical_diameter);
    k["run"] = run_status(t.run.result);
    turns.push_back(std::move(k));
  }
  o["turns"] = turns;
  ordered_json zz = ordered_json::array();
  for (const ZigzagResult& z : imo.zigzags) {
    ordered_json k = zigzag_json_head(z);
    k["period_s"] = number(z.measures.period);
    k["run"] = run_status(z.run.result);
    zz.push_back(std::move(k));
  }
  o["zigzags"] = zz;
  // 5.5: the crash stop it was measured on, without its history (crash_stop has one).
  if (imo.stop) {
    const CrashStopMeasures& m = imo.stop->measures;
    ordered_json k;
    k["stopped"] = m.stopped;
    k["track_reach_m"] = m.stopped ? number(m.track_reach) : ordered_json(nullptr);
    k["head_reach_m"] = m.stopped ? number(m.head_reach) : ordered_json(nullptr);
    k["lateral_deviation_m"] = m.stopped ? number(m.lateral_deviation) : ordered_json(nullptr);
    k["time_to_stop_s"] = m.stopped ? number(m.time_to_stop) : ordered_json(nullptr);
    k["shaft_reversal_time_s"] = number(m.shaft_reversal_time);
    k["assumptions_engine"] = imo.stop_assumptions_engine;
    k["assumptions_propeller"] = imo.stop_assumptions_propeller;
    k["run"] = run_status(imo.stop->result);
    o["stop"] = k;
  } else {
    o["stop"] = nullptr;
  }
  return o;
}

ordered_json crash_stop_measures_json(const CrashStopRun& run, const StoppingData& data, double length) {
  const CrashStopMeasures& m = run.measures;
  ordered_json o;
  o["rudder_deg"] = number(deg(data.rudder));
  o["stopped"] = m.stopped;
  o["time_to_stop_s"] = m.stopped ? number(m.time_to_stop) : ordered_json(nullptr);
  o["track_reach_m"] = m.stopped ? number(m.track_reach) : ordered_json(nullptr);
  o["track_reach_l"] = m.stopped ? number(m.track_reach / length) : ordered_json(nullptr);
  o["head_reach_m"] = m.stopped ? number(m.head_reach) : ordered_json(nullptr);
  o["lateral_deviation_m"] = m.stopped ? number(m.lateral_deviation) : ordered_json(nullptr);
  o["largest_lateral_deviation_m"] = number(m.largest_lateral_deviation);
  o["heading_change_deg"] = m.stopped ? number(deg(m.heading_change)) : ordered_json(nullptr);
  o["shaft_reversal_time_s"] = number(m.shaft_reversal_time);
  o["approach_revolutions_rev_s"] = number(m.approach_revolutions);
  o["approach_torque_N_m"] = number(m.approach_torque);
  o["approach_power_W"] = number(m.approach_power);
  o["assumptions"] = data.assumptions;
  o["assumptions_engine"] = data.assumptions_engine;
  o["assumptions_propeller"] = data.assumptions_propeller;
  o["large_ship_allowance"] = data.large_ship_allowance;
  o["time_limit_s"] = number(data.time_limit);
  o["time_step_s"] = number(run.time_step);
  o["run"] = run_status(run.result);
  return o;
}

/// A crash stop: its measures (SI), what it rests on, the run and its history (docs/results.md).
ordered_json crash_stop_json(const CrashStopRun& run, const StoppingData& data, double length, double interval) {
  ordered_json o = crash_stop_measures_json(run, data, length);
  ordered_json rows = ordered_json::array();
  for (const CrashStopRow& r : crash_stop_rows(run, interval)) {
    ordered_json row;
    row["t_s"] = number(r.t);
    row["u_m_s"] = number(r.u);
    row["speed_kn"] = number(std::hypot(r.u, r.v) / units::kKnot);
    row["advance_m"] = number(r.advance);
    row["transfer_m"] = number(r.transfer);
    row["track_m"] = number(r.track);
    row["heading_deg"] = number(deg(r.heading));
    row["rudder_deg"] = number(deg(r.rudder));
    row["revolutions_rev_s"] = number(r.revolutions);
    row["thrust_N"] = number(r.thrust);
    row["torque_N_m"] = number(r.torque);
    row["engine_torque_N_m"] = number(r.engine_torque);
    row["power_W"] = number(r.power);
    row["engine_phase"] = std::string(r.phase);
    rows.push_back(std::move(row));
  }
  o["history"] = rows;
  return o;
}

ordered_json history_json(const Trajectory& trajectory, const PredictionOptions& options) {
  ordered_json rows = ordered_json::array();
  for (const HistoryRow& s : history_rows(trajectory, history_sampling(options.history.interval, options.integrator))) {
    ordered_json row;
    row["t_s"] = number(s.t);
    row["rudder_deg"] = number(deg(s.rudder));
    row["advance_m"] = number(s.x.x0);
    row["transfer_m"] = number(s.x.y0);
    row["speed_kn"] = number(s.x.speed() / units::kKnot);
    row["heading_deg"] = number(deg(s.x.psi));
    row["yaw_rate_deg_s"] = number(deg(s.x.r));
    row["drift_deg"] = number(deg(s.x.drift()));
    rows.push_back(std::move(row));
  }
  return rows;
}

ordered_json stability_json(const Stability& s) {
  ordered_json o;
  o["C"] = number(s.C);
  o["sigma1"] = number(s.sigma1);
  o["sigma2"] = number(s.sigma2);
  o["sigma3"] = number(s.sigma3);
  if (s.complex_roots) o["sigma12_imag"] = number(s.sigma_imag);
  o["r_delta_slope_deg_s_per_deg"] = number(s.r_delta_slope);
  o["neutral_rudder_deg"] = number(deg(s.neutral_rudder));
  o["stable"] = s.stable();
  return o;
}

ordered_json turning_parameters_json(const TurningResult& t) {
  const TurningParameters& q = t.parameters;
  ordered_json row;
  row["rudder_deg"] = given_degrees(q.rudder);
  row["advance_90_m"] = number(q.advance_90);
  row["transfer_90_m"] = number(q.transfer_90);
  row["max_advance_m"] = number(q.max_advance);
  row["tactical_diameter_m"] = number(q.tactical_diameter);
  row["time_90_s"] = number(q.time_90);
  row["time_180_s"] = number(q.time_180);
  row["max_transfer_m"] = number(q.max_transfer);
  row["steady_radius_m"] = number(q.steady_radius);
  row["steady_drift_deg"] = degrees(q.steady_drift);
  row["steady_speed_kn"] = number(q.steady_speed, 1.0 / units::kKnot);
  row["run"] = run_status(t.run.result);
  return row;
}

ordered_json zigzag_json(const ZigzagResult& z) {
  ordered_json o = zigzag_json_head(z);
  o["overshoot_times_s"] = numbers(z.measures.overshoot_times);
  o["execute_times_s"] = numbers(z.run.execute_times);
  o["reach_times_s"] = numbers(z.measures.reach_times);
  o["period_s"] = number(z.measures.period);
  o["run"] = run_status(z.run.result);
  return o;
}

ordered_json spiral_json(const SpiralResult& spiral) {
  ordered_json steps = ordered_json::array();
  for (const SpiralPoint& s : spiral.points) {
    ordered_json row;
    row["rudder_deg"] = given_degrees(s.rudder);
    row["steady_yaw_rate_deg_s"] = number(deg(s.steady_yaw_rate));
    row["time_to_steady_s"] = number(s.time_to_steady);
    row["speed_kn"] = number(s.speed / units::kKnot);
    row["drift_deg"] = number(deg(s.drift));
    row["radius_m"] = number(s.radius);
    row["steady"] = s.steady;
    steps.push_back(std::move(row));
  }
  ordered_json o;
  o["steps"] = steps;
  // Each step's own end is in "steady"; the spiral as a whole completed unless it failed.
  o["run"] = run_status(spiral.run.result);
  return o;
}

ordered_json pull_out_json(const PullOutResult& r) {
  ordered_json o;
  o["rudder_deg"] = given_degrees(r.run.rudder);
  o["release_time_s"] = number(r.run.t_release);
  o["release_yaw_rate_deg_s"] = number(deg(r.measures.release_yaw_rate));
  o["residual_yaw_rate_deg_s"] = number(deg(r.measures.residual_yaw_rate));
  o["run"] = run_status(r.run.result);
  return o;
}

ordered_json reverse_spiral_json(const ReverseSpiralRun& run) {
  ordered_json points = ordered_json::array();
  for (const ReversePoint& r : run.points) {
    ordered_json o;
    o["commanded_yaw_rate_deg_s"] = number(std::round(deg(r.commanded_yaw_rate) * 1e9) / 1e9);
    o["mean_yaw_rate_deg_s"] = number(deg(r.mean_yaw_rate));
    o["mean_rudder_deg"] = number(deg(r.mean_rudder));
    o["speed_kn"] = number(r.speed / units::kKnot);
    o["time_s"] = number(r.time);
    o["steady"] = r.steady;
    o["rudder_limited"] = r.rudder_limited;
    points.push_back(std::move(o));
  }
  ordered_json o;
  o["points"] = points;
  o["run"] = run_status(run.result);
  return o;
}

namespace {

/// The integrator and its settings, as "provenance" and "options" both give them.
void integrator_json(ordered_json& o, const IntegratorOptions& integrator) {
  o["integrator"] = name_of(integrator.kind);
  if (integrator.kind == IntegratorKind::Classic) {
    o["step_s"] = integrator.classic_step;
  } else {
    o["rel_tol"] = integrator.rel_tol;
    o["abs_tol"] = integrator.abs_tol;
    o["max_step_s"] = integrator.max_step;
  }
}

/// "provenance" (docs/results.md section 3.0): nulls for what is not known.
ordered_json provenance_json(const Prediction& p) {
  const Provenance& v = p.provenance;
  const auto text = [](const std::string& s) { return s.empty() ? ordered_json() : ordered_json(s); };
  ordered_json o;
  o["shipman_version"] = v.shipman_version;
  o["date_utc"] = v.date_utc;
  o["ship_file"] = text(v.input_file);
  o["ship_file_sha256"] = text(v.input_sha256);
  o["command_line"] = text(v.command_line);
  integrator_json(o, p.options.integrator);
  return o;
}

ordered_json options_json(const Prediction& p) {
  ordered_json o;
  integrator_json(o, p.options.integrator);
  // An MMG ship has no speed scaling to choose; the field keeps its default, as it always has.
  const AbkowitzData* abkowitz = p.ship.model_as<AbkowitzData>();
  o["speed_scaling"] = name_of(abkowitz ? abkowitz->scaling : SpeedScaling::ForwardSpeed);
  o["open_water_interpolation"] = name_of(p.options.interpolation);
  o["events"] = name_of(p.options.events);
  o["printed_distances"] = name_of(p.options.printed_distances);
  o["history_interval_s"] = p.options.history.interval;
  o["reverse_spiral_history_interval_s"] = p.options.history.reverse_spiral_interval;
  o["initial_condition"] = name_of(p.initial_condition);
  o["initial_rudder_deg"] = number(deg(p.initial_rudder));
  o["initial_drift_deg"] = number(deg(p.initial_state.drift()));
  o["steering_model"] = name_of(p.ship.steering.model);
  return o;
}

ordered_json ship_json(const Prediction& p, const HullModel& hull) {
  ordered_json s;
  s["length_between_perpendiculars_m"] = number(p.ship.particulars.length_between_perpendiculars);
  s["beam_m"] = number(p.ship.particulars.beam);
  s["approach_speed_m_s"] = number(p.ship.approach_speed);
  s["approach_speed_kn"] = number(p.ship.approach_speed / units::kKnot);
  s["rudder_rate_deg_s"] = given_degrees(p.ship.steering.rate);
  s["rudder_time_lag_s"] = number(p.ship.steering.time_lag);
  s["max_rudder_deg"] = given_degrees(p.ship.steering.max_angle);
  hull.visit([&](const auto& model) { results_json_detail::model_json(s, p, model); });
  return s;
}

ordered_json xfit_json(const XFitResult& x) {
  ordered_json f;
  f["XU"] = number(x.XU);
  f["XUU"] = number(x.XUU);
  f["XUUU"] = number(x.XUUU);
  f["X0"] = number(x.X0);
  f["n0_rpm"] = x.n0 * 60;
  f["J0"] = x.J0;
  f["interpolation"] = name_of(x.interpolation);
  ordered_json rows = ordered_json::array();
  for (const XFitRow& r : x.rows) {
    ordered_json row;
    row["speed_kn"] = number(r.speed / units::kKnot);
    row["ehp_kW"] = number(r.effective_power / 1000.0);
    row["resistance_N"] = number(r.resistance);
    row["thrust_N"] = number(r.thrust);
    row["torque_Nm"] = number(r.torque);
    row["rpm"] = number(r.revolutions * 60);
    row["J"] = number(r.advance_ratio);
    row["x_force_N"] = number(r.x_force);
    row["du"] = number(r.du);
    row["x_prime"] = number(r.x_prime);
    row["x_prime_faired"] = number(r.x_prime_faired);
    rows.push_back(std::move(row));
  }
  f["rows"] = rows;
  return f;
}

/// The coefficients as used; for an MMG ship, which has no expansion, its linear
/// derivatives on the approach course, those the stability is computed from
/// (ship.coefficients_kind = "linear_derivatives").
ordered_json coefficients_json(const Prediction& p, const HullModel& hull) {
  ordered_json c;
  hull.visit([&](const auto& model) { results_json_detail::coefficients_json(c, p, model); });
  return c;
}

/// A list of the runs' objects (`each`), each with its history added.
template <class Result, class Each>
ordered_json with_histories(const std::vector<Result>& results, const PredictionOptions& options, Each each) {
  ordered_json list = ordered_json::array();
  for (const Result& r : results) {
    auto [o, trajectory] = each(r);
    o["history"] = history_json(*trajectory, options);
    list.push_back(std::move(o));
  }
  return list;
}

/// The pull-outs with their histories, and the verdict of the first turn to port and
/// turn to starboard that both completed.
void pull_outs_json(ordered_json& j, const Prediction& p) {
  j["pull_outs"] = with_histories(p.pull_outs, p.options, [](const PullOutResult& r) {
    return std::pair{pull_out_json(r), &r.run.trajectory};
  });
  const auto pairs = opposite_pull_outs(p.pull_outs);
  j["pull_out_stable"] = pairs.empty() ? ordered_json(nullptr)
                                       : ordered_json(pull_out_stable(p.pull_outs[pairs[0].first].measures,
                                                                      p.pull_outs[pairs[0].second].measures));
}

}  // namespace

ordered_json results_json(const Prediction& p) {
  const HullModel hull = prediction_model(p);
  ordered_json j;
  j["shipman_results_version"] = 1;
  j["provenance"] = provenance_json(p);
  j["title"] = p.ship.title;
  j["identification"] = p.ship.identification;
  j["options"] = options_json(p);
  j["ship"] = ship_json(p, hull);
  j["xfit"] = p.xfit ? xfit_json(*p.xfit) : ordered_json(nullptr);
  hull.visit([&](const auto& model) { results_json_detail::model_objects(j, model); });
  j["coefficients"] = coefficients_json(p, hull);
  j["stability"] = stability_json(p.stability);
  ordered_json rows = ordered_json::array();
  for (const TurningResult& t : p.turning_parameters) rows.push_back(turning_parameters_json(t));
  j["turning_parameters"] = rows;
  j["turning_circles"] = with_histories(p.turning_circles, p.options, [](const TurningResult& t) {
    ordered_json c;
    c["rudder_deg"] = given_degrees(t.run.command);
    c["run"] = run_status(t.run.result);
    return std::pair{c, &t.run.trajectory};
  });
  j["zigzags"] = with_histories(p.zigzags, p.options, [](const ZigzagResult& z) {
    return std::pair{zigzag_json(z), &z.run.trajectory};
  });
  j["spiral"] = p.spiral ? spiral_json(*p.spiral) : ordered_json(nullptr);
  pull_outs_json(j, p);
  j["reverse_spiral"] = p.reverse_spiral ? reverse_spiral_json(*p.reverse_spiral) : ordered_json(nullptr);
  j["crash_stop"] = p.crash_stop && p.ship.stopping
                        ? crash_stop_json(*p.crash_stop, *p.ship.stopping,
                                          p.ship.particulars.length_between_perpendiculars,
                                          p.options.history.interval)
                        : ordered_json(nullptr);
  j["imo"] = p.imo ? imo_json(*p.imo) : ordered_json(nullptr);
  j["warnings"] = p.warnings;
  return j;
}

namespace results_json_detail {

// The Abkowitz model's part of results.json, beside the 1965 objects (io/hull_json.hpp).
/// How the model is made (docs/ship-file.md: [model], [propulsion], [rudder]; docs/results.md),
/// one overload per model, each writing the same keys in the same order.
void model_json(ordered_json& s, const Prediction& p, const AbkowitzModel& model) {
  const AbkowitzData& a = *p.ship.model_as<AbkowitzData>();
  s["rigid_body"] = name_of(a.rigid_body.terms);
  s["surge_force"] = a.propulsion ? "fit" : a.forms.thrust_polynomial ? "thrust_polynomial" : "given";
  s["rudder_inflow"] = a.forms.slipstream ? "slipstream" : "ship";
  s["approach_revolutions_rev_s"] = p.xfit                      ? number(p.xfit->n0)
                                    : a.forms.thrust_polynomial ? number(model.approach_revolutions())
                                                                : ordered_json(nullptr);
  s["model"] = AbkowitzData::kType;
  s["coefficients_kind"] = "model";
}
// An Abkowitz ship has no object of its own beside "ship" and "coefficients".
void model_objects(ordered_json& j, const AbkowitzModel&) {
  j["mmg"] = nullptr;
  j["self_propulsion"] = nullptr;
}

void coefficients_json(ordered_json& c, const Prediction& p, const AbkowitzModel&) {
  for (const auto& column : p.coefficients.report_columns())
    for (const Monomial& m : column) c[monomial_name(m)] = number(p.coefficients.get(m));
}
}  // namespace results_json_detail

}  // namespace shipman
