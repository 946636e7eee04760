// shipman: command-line front end. Parses arguments, calls the library, maps errors to
// messages and exit codes (in one place: main). Holds no physics.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <sstream>

#include "shipman/core/atomic_file.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/heap_tuning.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/history_csv.hpp"
#include "shipman/io/results_json.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"
#include "shipman/report/html_report.hpp"
#include "shipman/report/text_report.hpp"
#include "study_command.hpp"

namespace {

using namespace shipman;

enum ExitCode { kOk = 0, kInputError = 1, kUsage = 2, kOutputError = 3, kManeuverFailed = 4, kInternal = 70 };

struct PredictArgs {
  std::string ship_file;
  std::string output_dir;
  bool classic = false;
  std::string integrator;
  double step = 1.0;
  double rel_tol = 1e-9;
  double max_step = 5.0;
  std::string interpolation;
  std::string initial_rudder;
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
  bool no_plots = false;
  bool imo_only = false;               ///< `shipman imo`: the IMO maneuvers and table only
  bool json = false;
  bool quiet = false;
};

/// "20/20", "20/20/port", "10/10/starboard/600": rudder/heading[/first side[/duration s]].
ZigzagSpec parse_zigzag(const std::string& text, double max_angle) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, '/');) parts.push_back(part);
  auto bad = [&](const std::string& why) {
    return InputError({{"", 0, "--zigzag", fmt::format("expected RUDDER/HEADING[/port|starboard[/DURATION]] in "
                                                       "degrees and seconds, e.g. 20/20 or 10/10/port/600; "
                                                       "found \"{}\" ({})", text, why)}});
  };
  if (parts.size() < 2 || parts.size() > 4) throw bad("wrong number of fields");
  ZigzagSpec z;
  try {
    std::size_t used = 0;
    const double rudder = std::stod(parts[0], &used);
    if (used != parts[0].size()) throw bad("rudder is not a number");
    const double heading = std::stod(parts[1], &used);
    if (used != parts[1].size()) throw bad("heading is not a number");
    if (!(rudder > 0) || !(heading > 0)) throw bad("angles must be positive");
    if (units::rad(rudder) > max_angle + 1e-12) throw bad("rudder exceeds the steering gear's maximum angle");
    z.rudder = units::rad(rudder);
    z.heading = units::rad(heading);
    z.duration = 550;
    if (parts.size() >= 3) {
      if (parts[2] == "port") z.first_side = 1;
      else if (parts[2] == "starboard") z.first_side = -1;
      else throw bad("first side must be port or starboard");
    }
    if (parts.size() == 4) {
      z.duration = std::stod(parts[3], &used);
      if (used != parts[3].size() || !(z.duration > 0)) throw bad("duration must be a positive number of seconds");
    }
  } catch (const std::invalid_argument&) {
    throw bad("not a number");
  } catch (const std::out_of_range&) {
    throw bad("number out of range");
  }
  return z;
}

Interpolation interpolation_from(const std::string& name) {
  for (auto m : {Interpolation::QuarticInJ2, Interpolation::Linear, Interpolation::Lagrange3,
                 Interpolation::Lagrange4, Interpolation::NaturalSpline})
    if (interpolation_name(m) == name) return m;
  throw InputError({{"", 0, "--interpolation", fmt::format("unknown method \"{}\"", name)}});
}

std::string angle_tag(double radians) { return fmt::format("{:+.1f}", units::deg(radians)); }

