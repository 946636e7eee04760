#include "shipman/prediction.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/model/validate.hpp"
#include "shipman/prediction/validate.hpp"
#include "shipman/work_estimate.hpp"

namespace shipman {

PredictionSpec trial_spec(const ShipData& ship) {
  PredictionSpec spec;
  const double turn = std::min(units::rad(35.0), ship.steering.max_angle);
  spec.turning_circle_rudders = {turn, -turn};
  spec.turning_heading_change = units::rad(360.0);
  spec.turning_time_limit = 2000;
  const double zig = ship.steering.max_angle >= units::rad(20.0) ? units::rad(20.0) : units::rad(10.0);
  if (ship.steering.max_angle >= zig) spec.zigzags.push_back({zig, zig, -1, 550.0});
  return spec;
}

namespace {

/// "turning circles at 5.0, -5.0 deg rudder; 20.0/20.0 zig-zag; IMO zig-zag (4 runs)".
std::string maneuver_list(const std::vector<std::string>& names) {
  const std::string turn = "turning circle at ", rudder = " deg rudder";
  std::vector<std::string> angles;
  std::vector<std::pair<std::string, int>> others;
  for (const std::string& n : names) {
    if (n.starts_with(turn) && n.ends_with(rudder)) {
      angles.push_back(n.substr(turn.size(), n.size() - turn.size() - rudder.size()));
      continue;
    }
    auto it = std::find_if(others.begin(), others.end(), [&](const auto& o) { return o.first == n; });
    if (it == others.end()) others.emplace_back(n, 1);
    else ++it->second;
  }
  std::vector<std::string> parts;
  if (!angles.empty())
    parts.push_back(fmt::format("{} at {}{}", angles.size() > 1 ? "turning circles" : "turning circle",
                                fmt::join(angles, ", "), rudder));
  for (const auto& [n, count] : others) parts.push_back(count > 1 ? fmt::format("{} ({} runs)", n, count) : n);
  return fmt::format("{}", fmt::join(parts, "; "));
}

}  // namespace

std::vector<std::string> divergence_warnings(const std::vector<RunRecord>& failed, const std::string& source_file,
                                             const std::map<std::string, int>& key_lines) {
  std::vector<std::string> out;
  std::vector<bool> done(failed.size(), false);
  for (std::size_t i = 0; i < failed.size(); ++i) {
    if (done[i]) continue;
    const RunResult& first = *failed[i].result;
    std::vector<std::string> names{failed[i].maneuver};
    for (std::size_t k = i + 1; k < failed.size(); ++k) {
      const RunResult& other = *failed[k].result;
      const bool alike = first.cause && other.cause ? first.cause->same_as(*other.cause)
                                                    : !first.cause && !other.cause && first.message == other.message;
      if (alike) {
        names.push_back(failed[k].maneuver);
        done[k] = true;
      }
    }
    const std::string runs = names.size() > 1 ? fmt::format("{} maneuvers failed", names.size()) : "a maneuver failed";
    if (!first.cause) {
      out.push_back(fmt::format("{}: {} ({})", runs, first.message, maneuver_list(names)));
      continue;
    }
    const DivergenceCause& c = *first.cause;
    std::vector<std::string> terms;
    for (const ForceTerm& t : c.terms) {
      const std::string key = "coefficients." + monomial_name(t.monomial);
      const auto line = key_lines.find(key);
      const std::string where = source_file.empty() ? ""
                                : line != key_lines.end() ? fmt::format(" ({}:{})", source_file, line->second)
                                                          : fmt::format(" ({})", source_file);
      terms.push_back(fmt::format("{}{} times {} = {:.4g}", key, where, monomial_text(t.monomial), t.value));
    }
    std::string text = fmt::format("{}: {}", runs, c.what);
    if (!terms.empty())
      text += fmt::format("; {} {} is dominated by {}", equation_name(c.equation),
                          c.over_grid ? "at " + describe(c.at) : fmt::format("at the failure ({})", describe(c.at)),
                          fmt::join(terms, ", "));
    text += fmt::format("; likely cause: {}; in: {} (first at t = {:.4g} s; each run's state is in its "
                        "results)",
                        c.likely, maneuver_list(names), first.t);
    out.push_back(text);
  }
  return out;
}

Prediction predict(const ShipData& ship, const PredictionSpec& spec,
                   const PredictionOptions& options, const std::string& source_file,
                   const std::map<std::string, int>& key_lines) {
  std::vector<InputProblem> problems = validate(ship);
  for (auto&& list : {validate(spec, ship), validate(options)}) problems.insert(problems.end(), list.begin(), list.end());
  if (problems.empty()) {  // the bounds need a valid spec (finite durations, whole spiral steps)
    const WorkEstimate work = estimate_work(spec, options, linear_turn_rate(ship));
    if (std::string why = work_problem(work, options.memory_limit_bytes); !why.empty()) {
      const bool small_step = options.integrator.kind == IntegratorKind::Classic && options.integrator.classic_step < 1;
      problems.push_back({"", 0, small_step ? "options.step_s" : work.dominant_key, std::move(why)});
    }
  }
  for (auto& q : problems) q.file = source_file;
  if (!problems.empty()) throw InputError(problems);
  Prediction p;
  p.provenance = current_provenance();
  p.provenance.input_file = source_file;
  p.ship = ship;
  p.spec = spec;
  p.options = options;
  if (const AbkowitzData* a = ship.model_as<AbkowitzData>()) p.coefficients = a->coefficients;
  const double L = ship.particulars.length_between_perpendiculars;
  const double u0 = ship.approach_speed;
  if (const PropulsionData* prop = propulsion_of(ship)) {
    // The X fit: an Abkowitz ship with resistance and propeller data (docs/model.md section 5).
    p.xfit = fit_x_coefficients(*prop, L, u0, *ship.particulars.propeller_diameter,
                                options.interpolation, source_file, ship.particulars.propeller_count);
    for (const auto& w : p.xfit->warnings)
      if (std::find(p.warnings.begin(), p.warnings.end(), w) == p.warnings.end()) p.warnings.push_back(w);
    p.coefficients[Coef::X0] = p.xfit->X0;
    p.coefficients[Coef::XU] = p.xfit->XU;
    p.coefficients[Coef::XUU] = p.xfit->XUU;
    p.coefficients[Coef::XUUU] = p.xfit->XUUU;
  }
  const HullModel model = prediction_model(p);
  const double neutral = model.neutral_rudder();
  // The start (docs/model.md section 8.3): the ship file's choice, else the options'.
  // Asking for the rounded neutral angle asks for the neutral start.
  p.initial_condition = ship.initial_condition.value_or(
      options.initial_rudder == InitialRudder::NeutralRounded ? InitialCondition::NeutralRudder
                                                              : options.initial_condition);
  p.initial_state = State{u0, 0, 0, 0, 0, 0};
  if (p.initial_condition == InitialCondition::StraightEquilibrium) {
    if (const auto eq = model.straight_equilibrium()) {
      p.initial_state.v = eq->first;
      p.initial_rudder = eq->second;
      if (options.initial_rudder == InitialRudder::NeutralRounded)
        p.warnings.push_back(
            "--initial-rudder rounded is ignored: the ship file's [model] initial_condition = "
            "\"straight_equilibrium\" solves the starting rudder angle");
    } else if (ship.initial_condition) {
      throw InputError({{source_file, 0, "model.initial_condition",
                         "no straight-course equilibrium (f2 = f3 = 0 at r = 0) found; use \"neutral_rudder\""}});
    } else {
      p.initial_condition = InitialCondition::NeutralRudder;
      p.warnings.push_back(
          "no straight-course equilibrium (f2 = f3 = 0 at r = 0) found: the maneuvers start from the "
          "neutral rudder angle with v = 0 instead (set [model] initial_condition = \"neutral_rudder\" "
          "to choose that start)");
    }
  }
  if (p.initial_condition == InitialCondition::NeutralRudder)
    p.initial_rudder = options.initial_rudder == InitialRudder::NeutralRounded
                           ? units::rad(std::round(units::deg(neutral) * 10) / 10)
                           : neutral;
  p.stability = linear_stability(model.linear_derivatives(), L, u0, neutral);
  if (p.stability.C <= 0)
    p.warnings.push_back(fmt::format(
        "the linear stability criterion C = {:.4g} is not positive: the ship is directionally "
        "unstable on a straight course; expect a spiral loop",
        p.stability.C));
  auto cite = [&](const std::string& key) {
    const auto line = key_lines.find(key);
    if (source_file.empty()) return key;
    return line != key_lines.end() ? fmt::format("{}:{}: {}", source_file, line->second, key)
                                   : fmt::format("{}: {}", source_file, key);
  };
  if (const std::string gear = steering_gear_warning(ship.steering); !gear.empty())
    p.warnings.push_back(cite("steering.rate") + ": " + gear);
  if (const ThrustPolynomialPropulsion* tp = thrust_polynomial_of(ship); tp && tp->approach_revolutions)
    if (const std::string w = approach_balance_warning(*tp, u0); !w.empty())
      p.warnings.push_back(cite("propulsion.revolutions") + ": " + w);
  if (std::abs(p.initial_rudder) > units::rad(5.0))
    p.warnings.push_back(fmt::format("the initial rudder angle is {:.2f} deg (above 5 deg)",
                                     units::deg(p.initial_rudder)));

  ManeuverContext ctx;
  ctx.model = &model;
  ctx.gear = ship.steering;
  ctx.integrator = options.integrator;
  ctx.initial = p.initial_state;
  ctx.initial_rudder = p.initial_rudder;
  const EventLocation location = options.events;
  auto turn = [&](double command) {
    TurningResult t;
    t.run = run_turning_circle(ctx, command, spec.turning_heading_change, spec.turning_time_limit);
    // A failed run measures nothing: its parameters stay empty (the run status says why).
    t.parameters = t.run.result.ok() ? turning_parameters(t.run.trajectory, command, location)
                                     : unmeasured_turn(command);
    if (t.run.result.ok() && !t.parameters.rudder_arrival && !t.run.trajectory.empty())
      p.warnings.push_back(fmt::format(
          "turning circle at {:.1f} deg rudder: the rudder reached only {:.4g} deg in the {:.0f} s run "
          "(steering.rate {:.4g} deg/s); the turn's measures are left empty",
          units::deg(command), units::deg(t.run.trajectory.back().rudder), t.run.result.t, units::deg(ship.steering.rate)));
    if (t.run.result.outcome == Outcome::TimeLimited)
      p.warnings.push_back(fmt::format(
          "turning circle at {:.1f} deg rudder: heading change {:.0f} deg not reached in {:.0f} s",
          units::deg(command), units::deg(spec.turning_heading_change), spec.turning_time_limit));
    return t;
  };
  for (const double a : spec.turning_parameter_rudders) {
    p.turning_parameters.push_back(turn(a));
    p.turning_parameters.push_back(turn(-a));
  }
  for (const double a : spec.turning_circle_rudders) {
    // Reuse the run of the parameter table when it is the same maneuver.
    bool reused = false;
    for (const auto& t : p.turning_parameters)
      if (t.run.command == a) {
        p.turning_circles.push_back(t);
        reused = true;
        break;
      }
    if (!reused) p.turning_circles.push_back(turn(a));
  }
  for (const auto& z : spec.zigzags) {
    ZigzagResult r;
    r.run = run_zigzag(ctx, z);
    if (r.run.result.ok())
      r.measures = zigzag_measures(r.run.trajectory, r.run.execute_times, z.heading, location);
    p.zigzags.push_back(std::move(r));
  }
  if (spec.spiral) {
    SpiralResult s;
    s.run = run_spiral(ctx, *spec.spiral);
    for (const auto& step : s.run.steps)
      s.points.push_back(spiral_point(s.run.trajectory, step.rudder, step.t_start, step.t_end,
                                      step.steady));
    p.spiral = std::move(s);
  }
  for (const double rudder : spec.pull_out_rudders) {
    PullOutResult r;
    r.run = run_pull_out(ctx, rudder, spec.pull_out_turn_time, spec.pull_out_decay_time,
                         spec.spiral.value_or(SpiralSpec{}));
    r.measures = pull_out_measures(r.run.trajectory, rudder, r.run.t_release);
    p.pull_outs.push_back(std::move(r));
  }
  if (spec.reverse_spiral) {
    p.reverse_spiral = run_reverse_spiral(ctx, *spec.reverse_spiral);
  }
  if (spec.crash_stop && ship.stopping) p.crash_stop = run_crash_stop(ctx, *ship.stopping);
  if (spec.imo) p.imo = run_imo(ctx, ship, location);
  for (std::string& w : divergence_warnings(failed_runs(p), source_file, key_lines)) p.warnings.push_back(std::move(w));
  if (p.xfit) {
    // The fitted X polynomial is read outside the EHP speeds it was fitted over?
    double lowest = u0;
    std::string where;
    auto scan = [&](const Trajectory& tr, const std::string& name) {
      for (const Sample& s : tr.samples())
        if (s.x.u < lowest) {
          lowest = s.x.u;
          where = name;
        }
    };
    for (const auto& t : p.turning_parameters)
      scan(t.run.trajectory, fmt::format("the {:.1f} deg turn", units::deg(t.run.command)));
    for (const auto& z : p.zigzags) scan(z.run.trajectory, "a zig-zag");
    if (p.spiral) scan(p.spiral->run.trajectory, "the spiral");
    if (p.imo)
      for (const auto& z : p.imo->zigzags) scan(z.run.trajectory, "an IMO zig-zag");
    const double table_low = p.xfit->rows.front().speed;  // the lowest speed the fit used
    if (lowest < table_low)
      p.warnings.push_back(fmt::format(
          "{} slows to u = {:.2f} kn, below the lowest EHP speed of the X fit {:.2f} kn: the fitted X "
          "coefficients are extrapolated there",
          where, lowest / units::kKnot, table_low / units::kKnot));
  }
  return p;
}

std::vector<RunRecord> run_results(const Prediction& p) {
  std::vector<RunRecord> out;
  auto turn = [](const TurningRun& t) { return fmt::format("turning circle at {:.1f} deg rudder", units::deg(t.command)); };
  for (const auto& t : p.turning_parameters) out.push_back({turn(t.run), &t.run.result});
  for (const auto& t : p.turning_circles) {
    const bool reused = std::any_of(p.turning_parameters.begin(), p.turning_parameters.end(),
                                    [&](const TurningResult& q) { return q.run.command == t.run.command; });
    if (!reused) out.push_back({turn(t.run), &t.run.result});
  }
  for (const auto& z : p.zigzags)
    out.push_back({fmt::format("{:.1f}/{:.1f} zig-zag", units::deg(z.run.spec.rudder), units::deg(z.run.spec.heading)),
                   &z.run.result});
  if (p.spiral) out.push_back({"spiral", &p.spiral->run.result});
  for (const auto& r : p.pull_outs)
    out.push_back({fmt::format("pull-out from {:.1f} deg", units::deg(r.run.rudder)), &r.run.result});
  if (p.reverse_spiral) out.push_back({"reverse spiral", &p.reverse_spiral->result});
  if (p.crash_stop) out.push_back({"crash stop", &p.crash_stop->result});
  if (p.imo) {
    for (const auto& t : p.imo->turns) out.push_back({"IMO turning circle", &t.run.result});
    for (const auto& r : p.imo->initial) out.push_back({"IMO initial turning", &r.run.result});
    for (const auto& z : p.imo->zigzags) out.push_back({"IMO zig-zag", &z.run.result});
    if (p.imo->stop) out.push_back({"IMO crash stop", &p.imo->stop->result});
  }
  return out;
}

std::vector<RunRecord> failed_runs(const Prediction& p) {
  std::vector<RunRecord> out = run_results(p);
  std::erase_if(out, [](const RunRecord& r) { return r.result->ok(); });
  return out;
}

}  // namespace shipman
