// shipman: command-line front end. Parses arguments, calls the library, maps errors to
// messages and exit codes (in one place: main). Holds no physics.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <optional>
#include <sstream>

#include "shipman/core/errors.hpp"
#include "heap_tuning.hpp"
#include "shipman/core/output_directory.hpp"
#include "shipman/core/provenance.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/names.hpp"
#include "shipman/io/results_json.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/io/ship_overrides.hpp"
#include "shipman/model/validate.hpp"
#include "shipman/prediction.hpp"
#include "shipman/report/prediction_outputs.hpp"
#include "shipman/report/text_report.hpp"
#include "shipman/work_estimate.hpp"
#include "standard_output.hpp"
#include "did_you_mean.hpp"
#include "maneuver_selection.hpp"
#include "study_command.hpp"

namespace {

using namespace shipman;

enum ExitCode { kOk = 0, kInputError = 1, kUsage = 2, kOutputError = 3, kManeuverFailed = 4, kInternal = 70 };

struct PredictArgs {
  std::string ship_file;
  std::vector<std::string> settings;   ///< --set KEY=VALUE, in order
  std::vector<std::string> maneuvers;  ///< --maneuvers NAME,...; empty: every family the spec has
  std::string output_dir;
  bool classic = false;
  std::string integrator;
  double step = 1.0;
  double rel_tol = 1e-9;
  double max_step = 5.0;
  std::string interpolation;
  std::string initial_rudder;
  std::string printed_distances;
  std::string history_interval;        ///< "" (default), "step" or seconds
  std::string plot_convention;
  std::vector<double> turning_rudders;
  std::vector<double> turning_circles;
  std::vector<std::string> zigzags;
  std::vector<double> spiral_dsm, spiral_dsmd;
  double spiral_max_step_time = 0;
  bool no_spiral = false;
  bool no_imo = false;
  std::vector<double> pull_outs;
  std::vector<double> reverse_spiral;  ///< FROM,TO,STEP [deg/s]
  bool no_reverse_spiral = false;
  bool no_pull_out = false;
  bool no_stopping = false;
  bool no_plots = false;
  bool imo_only = false;               ///< `shipman imo`: the IMO maneuvers and table only
  bool json = false;
  bool quiet = false;
};

/// The whole of `text` as a number (strtod: "1e-320" is a number, "1e400" is inf, left to
/// the finite checks); nothing when it is not a number.
std::optional<double> parse_number(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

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

/// The bounds of docs/cli.md "Work and memory bounds", before anything runs: refuses what
/// cannot fit in memory (exit 1, naming the option to change); warns when the outputs could
/// exceed the disk's free space, and above 1 GB of either.
void check_work(const ShipData& ship, const PredictionSpec& spec, PredictionOptions& options,
                const std::string& output_dir) {
  options.memory_limit_bytes = cli::memory_limit_bytes();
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
  if (const auto free = cli::free_bytes(output_dir); free && work.output_bytes > *free)
    std::cerr << fmt::format("shipman: warning: {}: the outputs could take up to {} and the disk has {} free; if it "
                             "fills, the run fails (exit 3) and the previous outputs stay as they were\n",
                             output_dir, byte_text(work.output_bytes), byte_text(*free));
  else if (work.output_bytes > kWarnOutputBytes)
    std::cerr << fmt::format("shipman: warning: the outputs in {}/ could take up to {}\n", output_dir,
                             byte_text(work.output_bytes));
}

int run_predict(const PredictArgs& a) {
  std::vector<ShipSetting> settings;
  for (const auto& s : a.settings) settings.push_back(parse_setting(s, "--set"));
  ShipFile file = load_ship_file(a.ship_file, settings, "--set");
  for (const auto& w : file.warnings) std::cerr << "shipman: warning: " << w << "\n";

  PredictionOptions options = a.classic ? classic_1965_options() : PredictionOptions{};
  if (!a.integrator.empty()) options.integrator.kind = *parse_name<IntegratorKind>(a.integrator);
  options.integrator.classic_step = a.step;
  if (!a.classic || !a.integrator.empty()) {
    options.integrator.rel_tol = a.rel_tol;
    options.integrator.abs_tol = a.rel_tol;
  }
  options.integrator.max_step = a.max_step;
  if (file.interpolation) options.interpolation = *file.interpolation;
  if (!a.interpolation.empty()) options.interpolation = *parse_name<Interpolation>(a.interpolation);
  if (!a.initial_rudder.empty()) options.initial_rudder = *parse_name<InitialRudder>(a.initial_rudder);
  if (!a.printed_distances.empty()) options.printed_distances = *parse_name<PrintedDistances>(a.printed_distances);
  if (!a.plot_convention.empty()) options.plot_convention = *parse_name<PlotConvention>(a.plot_convention);
  if (!a.history_interval.empty()) {  // the form is checked by its validator; the value by validate()
    options.history.interval = a.history_interval == "step" ? 0.0 : std::stod(a.history_interval);
    options.history.reverse_spiral_interval = options.history.interval;
  }
  apply_option_settings(options, settings, "--set");  // options.NAME: after the options above
  if (std::vector<InputProblem> problems = validate(options); !problems.empty()) {
    for (InputProblem& q : problems) q.key = cli_option(q.key);
    throw InputError(problems);
  }

  PredictionSpec spec = file.maneuvers;
  if (!a.turning_rudders.empty()) {
    spec.turning_parameter_rudders.clear();
    for (double d : a.turning_rudders) spec.turning_parameter_rudders.push_back(units::rad(std::abs(d)));
  }
  if (!a.turning_circles.empty()) {
    spec.turning_circle_rudders.clear();
    for (double d : a.turning_circles) spec.turning_circle_rudders.push_back(units::rad(d));
  }
  if (!a.zigzags.empty()) {
    spec.zigzags.clear();
    for (const auto& z : a.zigzags) spec.zigzags.push_back(parse_zigzag(z));
  }
  if (!a.no_spiral && (!a.spiral_dsm.empty() || !a.spiral_dsmd.empty() || a.spiral_max_step_time > 0)) {
    SpiralSpec s = spec.spiral.value_or(standard_1965_spec().spiral.value());
    if (!a.spiral_dsm.empty()) {
      if (a.spiral_dsm.size() != 4)
        throw InputError({{"", 0, "--spiral-dsm", fmt::format("expected 4 angles DSM1..DSM4, found {}", a.spiral_dsm.size())}});
      for (std::size_t i = 0; i < 4; ++i) {
        s.dsm[i] = units::rad(a.spiral_dsm[i]);
      }
    }
    if (!a.spiral_dsmd.empty()) {
      if (a.spiral_dsmd.size() != 3)
        throw InputError({{"", 0, "--spiral-dsmd", fmt::format("expected 3 steps DSMD1..DSMD3, found {}", a.spiral_dsmd.size())}});
      for (std::size_t i = 0; i < 3; ++i) {
        s.dsmd[i] = units::rad(a.spiral_dsmd[i]);
      }
    }
    if (a.spiral_max_step_time > 0) s.max_step_time = a.spiral_max_step_time;
    spec.spiral = s;
  }
  if (a.no_spiral) spec.spiral.reset();
  if (a.no_imo) spec.imo = false;
  if (!a.pull_outs.empty()) {
    spec.pull_out_rudders.clear();
    for (double d : a.pull_outs) spec.pull_out_rudders.push_back(units::rad(d));
  }
  if (!a.reverse_spiral.empty()) {
    const auto& r = a.reverse_spiral;
    if (r.size() != 3 || !yaw_rate_sweep_problem(r[0], r[1], r[2]).empty())
      throw InputError({{"", 0, "--reverse-spiral",
                         fmt::format("expected FROM,TO,STEP in deg/s with STEP > 0 and at most 1000 steps, e.g. "
                                     "-0.6,0.6,0.05; found {}", fmt::join(r, ","))}});
    ReverseSpiralSpec reverse = spec.reverse_spiral.value_or(ReverseSpiralSpec{});
    reverse.yaw_rates = yaw_rate_sweep(r[0], r[1], r[2]);
    spec.reverse_spiral = reverse;
  }
  if (a.no_reverse_spiral) spec.reverse_spiral.reset();
  if (a.no_pull_out) spec.pull_out_rudders.clear();
  if (a.no_stopping) spec.crash_stop = false;
  if (!a.maneuvers.empty()) cli::select_maneuver_families(spec, a.maneuvers);
  if (a.imo_only) {
    spec = PredictionSpec{};
    spec.imo = true;
  }
  // The maneuvers as the options left them, checked by the library, named by option.
  std::vector<InputProblem> problems = validate(spec, file.ship);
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
  if (!problems.empty()) throw InputError(problems);
  check_work(file.ship, spec, options, a.output_dir);

  // Checked and locked before the computing, so that a refusal comes at once and a second
  // run into the same directory is refused (docs/faults.md).
  std::optional<OutputDirectory> out;
  if (!a.output_dir.empty() && !a.imo_only) out.emplace(a.output_dir, "predict");
  Prediction p = [&] {
    try {
      return predict(file.ship, spec, options, a.ship_file, file.key_lines);
    } catch (const InputError& e) {
      throw with_lines(e, file);
    }
  }();
  p.provenance.input_sha256 = file.sha256;
  for (auto& w : p.warnings)  // a warning about a value given by --set names the option, not the file
    for (const auto& [key, option] : file.set_keys)
      if (const std::string at = a.ship_file + ": " + key + ": "; w.compare(0, at.size(), at) == 0)
        w = option + ": " + w.substr(a.ship_file.size() + 2);
  for (const auto& w : p.warnings) std::cerr << "shipman: warning: " << w << "\n";
  p.warnings.insert(p.warnings.begin(), file.warnings.begin(), file.warnings.end());
  const bool failed = !failed_runs(p).empty();
  if (a.imo_only) {  // the spec held the IMO maneuvers only
    cli::print(a.json ? imo_json(*p.imo).dump(2) + "\n"
                      : fmt::format("{}\n{}\n\n{}", p.ship.title, std::string(p.ship.title.size(), '='),
                                    imo_table(*p.imo, p.ship.display.imperial)));
    return failed ? kManeuverFailed : kOk;
  }
  if (a.output_dir.empty()) {
    cli::print(a.json ? results_json(p).dump(2) + "\n" : text_report(p));
  } else {
    const WrittenOutputs written = write_prediction_outputs(p, *out, {.plots = !a.no_plots});
    if (!a.quiet) {
      std::cerr << fmt::format("shipman: wrote {} files to {}/:", written.text.size() + written.plots.size(),
                               a.output_dir);
      for (const auto& f : written.text) std::cerr << " " << f.filename().string();
      if (!a.no_plots) std::cerr << " report.html; plots (.svg .png .pdf):";
      for (const auto& f : written.plots)
        if (f.extension() == ".svg") std::cerr << " " << f.stem().string();
      std::cerr << "\n";
    }
  }
  if (failed) {
    std::cerr << "shipman: some maneuvers failed (see the warnings above); their results are marked failed\n";
    return kManeuverFailed;
  }
  return kOk;
}

int run_check(const std::string& path) {
  const ShipFile file = load_ship_file(path);
  for (const auto& w : file.warnings) std::cerr << "shipman: warning: " << w << "\n";
  // The X fit, the stability, the forces over plausible states, and a short trial (a turn
  // each way and a zig-zag): catches what only the data show, and a ship that will diverge.
  Prediction p;
  try {
    p = predict(file.ship, trial_spec(file.ship), PredictionOptions{}, path, file.key_lines);
    std::vector<InputProblem> forces = force_problems(prediction_model(p), file.ship.steering.max_angle);
    for (InputProblem& q : forces) q.file = path;
    if (!forces.empty()) throw InputError(forces);
  } catch (const InputError& e) {
    throw with_lines(e, file);
  }
  for (const auto& w : p.warnings) std::cerr << "shipman: warning: " << w << "\n";
  if (!failed_runs(p).empty()) {
    std::cerr << fmt::format("shipman: {}: the ship will diverge: its trial maneuvers failed (see above)\n", path);
    return kManeuverFailed;
  }
  // How the surge force is made (docs/ship-file.md, [propulsion]; an MMG ship: its propeller).
  const HullModel hull = prediction_model(p);
  const std::string surge = hull.mmg() ? fmt::format("MMG model, self-propulsion n_P = {:.4g} rev/s ({})",
                                                     hull.mmg()->revolutions(),
                                                     hull.mmg()->self_propulsion().solved ? "solved for X = 0 at u0"
                                                                                          : "given")
                            : file.ship.propulsion ? "with X fit"
                            : file.ship.forms.thrust_polynomial
                                ? fmt::format("thrust polynomial at n0 = {:.4g} rev/s", prediction_model(p).approach_revolutions())
                                : "without X fit";
  cli::print(fmt::format("{}: OK: \"{}\", L = {:.2f} m, u0 = {:.2f} kn, {}\n", path, file.ship.title,
                         file.ship.particulars.length_between_perpendiculars, file.ship.approach_speed / units::kKnot,
                         surge));
  return kOk;
}

}  // namespace

/// The first option of `cmd` that the run would ignore, as a message ("" when none): the
/// outputs' options without -o, --json with -o, and the other integrator's settings.
static std::string ignored_options(const CLI::App& cmd, const PredictArgs& a) {
  const auto given = [&](const char* name) { return cmd.get_option_no_throw(name) && cmd.count(name) > 0; };
  if (a.imo_only) {
    if (a.classic && a.integrator.empty())
      for (const char* name : {"--rtol", "--max-step"})
        if (given(name)) return fmt::format("{}: has no effect with --classic (the classic integrator has a fixed step)", name);
    return {};
  }
  if (a.output_dir.empty()) {
    for (const char* name : {"--no-plots", "--plot-convention"})
      if (given(name)) return fmt::format("{}: only with -o DIR (the plots are written there)", name);
  } else if (a.json) {
    return "--json: prints results.json to standard output, so only without -o (DIR receives results.json)";
  }
  const bool classic = a.integrator.empty() ? a.classic : a.integrator == "classic";
  if (classic) {
    for (const char* name : {"--rtol", "--max-step"})
      if (given(name)) return fmt::format("{}: has no effect with the classic integrator (a fixed step: --step)", name);
  } else if (given("--step")) {
    return "--step: has no effect with the adaptive integrator (--rtol, --max-step); add --classic or "
           "--integrator classic";
  }
  return {};
}

/// A CLI11 validator from one of the library's option bounds (shipman/model/validate.hpp),
/// so that `--step` and a study's `options.step_s` are held to the same bounds. (CLI11's
/// Range would print its bounds with %f, 1e-14 as 0.000000.)
static CLI::Validator bounds_validator(std::string (*problem)(double), std::string description) {
  return CLI::Validator(
      [problem](std::string& text) -> std::string {
        const auto v = parse_number(text);
        if (!v) return "expected a number, found \"" + text + "\"";
        if (const std::string why = problem(*v); !why.empty()) return why.substr(0, why.rfind(", found ")) + ", found " + text;
        return {};
      },
      std::move(description));
}
/// Every number of an option is finite: "nan", "inf" and 1e400 are refused where they are
/// read, before any default or --no-... flag could hide them.
static const CLI::Validator kFinite(
    [](std::string& text) -> std::string {
      const auto v = parse_number(text);
      if (!v) return "expected a number, found \"" + text + "\"";
      if (!std::isfinite(*v)) return "expected a finite number, found " + text;
      return {};
    },
    "FINITE");
/// A finite number above 0 (CLI11's PositiveNumber would print its range with the largest
/// double written out in 309 digits).
static const CLI::Validator kPositiveFinite(
    [](std::string& text) -> std::string {
      if (std::string why = kFinite(text); !why.empty()) return why;
      if (!(std::stod(text) > 0)) return "expected a number above 0, found " + text;
      return {};
    },
    "POSITIVE");
static const CLI::Validator kToleranceRange = bounds_validator(shipman::tolerance_problem, "1e-14..1e-2");
static const CLI::Validator kStepRange = bounds_validator(shipman::classic_step_problem, "1e-6..100");
static const CLI::Validator kHistoryInterval(
    [](std::string& text) -> std::string {
      if (text == "step") return {};
      double v = 0;
      try {
        std::size_t used = 0;
        v = std::stod(text, &used);
        if (used != text.size()) throw std::invalid_argument(text);
      } catch (const std::exception&) {
        return "expected a number of seconds or \"step\", found \"" + text + "\"";
      }
      if (v == 0) return "expected a number of seconds or \"step\" (for every step), found " + text;
      if (const std::string why = shipman::history_interval_problem(v, {}); !why.empty())
        return why.substr(0, why.rfind(", found ")) + ", found " + text;
      return {};
    },
    "S|step");
static const CLI::Validator kMaxStepRange = bounds_validator(shipman::max_step_problem, "1e-6..1e4");

/// `--set KEY=VALUE` of `predict` and `imo` (shipman/io/ship_overrides.hpp): the form here,
/// the value by the ship-file loader.
static const CLI::Validator kSettingCheck(
    [](std::string& text) -> std::string {
      try {
        (void)shipman::parse_setting(text, "--set");
        return {};
      } catch (const shipman::InputError& e) {
        return e.problems().front().message;
      }
    },
    "KEY=VALUE");
static const char* const kSetHelp =
    "Set a ship-file value, KEY=VALUE, as a study case's set does (docs/study.md section 2): e.g. "
    "coefficients.NRDOT=92.7, approach.speed=\"20 kn\", maneuvers.zigzag[0].rudder_deg=10; options.NAME "
    "sets a prediction option (a study's [options]). Checked as in the ship file; repeatable";

static int run(int argc, char** argv);

int main(int argc, char** argv) { return shipman::cli::finish_standard_output(run(argc, argv)); }

static int run(int argc, char** argv) {
  shipman::back_heap_with_huge_pages();  // a short run spends less in page faults (bench/README.md)
  CLI::App app{"shipman - prediction of the standard maneuvers of surface ships\n"
               "(turning circle, zig-zag, spiral, pull-out, crash stop) from the nonlinear\n"
               "Abkowitz model or the MMG model, and the IMO criteria (MSC.137(76));\n"
               "the successor of DTMB program XPMC (Strom-Tejsen, 1965)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "shipman " + std::string(shipman::shipman_version()));
  shipman::record_command_line(shipman::command_line_of(argc, argv));

  PredictArgs a;
  auto* predict_cmd = app.add_subcommand("predict", "Predict the standard maneuvers of a ship and print the report");
  predict_cmd->footer(
      "Without -o the text report goes to standard output. With -o DIR, DIR receives report.txt,\n"
      "results.json (docs/results.md), CSV time histories, the plots as SVG, PNG and PDF, and\n"
      "report.html: all of it on one page, plots inlined (docs/plots.md).\n"
      "The maneuvers come from the ship file's [maneuvers] section (or the 1965 standard set) as\n"
      "--set leaves it; each maneuver option above replaces its family's values; --maneuvers keeps\n"
      "only the families it names, and each --no-* flag removes one (docs/cli.md).\n"
      "A run whose histories could take more than SHIPMAN_MEMORY_LIMIT_GB (default 8) is refused\n"
      "before it starts; outputs that may not fit on the disk are warned about (docs/cli.md).\n"
      "Exit codes: 0 ok, 1 bad input, 2 bad usage, 3 cannot write output, 4 a maneuver failed.");
  predict_cmd->add_option("ship", a.ship_file, "Ship file (TOML, docs/ship-file.md)")->required()->check(CLI::ExistingFile);
  predict_cmd->add_option("--set", a.settings, kSetHelp)->check(kSettingCheck);
  predict_cmd->add_option("--maneuvers", a.maneuvers,
                          "Run only these maneuvers, NAME[,NAME...]: " + shipman::cli::maneuver_families_help() +
                              "; a family named but absent from the ship file runs its 1965 standard set")
      ->delimiter(',');
  predict_cmd->add_option("-o,--output", a.output_dir,
                          "Directory for report.txt, results.json, CSV histories, plots and report.html; "
                          "replaced as a whole (new, empty or an earlier output set: docs/faults.md)");
  predict_cmd->add_flag("--classic", a.classic,
                        "Reproduce the 1965 program: semi-implicit Euler with dt = 1 s, events at the step "
                        "reached, page-4 distances truncated as XPMC printed them");
  predict_cmd->add_option("--integrator", a.integrator, "adaptive (default) or classic")
      ->check(CLI::IsMember(shipman::names_of<shipman::IntegratorKind>()));
  predict_cmd->add_option("--step", a.step, "Classic integrator step [s]")->check(kStepRange)->default_val(1.0);
  predict_cmd->add_option("--rtol", a.rel_tol, "Adaptive integrator error tolerance (relative and absolute)")
      ->check(kToleranceRange)->default_val(1e-9);
  predict_cmd->add_option("--max-step", a.max_step, "Adaptive integrator largest step [s]")
      ->check(kMaxStepRange)->default_val(5.0);
  predict_cmd->add_option("--interpolation", a.interpolation, "Open-water curve reading for the X fit")
      ->check(CLI::IsMember(shipman::names_of<shipman::Interpolation>()));
  predict_cmd->add_option("--initial-rudder", a.initial_rudder,
                          "The neutral-rudder start (--classic): exact (default), the computed neutral angle; "
                          "rounded, that angle rounded to 0.1 deg as the 1965 report printed it (this start "
                          "in any mode)")
      ->check(CLI::IsMember(shipman::names_of<shipman::InitialRudder>()));
  predict_cmd->add_option("--printed-distances", a.printed_distances,
                          "Page-4 distances in the reports: rounded (default) or truncated toward zero as XPMC "
                          "printed them (default with --classic)")
      ->check(CLI::IsMember(shipman::names_of<shipman::PrintedDistances>()));
  predict_cmd->add_option("--history-interval", a.history_interval,
                          "CSV and results.json histories: one sample every S seconds (with --classic a whole "
                          "number of steps), or \"step\" for every integrator step; default every step, the "
                          "reverse spiral every 1 s")
      ->check(kHistoryInterval);
  predict_cmd->add_option("--plot-convention", a.plot_convention,
                          "Signs on the plots: internal (default; rudder + to port, heading + to starboard) or "
                          "starboard-positive (rudder + to starboard too); the files keep the internal signs")
      ->check(CLI::IsMember(shipman::names_of<shipman::PlotConvention>()));
  predict_cmd->add_option("--turning-rudders", a.turning_rudders,
                          "Rudder angles [deg] of the turning-parameter table, each run to port and starboard")
      ->check(kFinite)->delimiter(',');
  predict_cmd->add_option("--turning-circle", a.turning_circles,
                          "Rudder angles [deg, port +] whose turning-circle history is printed")->check(kFinite)->delimiter(',');
  predict_cmd->add_option("--zigzag", a.zigzags,
                          "Zig-zag RUDDER/HEADING[/port|starboard[/DURATION]] in deg and s, e.g. 20/20 or "
                          "10/10/port/600 (repeatable; first order to starboard by default)");
  predict_cmd->add_option("--spiral-dsm", a.spiral_dsm, "Spiral DSM1..DSM4 [deg], e.g. 25,10,-10,-25")->check(kFinite)->delimiter(',');
  predict_cmd->add_option("--spiral-dsmd", a.spiral_dsmd, "Spiral steps DSMD1..DSMD3 [deg], e.g. 5,1,5")->check(kFinite)->delimiter(',');
  predict_cmd->add_option("--spiral-max-step-time", a.spiral_max_step_time,
                          "Limit the time of each spiral step [s] (the report's sloped loop)")
      ->check(kPositiveFinite);
  predict_cmd->add_flag("--no-spiral", a.no_spiral, "Do not run the spiral");
  predict_cmd->add_flag("--no-imo", a.no_imo, "Do not run the IMO maneuvers and assessment (docs/imo.md)");
  predict_cmd->add_option("--pull-out", a.pull_outs,
                          "Pull-out tests from these rudder angles [deg, port +], e.g. 20,-20")->check(kFinite)->delimiter(',');
  predict_cmd->add_option("--reverse-spiral", a.reverse_spiral,
                          "Reverse spiral over commanded yaw rates FROM,TO,STEP [deg/s, starboard +], e.g. -0.6,0.6,0.05")
      ->check(kFinite)->delimiter(',')->expected(3);
  predict_cmd->add_flag("--no-reverse-spiral", a.no_reverse_spiral, "Do not run the reverse spiral");
  predict_cmd->add_flag("--no-pull-out", a.no_pull_out, "Do not run the pull-out tests");
  predict_cmd->add_flag("--no-stopping", a.no_stopping, "Do not run the crash stop (docs/stopping.md)");
  predict_cmd->add_flag("--no-plots", a.no_plots, "With -o: write the text, JSON and CSV outputs only, no plots or report.html");
  predict_cmd->add_flag("--json", a.json, "Without -o: print results.json instead of the report");
  predict_cmd->add_flag("-q,--quiet", a.quiet, "Do not list the files written");
  predict_cmd->parse_complete_callback([&a, predict_cmd] {
    if (a.maneuvers.empty()) return;
    const std::string why = shipman::cli::maneuver_selection_problem(
        a.maneuvers, [&](std::string_view option) { return predict_cmd->count(std::string(option)) > 0; });
    if (!why.empty()) throw CLI::ValidationError("--maneuvers", why);
  });

  PredictArgs imo_args;
  imo_args.imo_only = true;
  auto* imo_cmd = app.add_subcommand("imo", "Assess the IMO manoeuvrability criteria (MSC.137(76)) and print the table");
  imo_cmd->footer(
      "Runs, at the approach speed: the 35 deg (or maximum) turn to port and starboard, the 10 deg\n"
      "initial-turning test to either side, and the 10/10 and 20/20 zig-zags started to either side;\n"
      "prints each criterion's value, limit, margin and verdict (definitions: docs/imo.md).\n"
      "Stopping ability is reported as not assessed (no astern-thrust model).\n"
      "Exit codes: 0 assessed (whatever the verdict), 1 bad input, 2 bad usage, 3 cannot write output,\n"
      "4 a maneuver failed.");
  imo_cmd->add_option("ship", imo_args.ship_file, "Ship file (TOML, docs/ship-file.md)")->required()->check(CLI::ExistingFile);
  imo_cmd->add_option("--set", imo_args.settings, kSetHelp)->check(kSettingCheck);
  imo_cmd->add_flag("--classic", imo_args.classic, "Use the 1965 integrator (semi-implicit Euler, dt = 1 s)");
  imo_cmd->add_option("--rtol", imo_args.rel_tol, "Adaptive integrator error tolerance")
      ->check(kToleranceRange)->default_val(1e-9);
  imo_cmd->add_option("--max-step", imo_args.max_step, "Adaptive integrator largest step [s]")
      ->check(kMaxStepRange)->default_val(5.0);
  imo_cmd->add_flag("--json", imo_args.json, "Print the results.json \"imo\" section instead of the table");

  std::string check_file;
  auto* check_cmd = app.add_subcommand("check", "Validate a ship file and print a one-line summary");
  check_cmd->add_option("ship", check_file, "Ship file (TOML)")->required()->check(CLI::ExistingFile);
  check_cmd->footer(
      "Also tests whether the ship will diverge: the forces over a grid of plausible states must stay\n"
      "finite and bounded (else exit 1, naming the coefficients and their lines), and a short trial\n"
      "(a 35 deg turn each way, the 20/20 zig-zag) must not diverge (else exit 4). docs/cli.md.");
  const shipman::cli::StudyCommands study_commands(app);  // `study` and `merge` (docs/study.md)

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    if (code != 0) std::cerr << shipman::cli::usage_suggestions(app, argc, argv);
    return code == 0 ? kOk : kUsage;
  }
  // An option the run would ignore is a usage error, never a silent choice.
  for (auto [cmd, args] : {std::pair{predict_cmd, &a}, std::pair{imo_cmd, &imo_args}}) {
    if (!cmd->parsed()) continue;
    if (const std::string why = ignored_options(*cmd, *args); !why.empty()) {
      std::cerr << why << "\nRun with --help for more information.\n";
      return kUsage;
    }
  }
  try {
    if (predict_cmd->parsed()) return run_predict(a);
    if (check_cmd->parsed()) return run_check(check_file);
    if (imo_cmd->parsed()) return run_predict(imo_args);
    if (const auto code = study_commands.run()) return *code;
  } catch (const InputError& e) {
    std::cerr << "shipman: bad input:\n" << e.what() << "\n";
    return kInputError;
  } catch (const OutputError& e) {
    std::cerr << "shipman: " << e.what() << "\n";
    return kOutputError;
  } catch (const std::exception& e) {
    std::cerr << "shipman: internal error (please report): " << e.what() << "\n";
    return kInternal;
  }
  return kUsage;
}
