#pragma once
// Standard output is an output (docs/faults.md): what the commands print goes through
// print(), which remembers why a write failed; finish_standard_output() then flushes and
// turns any failure into a message and exit code 3.

#include <string_view>

namespace shipman::cli {

/// Writes `text` to standard output; a failure is remembered, with its reason.
void print(std::string_view text);

/// Flushes standard output. Returns `code` if every write to it succeeded; otherwise
/// prints a message naming the reason on standard error and returns 3.
int finish_standard_output(int code);

}  // namespace shipman::cli
