// The arguments of `shipman predict` (docs/cli.md), and the options a run would ignore.

#include "predict_command.hpp"

#include <fmt/format.h>

#include "maneuver_selection.hpp"
#include "option_checks.hpp"
#include "shipman/io/names.hpp"
#include "shipman/prediction.hpp"

namespace shipman::cli {
namespace {

constexpr const char* kPredictFooter =
    "Without -o the text report goes to standard output. With -o DIR, DIR receives report.txt,\n"
    "results.json (docs/results.md), CSV time histories, the plots as SVG, PNG and PDF, and\n"
    "report.html: all of it on one page, plots inlined (docs/plots.md).\n"
    "The maneuvers come from the ship file's [maneuvers] section (or the 1965 standard set) as\n"
    "--set leaves it; each maneuver option above replaces its family's values; --maneuvers keeps\n"
    "only the families it names, and each --no-* flag removes one (docs/cli.md).\n"
    "A run whose histories could take more than SHIPMAN_MEMORY_LIMIT_GB (default 8) is refused\n"
    "before it starts; outputs that may not fit on the disk are warned about (docs/cli.md).\n"
    "Exit codes: 0 ok, 1 bad input, 2 bad usage, 3 cannot write output, 4 a maneuver failed.";

/// The ship, --set, --maneuvers, -o and the integrator's options.
void add_run_options(CLI::App* cmd, PredictArgs& a) {
  cmd->add_option("ship", a.ship_file, "Ship file (TOML, docs/ship-file.md)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", a.settings, kSetHelp)->check(kSettingCheck);
  cmd->add_option("--maneuvers", a.maneuvers,
                  "Run only these maneuvers, NAME[,NAME...]: " + maneuver_families_help() +
                      "; a family named but absent from the ship file runs its 1965 standard set")
      ->delimiter(',');
  cmd->add_option("-o,--output", a.output_dir,
                  "Directory for report.txt, results.json, CSV histories, plots and report.html; "
                  "replaced as a whole (new, empty or an earlier output set: docs/faults.md)");
  cmd->add_flag("--classic", a.classic,
                "Reproduce the 1965 program: semi-implicit Euler with dt = 1 s, events at the step "
                "reached, page-4 distances truncated as XPMC printed them");
  cmd->add_option("--integrator", a.integrator, "adaptive (default) or classic")
      ->check(CLI::IsMember(names_of<IntegratorKind>()));
  cmd->add_option("--step", a.step, "Classic integrator step [s]")->check(kStepRange)->default_val(1.0);
  cmd->add_option("--rtol", a.rel_tol, "Adaptive integrator error tolerance (relative and absolute)")
      ->check(kToleranceRange)->default_val(1e-9);
  cmd->add_option("--max-step", a.max_step, "Adaptive integrator largest step [s]")
      ->check(kMaxStepRange)->default_val(5.0);
}

/// How the results are read and written: interpolation, start, distances, histories, plots.
void add_reading_options(CLI::App* cmd, PredictArgs& a) {
  cmd->add_option("--interpolation", a.interpolation, "Open-water curve reading for the X fit")
      ->check(CLI::IsMember(names_of<Interpolation>()));
  cmd->add_option("--initial-rudder", a.initial_rudder,
                  "The neutral-rudder start (--classic): exact (default), the computed neutral angle; "
                  "rounded, that angle rounded to 0.1 deg as the 1965 report printed it (this start "
                  "in any mode)")
      ->check(CLI::IsMember(names_of<InitialRudder>()));
  cmd->add_option("--printed-distances", a.printed_distances,
                  "Page-4 distances in the reports: rounded (default) or truncated toward zero as XPMC "
                  "printed them (default with --classic)")
      ->check(CLI::IsMember(names_of<PrintedDistances>()));
  cmd->add_option("--history-interval", a.history_interval,
                  "CSV and results.json histories: one sample every S seconds (with --classic a whole "
                  "number of steps), or \"step\" for every integrator step; default every step, the "
                  "reverse spiral every 1 s")
      ->check(kHistoryInterval);
  cmd->add_option("--plot-convention", a.plot_convention,
                  "Signs on the plots: internal (default; rudder + to port, heading + to starboard) or "
                  "starboard-positive (rudder + to starboard too); the files keep the internal signs")
      ->check(CLI::IsMember(names_of<PlotConvention>()));
}

/// The values of each maneuver family.
void add_maneuver_options(CLI::App* cmd, PredictArgs& a) {
  cmd->add_option("--turning-rudders", a.turning_rudders,
                  "Rudder angles [deg] of the turning-parameter table, each run to port and starboard")
      ->check(kFinite)->delimiter(',');
  cmd->add_option("--turning-circle", a.turning_circles,
                  "Rudder angles [deg, port +] whose turning-circle history is printed")->check(kFinite)->delimiter(',');
  cmd->add_option("--zigzag", a.zigzags,
                  "Zig-zag RUDDER/HEADING[/port|starboard[/DURATION]] in deg and s, e.g. 20/20 or "
                  "10/10/port/600 (repeatable; first order to starboard by default)");
  cmd->add_option("--spiral-dsm", a.spiral_dsm, "Spiral DSM1..DSM4 [deg], e.g. 25,10,-10,-25")->check(kFinite)->delimiter(',');
  cmd->add_option("--spiral-dsmd", a.spiral_dsmd, "Spiral steps DSMD1..DSMD3 [deg], e.g. 5,1,5")->check(kFinite)->delimiter(',');
  cmd->add_option("--spiral-max-step-time", a.spiral_max_step_time,
                  "Limit the time of each spiral step [s] (the report's sloped loop)")
      ->check(kPositiveFinite);
  cmd->add_flag("--no-spiral", a.no_spiral, "Do not run the spiral");
  cmd->add_flag("--no-imo", a.no_imo, "Do not run the IMO maneuvers and assessment (docs/imo.md)");
  cmd->add_option("--pull-out", a.pull_outs,
                  "Pull-out tests from these rudder angles [deg, port +], e.g. 20,-20")->check(kFinite)->delimiter(',');
  cmd->add_option("--reverse-spiral", a.reverse_spiral,
                  "Reverse spiral over commanded yaw rates FROM,TO,STEP [deg/s, starboard +], e.g. -0.6,0.6,0.05")
      ->check(kFinite)->delimiter(',')->expected(3);
  cmd->add_flag("--no-reverse-spiral", a.no_reverse_spiral, "Do not run the reverse spiral");
  cmd->add_flag("--no-pull-out", a.no_pull_out, "Do not run the pull-out tests");
  cmd->add_flag("--no-stopping", a.no_stopping, "Do not run the crash stop (docs/stopping.md)");
}

}  // namespace

CLI::App* add_predict_command(CLI::App& app, PredictArgs& a) {
  auto* cmd = app.add_subcommand("predict", "Predict the standard maneuvers of a ship and print the report");
  cmd->footer(kPredictFooter);
  add_run_options(cmd, a);
  add_reading_options(cmd, a);
  add_maneuver_options(cmd, a);
  cmd->add_flag("--no-plots", a.no_plots, "With -o: write the text, JSON and CSV outputs only, no plots or report.html");
  cmd->add_flag("--json", a.json, "Without -o: print results.json instead of the report");
  cmd->add_flag("-q,--quiet", a.quiet, "Do not list the files written");
  cmd->parse_complete_callback([&a, cmd] {
    if (a.maneuvers.empty()) return;
    const std::string why = maneuver_selection_problem(
        a.maneuvers, [&](std::string_view option) { return cmd->count(std::string(option)) > 0; });
    if (!why.empty()) throw CLI::ValidationError("--maneuvers", why);
  });
  return cmd;
}

std::string ignored_options(const CLI::App& cmd, const PredictArgs& a) {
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

}  // namespace shipman::cli
