#pragma once
// The exit codes of the shipman CLI (docs/cli.md): main() maps each error kind to one.

namespace shipman::cli {

enum ExitCode { kOk = 0, kInputError = 1, kUsage = 2, kOutputError = 3, kManeuverFailed = 4, kInternal = 70 };

}  // namespace shipman::cli
