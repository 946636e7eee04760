#pragma once
// "Did you mean": after a usage error, the subcommand or option the user probably meant.

#include <CLI/CLI.hpp>
#include <string>

namespace shipman::cli {

/// Lines naming each mistyped subcommand or option of `argv` with the nearest known one
/// (`shipman: unknown subcommand "predct" (did you mean "predict"?)`), each ending in a
/// newline; "" when every name is known.
std::string usage_suggestions(const CLI::App& app, int argc, const char* const* argv);

}  // namespace shipman::cli
