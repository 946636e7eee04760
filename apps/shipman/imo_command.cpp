// The arguments of `shipman imo` (docs/cli.md, docs/imo.md): a `predict` of the IMO
// maneuvers only, printing their table (run_predict with imo_only).

#include "option_checks.hpp"
#include "predict_command.hpp"

namespace shipman::cli {

CLI::App* add_imo_command(CLI::App& app, PredictArgs& a) {
  a.imo_only = true;
  auto* cmd = app.add_subcommand("imo", "Assess the IMO manoeuvrability criteria (MSC.137(76)) and print the table");
  cmd->footer(
      "Runs, at the approach speed: the 35 deg (or maximum) turn to port and starboard, the 10 deg\n"
      "initial-turning test to either side, and the 10/10 and 20/20 zig-zags started to either side;\n"
      "prints each criterion's value, limit, margin and verdict (definitions: docs/imo.md).\n"
      "Stopping ability is reported as not assessed (no astern-thrust model).\n"
      "Exit codes: 0 assessed (whatever the verdict), 1 bad input, 2 bad usage, 3 cannot write output,\n"
      "4 a maneuver failed.");
  cmd->add_option("ship", a.ship_file, "Ship file (TOML, docs/ship-file.md)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", a.settings, kSetHelp)->check(kSettingCheck);
  cmd->add_flag("--classic", a.classic, "Use the 1965 integrator (semi-implicit Euler, dt = 1 s)");
  cmd->add_option("--rtol", a.rel_tol, "Adaptive integrator error tolerance")->check(kToleranceRange)->default_val(1e-9);
  cmd->add_option("--max-step", a.max_step, "Adaptive integrator largest step [s]")
      ->check(kMaxStepRange)->default_val(5.0);
  cmd->add_flag("--json", a.json, "Print the results.json \"imo\" section instead of the table");
  return cmd;
}

}  // namespace shipman::cli
