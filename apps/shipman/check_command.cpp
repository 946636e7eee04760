// `shipman check` (docs/cli.md): the ship file read and checked, the forces over plausible
// states, and a short trial that must not diverge.

#include "check_command.hpp"

#include <fmt/format.h>
#include <iostream>

#include "exit_codes.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/model/validate.hpp"
#include "shipman/prediction.hpp"
#include "standard_output.hpp"

namespace shipman::cli {

CLI::App* add_check_command(CLI::App& app, std::string& ship_file) {
  auto* cmd = app.add_subcommand("check", "Validate a ship file and print a one-line summary");
  cmd->add_option("ship", ship_file, "Ship file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->footer(
      "Also tests whether the ship will diverge: the forces over a grid of plausible states must stay\n"
      "finite and bounded (else exit 1, naming the coefficients and their lines), and a short trial\n"
      "(a 35 deg turn each way, the 20/20 zig-zag) must not diverge (else exit 4). docs/cli.md.");
  return cmd;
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
  const std::string summary = hull.visit([](const auto& model) { return model.surge_summary(); });
  const std::string surge = p.xfit ? "with X fit" : !summary.empty() ? summary : "without X fit";
  print(fmt::format("{}: OK: \"{}\", L = {:.2f} m, u0 = {:.2f} kn, {}\n", path, file.ship.title,
                    file.ship.particulars.length_between_perpendiculars, file.ship.approach_speed / units::kKnot,
                    surge));
  return kOk;
}

}  // namespace shipman::cli