int run_predict(const PredictArgs& a) {
  ShipFile file = load_ship_file(a.ship_file);
  for (const auto& w : file.warnings) std::cerr << "shipman: warning: " << w << "\n";

  PredictionOptions options = a.classic ? classic_1965_options() : PredictionOptions{};
  if (!a.integrator.empty())
    options.integrator.kind = a.integrator == "classic" ? IntegratorKind::Classic : IntegratorKind::Adaptive;
  options.integrator.classic_step = a.step;
  if (!a.classic || !a.integrator.empty()) {
    options.integrator.rel_tol = a.rel_tol;
    options.integrator.abs_tol = a.rel_tol;
  }
  options.integrator.max_step = a.max_step;
  if (file.interpolation) options.interpolation = *file.interpolation;
  if (!a.interpolation.empty()) options.interpolation = interpolation_from(a.interpolation);
  if (a.initial_rudder == "exact") options.initial_rudder = InitialRudder::Neutral;
  if (a.initial_rudder == "rounded") options.initial_rudder = InitialRudder::NeutralRounded;

  PredictionSpec spec = file.maneuvers;
  const double max_angle = file.ship.steering.max_angle;
  auto check_angle = [&](const char* option, double d) {
    if (std::abs(units::rad(d)) > max_angle + 1e-12 || d == 0)
      throw InputError({{"", 0, option, fmt::format("rudder angle {} deg must be non-zero and at most the steering "
                                                    "gear's maximum {} deg", d, units::deg(max_angle))}});
  };
  if (!a.turning_rudders.empty()) {
    spec.turning_parameter_rudders.clear();
    for (double d : a.turning_rudders) {
      check_angle("--turning-rudders", d);
      spec.turning_parameter_rudders.push_back(units::rad(std::abs(d)));
    }
  }
  if (!a.turning_circles.empty()) {
    spec.turning_circle_rudders.clear();
    for (double d : a.turning_circles) {
      check_angle("--turning-circle", d);
      spec.turning_circle_rudders.push_back(units::rad(d));
    }
  }
  if (!a.zigzags.empty()) {
    spec.zigzags.clear();
    for (const auto& z : a.zigzags) spec.zigzags.push_back(parse_zigzag(z, max_angle));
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
    if (const std::string why = spiral_spec_problem(s); !why.empty())
      throw InputError({{"", 0, "--spiral-dsm/--spiral-dsmd", why}});
    for (double angle : s.dsm)
      if (std::abs(angle) > max_angle + 1e-12)
        throw InputError({{"", 0, "--spiral-dsm", fmt::format("the spiral's {:g} deg exceeds the steering gear's maximum {:g} deg; give --spiral-dsm",
                                                             std::round(units::deg(angle) * 1e9) / 1e9, std::round(units::deg(max_angle) * 1e9) / 1e9)}});
    spec.spiral = s;
  }
  if (a.no_spiral) spec.spiral.reset();
  if (a.no_imo) spec.imo = false;
  if (!a.pull_outs.empty()) {
    spec.pull_out_rudders.clear();
    for (double d : a.pull_outs) {
      check_angle("--pull-out", d);
      spec.pull_out_rudders.push_back(units::rad(d));
    }
  }
  if (!a.reverse_spiral.empty()) {
    const auto& r = a.reverse_spiral;
    if (r.size() != 3 || !(r[2] > 0) || yaw_rate_sweep_size(r[0], r[1], r[2]) > kMaxSweepRates)
      throw InputError({{"", 0, "--reverse-spiral",
                         fmt::format("expected FROM,TO,STEP in deg/s with STEP > 0 and at most 1000 steps, e.g. "
                                     "-0.6,0.6,0.05; found {}", fmt::join(r, ","))}});
    ReverseSpiralSpec reverse = spec.reverse_spiral.value_or(ReverseSpiralSpec{});
    reverse.yaw_rates = yaw_rate_sweep(r[0], r[1], r[2]);
    spec.reverse_spiral = reverse;
  }
  if (a.no_reverse_spiral) spec.reverse_spiral.reset();
  if (a.no_pull_out) spec.pull_out_rudders.clear();
  if (a.imo_only) {
    spec = PredictionSpec{};
    spec.imo = true;
  }

  Prediction p = [&] {
    try {
      return predict(file.ship, spec, options, a.ship_file);
    } catch (const InputError& e) {
      throw with_lines(e, file);
    }
  }();
  for (const auto& w : p.warnings) std::cerr << "shipman: warning: " << w << "\n";
  p.warnings.insert(p.warnings.begin(), file.warnings.begin(), file.warnings.end());
  const auto results = run_results(p);
  const bool failed = std::any_of(results.begin(), results.end(), [](const RunResult* r) { return !r->ok(); });
  if (a.imo_only) {  // the spec held the IMO maneuvers only
    std::cout << (a.json ? imo_json(*p.imo).dump(2) + "\n"
                         : fmt::format("{}\n{}\n\n{}", p.ship.title, std::string(p.ship.title.size(), '='),
                                       imo_table(*p.imo, p.ship.display.imperial)));
    return failed ? kManeuverFailed : kOk;
  }
  const std::string report = text_report(p);
  const auto json = results_json(p);

  if (a.output_dir.empty()) {
    std::cout << (a.json ? json.dump(2) + "\n" : report);
  } else {
    namespace fs = std::filesystem;
    const fs::path dir(a.output_dir);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw OutputError(fmt::format("cannot create output directory {}: {}", dir.string(), ec.message()));
    // The text outputs are one OutputFiles set: rendered in pieces, written to temporary
    // files, and renamed over the previous ones once all are written.
    std::vector<std::pair<fs::path, PiecewiseContent>> files;
    auto add = [&](std::string name, PiecewiseContent content) {
      // Two maneuvers with the same name (the same zig-zag twice) get _2, _3, ...
      const auto stem = fs::path(name).stem().string(), ext = fs::path(name).extension().string();
      for (int k = 2; std::any_of(files.begin(), files.end(), [&](const auto& f) { return f.first == dir / name; }); ++k)
        name = fmt::format("{}_{}{}", stem, k, ext);
      files.emplace_back(dir / name, std::move(content));
    };
    auto whole = [](std::function<void(std::string&)> render) {
      return PiecewiseContent{1, [render](std::size_t, std::string& text) { render(text); }};
    };
    add("report.txt", whole([&](std::string& text) { text += report; }));
    add("results.json", whole([&](std::string& text) { text += json.dump(1) + "\n"; }));
    for (const auto& t : p.turning_circles)
      add(fmt::format("turning_{}.csv", angle_tag(t.run.command)), history_csv_pieces(t.run.trajectory));
    for (const auto& z : p.zigzags)
      add(fmt::format("zigzag_{:g}_{:g}_{}.csv", std::round(units::deg(z.run.spec.rudder) * 1e6) / 1e6,
                      std::round(units::deg(z.run.spec.heading) * 1e6) / 1e6,
                      z.run.spec.first_side < 0 ? "starboard" : "port"),
          history_csv_pieces(z.run.trajectory));
    if (p.spiral) add("spiral.csv", history_csv_pieces(p.spiral->run.trajectory));
    for (const auto& r : p.pull_outs)
      add(fmt::format("pull_out_{}.csv", angle_tag(r.run.rudder)), history_csv_pieces(r.run.trajectory));
    if (p.reverse_spiral) add("reverse_spiral.csv", history_csv_pieces(p.reverse_spiral->trajectory));
    std::vector<fs::path> drawn;
    {
      // An interrupt while writing takes effect after the last rename: DIR holds either
      // the previous outputs or this run's, never a mix.
      const DeferredSignals defer;
      OutputFiles outputs;
      outputs.add(files);
      outputs.commit();
      // The plots and report.html come after the text outputs: a plotting failure (a
      // PLplot driver missing, say) leaves those written and complete (docs/plots.md).
      try {
        if (!a.no_plots) write_plots_and_html_report(p, dir, drawn);
      } catch (const OutputError& e) {
        throw OutputError(fmt::format("{}\n(report.txt, results.json and the CSV histories were written to {}; "
                                      "report.html and the plots were not all written)",
                                      e.what(), dir.string()));
      }
    }
    if (!a.quiet) {
      std::cerr << fmt::format("shipman: wrote {} files to {}/:", files.size() + drawn.size(), dir.string());
      for (const auto& f : files) std::cerr << " " << f.first.filename().string();
      if (!a.no_plots) std::cerr << " report.html; plots (.svg .png .pdf):";
      for (const auto& f : drawn)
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
  // The X fit and the stability, without maneuvers: catches what only the data show.
  try {
    const Prediction p = predict(file.ship, PredictionSpec{}, PredictionOptions{}, path);
    for (const auto& w : p.warnings) std::cerr << "shipman: warning: " << w << "\n";
  } catch (const InputError& e) {
    throw with_lines(e, file);
  }
  std::cout << fmt::format("{}: OK: \"{}\", L = {:.2f} m, u0 = {:.2f} kn, {} X fit\n", path, file.ship.title,
                           file.ship.particulars.length_between_perpendiculars, file.ship.approach_speed / units::kKnot,
                           file.ship.propulsion ? "with" : "without");
  return kOk;
}

}  // namespace

/// CLI11's Range prints its bounds with %f (1e-14 as 0.000000): say it plainly.
static const CLI::Validator kToleranceRange(
    [](std::string& text) -> std::string {
      double v = 0;
      try {
        std::size_t used = 0;
        v = std::stod(text, &used);
        if (used != text.size()) throw std::invalid_argument(text);
      } catch (const std::exception&) {
        return "expected a number, found \"" + text + "\"";
      }
      if (!(v >= 1e-14 && v <= 1e-2)) return "expected a tolerance from 1e-14 to 1e-2, found " + text;
      return {};
    },
    "1e-14..1e-2");

int main(int argc, char** argv) {
  shipman::back_heap_with_huge_pages();  // a short run spends less in page faults (bench/README.md)
  CLI::App app{"shipman - prediction of the standard maneuvers of surface ships\n"
               "(turning circle, zig-zag, spiral) from the nonlinear Abkowitz model;\n"
               "the successor of DTMB program XPMC (Strom-Tejsen, 1965)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "shipman 0.1.0");

  PredictArgs a;
  auto* predict_cmd = app.add_subcommand("predict", "Predict the standard maneuvers of a ship and print the report");
  predict_cmd->footer(
      "Without -o the text report goes to standard output. With -o DIR, DIR receives report.txt,\n"
      "results.json (docs/results.md), CSV time histories, the plots as SVG, PNG and PDF, and\n"
      "report.html: all of it on one page, plots inlined (docs/plots.md). The maneuvers come\n"
      "from the ship file's [maneuvers] section (or the 1965 standard set); options below replace them.\n"
      "Exit codes: 0 ok, 1 bad input, 2 bad usage, 3 cannot write output, 4 a maneuver failed.");
  predict_cmd->add_option("ship", a.ship_file, "Ship file (TOML, docs/ship-file.md)")->required()->check(CLI::ExistingFile);
  predict_cmd->add_option("-o,--output", a.output_dir,
                          "Directory for report.txt, results.json, CSV histories, plots and report.html");
  predict_cmd->add_flag("--classic", a.classic,
                        "Reproduce the 1965 program: semi-implicit Euler with dt = 1 s, events at the step "
                        "reached, rudder starting at the neutral angle rounded to 0.1 deg");
  predict_cmd->add_option("--integrator", a.integrator, "adaptive (default) or classic")
      ->check(CLI::IsMember({"adaptive", "classic"}));
  predict_cmd->add_option("--step", a.step, "Classic integrator step [s]")->check(CLI::PositiveNumber)->default_val(1.0);
  predict_cmd->add_option("--rtol", a.rel_tol, "Adaptive integrator error tolerance (relative and absolute)")
      ->check(kToleranceRange)->default_val(1e-9);
  predict_cmd->add_option("--max-step", a.max_step, "Adaptive integrator largest step [s]")
      ->check(CLI::PositiveNumber)->default_val(5.0);
  predict_cmd->add_option("--interpolation", a.interpolation, "Open-water curve reading for the X fit")
      ->check(CLI::IsMember({"quartic-in-J2", "linear", "lagrange3", "lagrange4", "natural-spline"}));
  predict_cmd->add_option("--initial-rudder", a.initial_rudder,
                          "exact: the neutral angle; rounded: rounded to 0.1 deg as in 1965 (default with --classic)")
      ->check(CLI::IsMember({"exact", "rounded"}));
  predict_cmd->add_option("--turning-rudders", a.turning_rudders,
                          "Rudder angles [deg] of the turning-parameter table, each run to port and starboard")
      ->delimiter(',');
  predict_cmd->add_option("--turning-circle", a.turning_circles,
                          "Rudder angles [deg, port +] whose turning-circle history is printed")->delimiter(',');
  predict_cmd->add_option("--zigzag", a.zigzags,
                          "Zig-zag RUDDER/HEADING[/port|starboard[/DURATION]] in deg and s, e.g. 20/20 or "
                          "10/10/port/600 (repeatable; first order to starboard by default)");
  predict_cmd->add_option("--spiral-dsm", a.spiral_dsm, "Spiral DSM1..DSM4 [deg], e.g. 25,10,-10,-25")->delimiter(',');
  predict_cmd->add_option("--spiral-dsmd", a.spiral_dsmd, "Spiral steps DSMD1..DSMD3 [deg], e.g. 5,1,5")->delimiter(',');
  predict_cmd->add_option("--spiral-max-step-time", a.spiral_max_step_time,
                          "Limit the time of each spiral step [s] (the report's sloped loop)")->check(CLI::PositiveNumber);
  predict_cmd->add_flag("--no-spiral", a.no_spiral, "Do not run the spiral");
  predict_cmd->add_flag("--no-imo", a.no_imo, "Do not run the IMO maneuvers and assessment (docs/imo.md)");
  predict_cmd->add_option("--pull-out", a.pull_outs,
                          "Pull-out tests from these rudder angles [deg, port +], e.g. 20,-20")->delimiter(',');
  predict_cmd->add_option("--reverse-spiral", a.reverse_spiral,
                          "Reverse spiral over commanded yaw rates FROM,TO,STEP [deg/s, starboard +], e.g. -0.6,0.6,0.05")
      ->delimiter(',')->expected(3);
  predict_cmd->add_flag("--no-reverse-spiral", a.no_reverse_spiral, "Do not run the reverse spiral");
  predict_cmd->add_flag("--no-pull-out", a.no_pull_out, "Do not run the pull-out tests");
  predict_cmd->add_flag("--no-plots", a.no_plots, "With -o: write the text, JSON and CSV outputs only, no plots or report.html");
  predict_cmd->add_flag("--json", a.json, "Without -o: print results.json instead of the report");
  predict_cmd->add_flag("-q,--quiet", a.quiet, "Do not list the files written");

  PredictArgs imo_args;
  imo_args.imo_only = true;
  auto* imo_cmd = app.add_subcommand("imo", "Assess the IMO manoeuvrability criteria (MSC.137(76)) and print the table");
  imo_cmd->footer(
      "Runs, at the approach speed: the 35 deg (or maximum) turn to port and starboard, the 10 deg\n"
      "initial-turning test to either side, and the 10/10 and 20/20 zig-zags started to either side;\n"
      "prints each criterion's value, limit, margin and verdict (definitions: docs/imo.md).\n"
      "Stopping ability is reported as not assessed (no astern-thrust model).\n"
      "Exit codes: 0 assessed (whatever the verdict), 1 bad input, 2 bad usage, 4 a maneuver failed.");
  imo_cmd->add_option("ship", imo_args.ship_file, "Ship file (TOML, docs/ship-file.md)")->required()->check(CLI::ExistingFile);
  imo_cmd->add_flag("--classic", imo_args.classic, "Use the 1965 integrator (semi-implicit Euler, dt = 1 s)");
  imo_cmd->add_option("--rtol", imo_args.rel_tol, "Adaptive integrator error tolerance")
      ->check(kToleranceRange)->default_val(1e-9);
  imo_cmd->add_option("--max-step", imo_args.max_step, "Adaptive integrator largest step [s]")
      ->check(CLI::PositiveNumber)->default_val(5.0);
  imo_cmd->add_flag("--json", imo_args.json, "Print the results.json \"imo\" section instead of the table");

  std::string check_file;
  auto* check_cmd = app.add_subcommand("check", "Validate a ship file and print a one-line summary");
  check_cmd->add_option("ship", check_file, "Ship file (TOML)")->required()->check(CLI::ExistingFile);
  const shipman::cli::StudyCommands study_commands(app);  // `study` and `merge` (docs/study.md)

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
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
