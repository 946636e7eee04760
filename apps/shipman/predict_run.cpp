// `shipman predict` and `shipman imo` run: the arguments as a PredictionRequest
// (shipman/pipeline.hpp), the bounds of the work checked before anything runs, and the
// report, results.json or output set written (docs/cli.md).

#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <iostream>
#include <optional>
#include <string_view>
#include <utility>

#include "exit_codes.hpp"
#include "maneuver_selection.hpp"
#include "option_checks.hpp"
#include "predict_command.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/output_directory.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/names.hpp"
#include "shipman/io/results_json.hpp"
#include "shipman/model/validate.hpp"
#include "shipman/pipeline.hpp"
#include "shipman/report/prediction_outputs.hpp"
#include "shipman/report/text_report.hpp"
#include "shipman/work_estimate.hpp"
#include "standard_output.hpp"
#include "study_command.hpp"

namespace shipman::cli {
namespace {

/// "20/20", "20/20/port", "10/10/starboard/600": rudder/heading[/first side[/duration s]].
/// The form only: the values are checked by validate() with the other maneuvers.
ZigzagSpec parse_zigzag(const std::string& text) {
  std::vector<std::string> parts{""};  // split at every '/', keeping empty fields ("20/20/")
  for (const char c : text)
    if (c == '/') parts.emplace_back();
    else parts.back().push_back(c);
  auto bad = [&](const std::string& why) {
    return InputError({{"", 0, "--zigzag", fmt::format("expected RUDDER/HEADING[/port|starboard[/DURATION]] in "
                                                       "degrees and seconds, e.g. 20/20 or 10/10/port/600; "
                                                       "found \"{}\" ({})", text, why)}});
  };
  if (parts.size() < 2 || parts.size() > 4) throw bad("wrong number of fields");
  ZigzagSpec z;
  for (const auto& part : parts)
    if (part.empty()) throw bad("empty field");
  const auto rudder = parse_number(parts[0]);
  if (!rudder) throw bad("rudder is not a number");
  const auto heading = parse_number(parts[1]);
  if (!heading) throw bad("heading is not a number");
  z.rudder = units::rad(*rudder);
  z.heading = units::rad(*heading);
  z.duration = 550;
  if (parts.size() >= 3) {
    if (parts[2] == "port") z.first_side = 1;
    else if (parts[2] == "starboard") z.first_side = -1;
    else throw bad("first side must be port or starboard");
  }
  if (parts.size() == 4) {
    const auto duration = parse_number(parts[3]);
    if (!duration) throw bad("duration is not a number");
    z.duration = *duration;
  }
  return z;
}

/// The option of `predict` that sets the value of a validate() key ("maneuvers.zigzag[1]
/// .rudder_deg" -> "--zigzag"); the key itself when no option does.
std::string cli_option(const std::string& key) {
  static constexpr std::pair<std::string_view, std::string_view> kOptions[] = {
      {"maneuvers.turning_parameter_rudder_deg", "--turning-rudders"},
      {"maneuvers.turning_circle_rudder_deg", "--turning-circle"},
      {"maneuvers.pull_out_rudder_deg", "--pull-out"},
      {"maneuvers.zigzag", "--zigzag"},
      {"maneuvers.spiral.dsmd_deg", "--spiral-dsmd"},
      {"maneuvers.spiral.dsm_deg", "--spiral-dsm"},
      {"maneuvers.spiral.max_step_time_s", "--spiral-max-step-time"},
      {"maneuvers.reverse_spiral", "--reverse-spiral"},
      {"options.step_s", "--step"},
      {"options.rtol", "--rtol"},
      {"options.max_step_s", "--max-step"},
      {"options.history_interval_s", "--history-interval"},
  };
  for (const auto& [k, option] : kOptions)
    if (key.compare(0, k.size(), k) == 0) return std::string(option);
  return key;
}

/// validate()'s problems named by the option that gave the value; a zig-zag's by the
/// field of the --zigzag text it came from.
void name_by_option(std::vector<InputProblem>& problems, const PredictArgs& a) {
  for (InputProblem& q : problems) {
    const std::string option = cli_option(q.key);
    if (option == "--zigzag" && !a.zigzags.empty()) {  // "maneuvers.zigzag[I].FIELD"
      const std::size_t i = std::stoul(q.key.substr(q.key.find('[') + 1));
      const std::string field = q.key.substr(q.key.rfind('.') + 1);
      const std::string name = field == "rudder_deg" ? "RUDDER" : field == "heading_deg" ? "HEADING"
                             : field == "duration_s" ? "DURATION" : field;
      q.message = fmt::format("{}: {} (in \"{}\")", name, q.message, a.zigzags.at(i));
    }
    q.key = option;
  }
}

/// The bounds of docs/cli.md "Work and memory bounds", before anything runs: refuses what
/// cannot fit in memory (exit 1, naming the option to change); warns when the outputs could
/// exceed the disk's free space, and above 1 GB of either.
void check_work(const ShipData& ship, const PredictionSpec& spec, PredictionOptions& options,
                const std::string& output_dir) {
  options.memory_limit_bytes = memory_limit_bytes();
  const WorkEstimate work = estimate_work(spec, options, linear_turn_rate(ship));
  if (std::string why = work_problem(work, options.memory_limit_bytes); !why.empty()) {
    const bool small_step = options.integrator.kind == IntegratorKind::Classic && options.integrator.classic_step < 1;
    const std::string key = small_step ? "options.step_s" : work.dominant_key;
    throw InputError({{"", 0, cli_option(key) == key ? key : cli_option(key), std::move(why)}});
  }
  if (work.memory_bytes > kWarnMemoryBytes)
    std::cerr << fmt::format("shipman: warning: the histories could take up to {} of memory ({:.3g} s simulated, "
                             "mostly {})\n", byte_text(work.memory_bytes), work.simulated_time, work.dominant);
  if (output_dir.empty()) return;
  // The estimate is an upper bound (turns at a quarter of the linear yaw rate, or to their
  // time limit), often several times the real size, and the set is written whole or not at all: a disk that fills fails the run
  // with exit 3 and keeps the previous set. So a warning here, not a refusal.
  if (const auto free = free_bytes(output_dir); free && work.output_bytes > *free)
    std::cerr << fmt::format("shipman: warning: {}: the outputs could take up to {} and the disk has {} free; if it "
                             "fills, the run fails (exit 3) and the previous outputs stay as they were\n",
                             output_dir, byte_text(work.output_bytes), byte_text(*free));
  else if (work.output_bytes > kWarnOutputBytes)
    std::cerr << fmt::format("shipman: warning: the outputs in {}/ could take up to {}\n", output_dir,
                             byte_text(work.output_bytes));
}

/// The prediction options the integrator and report options give (the interpolation is
/// the request's, as it overrides the ship file's).
PredictionOptions options_of(const PredictArgs& a) {
  PredictionOptions options = a.classic ? classic_1965_options() : PredictionOptions{};
  if (!a.integrator.empty()) options.integrator.kind = *parse_name<IntegratorKind>(a.integrator);
  options.integrator.classic_step = a.step;
  if (!a.classic || !a.integrator.empty()) {
    options.integrator.rel_tol = a.rel_tol;
    options.integrator.abs_tol = a.rel_tol;
  }
  options.integrator.max_step = a.max_step;
  if (!a.initial_rudder.empty()) options.initial_rudder = *parse_name<InitialRudder>(a.initial_rudder);
  if (!a.printed_distances.empty()) options.printed_distances = *parse_name<PrintedDistances>(a.printed_distances);
  if (!a.plot_convention.empty()) options.plot_convention = *parse_name<PlotConvention>(a.plot_convention);
  if (!a.history_interval.empty()) {  // the form is checked by its validator; the value by validate()
    options.history.interval = a.history_interval == "step" ? 0.0 : std::stod(a.history_interval);
    options.history.reverse_spiral_interval = options.history.interval;
  }
  return options;
}

/// --spiral-dsm, --spiral-dsmd and --spiral-max-step-time over the spec's spiral (or the
/// 1965 one).
void set_spiral(PredictionSpec& spec, const PredictArgs& a) {
  SpiralSpec s = spec.spiral.value_or(standard_1965_spec().spiral.value());
  if (!a.spiral_dsm.empty()) {
    if (a.spiral_dsm.size() != 4)
      throw InputError({{"", 0, "--spiral-dsm", fmt::format("expected 4 angles DSM1..DSM4, found {}", a.spiral_dsm.size())}});
    for (std::size_t i = 0; i < 4; ++i) s.dsm[i] = units::rad(a.spiral_dsm[i]);
  }
  if (!a.spiral_dsmd.empty()) {
    if (a.spiral_dsmd.size() != 3)
      throw InputError({{"", 0, "--spiral-dsmd", fmt::format("expected 3 steps DSMD1..DSMD3, found {}", a.spiral_dsmd.size())}});
    for (std::size_t i = 0; i < 3; ++i) s.dsmd[i] = units::rad(a.spiral_dsmd[i]);
  }
  if (a.spiral_max_step_time > 0) s.max_step_time = a.spiral_max_step_time;
  spec.spiral = s;
}

/// --reverse-spiral FROM,TO,STEP over the spec's reverse spiral.
void set_reverse_spiral(PredictionSpec& spec, const std::vector<double>& r) {
  if (r.size() != 3 || !yaw_rate_sweep_problem(r[0], r[1], r[2]).empty())
    throw InputError({{"", 0, "--reverse-spiral",
                       fmt::format("expected FROM,TO,STEP in deg/s with STEP > 0 and at most 1000 steps, e.g. "
                                   "-0.6,0.6,0.05; found {}", fmt::join(r, ","))}});
  ReverseSpiralSpec reverse = spec.reverse_spiral.value_or(ReverseSpiralSpec{});
  reverse.yaw_rates = yaw_rate_sweep(r[0], r[1], r[2]);
  spec.reverse_spiral = reverse;
}

/// The maneuver options over the ship file's maneuvers: each replaces its family's values,
/// --maneuvers keeps the families it names, each --no-* flag removes one (docs/cli.md).
void adjust_spec(PredictionSpec& spec, const PredictArgs& a) {
  const auto radians = [](const std::vector<double>& degrees, bool magnitude) {
    std::vector<double> out;
    for (double d : degrees) out.push_back(units::rad(magnitude ? std::abs(d) : d));
    return out;
  };
  if (!a.turning_rudders.empty()) spec.turning_parameter_rudders = radians(a.turning_rudders, true);
  if (!a.turning_circles.empty()) spec.turning_circle_rudders = radians(a.turning_circles, false);
  if (!a.zigzags.empty()) {
    spec.zigzags.clear();
    for (const auto& z : a.zigzags) spec.zigzags.push_back(parse_zigzag(z));
  }
  if (!a.no_spiral && (!a.spiral_dsm.empty() || !a.spiral_dsmd.empty() || a.spiral_max_step_time > 0))
    set_spiral(spec, a);
  if (a.no_spiral) spec.spiral.reset();
  if (a.no_imo) spec.imo = false;
  if (!a.pull_outs.empty()) spec.pull_out_rudders = radians(a.pull_outs, false);
  if (!a.reverse_spiral.empty()) set_reverse_spiral(spec, a.reverse_spiral);
  if (a.no_reverse_spiral) spec.reverse_spiral.reset();
  if (a.no_pull_out) spec.pull_out_rudders.clear();
  if (a.no_stopping) spec.crash_stop = false;
  if (!a.maneuvers.empty()) select_maneuver_families(spec, a.maneuvers);
  if (a.imo_only) {
    spec = PredictionSpec{};
    spec.imo = true;
  }
}

/// -o DIR: the output set, and the list of what was written (unless --quiet).
void write_outputs(const Prediction& p, OutputDirectory& out, const PredictArgs& a) {
  const WrittenOutputs written = write_prediction_outputs(p, out, {.plots = !a.no_plots});
  if (a.quiet) return;
  std::cerr << fmt::format("shipman: wrote {} files to {}/:", written.text.size() + written.plots.size(),
                           a.output_dir);
  for (const auto& f : written.text) std::cerr << " " << f.filename().string();
  if (!a.no_plots) std::cerr << " report.html; plots (.svg .png .pdf):";
  for (const auto& f : written.plots)
    if (f.extension() == ".svg") std::cerr << " " << f.stem().string();
  std::cerr << "\n";
}

}  // namespace

int run_predict(const PredictArgs& a) {
  PredictionRequest request;
  request.ship_file = a.ship_file;
  for (const auto& s : a.settings) request.settings.push_back(parse_setting(s, "--set"));
  request.options = options_of(a);
  if (!a.interpolation.empty()) request.interpolation = *parse_name<Interpolation>(a.interpolation);
  request.adjust_spec = [&a](PredictionSpec& spec) { adjust_spec(spec, a); };
  request.name_problems = [&a](std::vector<InputProblem>& problems) { name_by_option(problems, a); };
  request.on_warning = [](const std::string& w) { std::cerr << "shipman: warning: " << w << "\n"; };
  // Checked and locked before the computing, so that a refusal comes at once and a second
  // run into the same directory is refused (docs/faults.md).
  std::optional<OutputDirectory> out;
  request.before_predict = [&](const ShipFile& file, const PredictionSpec& spec, PredictionOptions& options) {
    check_work(file.ship, spec, options, a.output_dir);
    if (!a.output_dir.empty() && !a.imo_only) out.emplace(a.output_dir, "predict");
  };
  const Prediction p = run_prediction(request);
  const bool failed = !failed_runs(p).empty();
  if (a.imo_only) {  // the spec held the IMO maneuvers only
    print(a.json ? imo_json(*p.imo).dump(2) + "\n"
                 : fmt::format("{}\n{}\n\n{}", p.ship.title, std::string(p.ship.title.size(), '='),
                               imo_table(*p.imo, p.ship.display.imperial)));
    return failed ? kManeuverFailed : kOk;
  }
  if (out) write_outputs(p, *out, a);
  else print(a.json ? results_json(p).dump(2) + "\n" : text_report(p));
  if (failed) {
    std::cerr << "shipman: some maneuvers failed (see the warnings above); their results are marked failed\n";
    return kManeuverFailed;
  }
  return kOk;
}

}  // namespace shipman::cli
