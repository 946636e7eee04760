#pragma once
// The `check` subcommand of the shipman CLI (docs/cli.md): validates a ship file and
// tests whether the ship will diverge.

#include <CLI/CLI.hpp>
#include <string>

namespace shipman::cli {

/// Registers `check` on `app`, its ship file going to `ship_file`.
CLI::App* add_check_command(CLI::App& app, std::string& ship_file);

/// Runs `check` on the ship file at `path`: 0 and a one-line summary, or 4 when the trial
/// maneuvers failed; InputError (the file's problems, or forces that do not stay finite
/// and bounded) is thrown for main() to map.
int run_check(const std::string& path);

}  // namespace shipman::cli
