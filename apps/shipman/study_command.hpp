#pragma once
// The `study` and `merge` subcommands of the shipman CLI (docs/study.md).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace shipman::cli {

/// SHIPMAN_MEMORY_LIMIT_GB in bytes (the memory one prediction's histories may take), or
/// the library's default (8 GB) when unset; throws InputError when it is not a number of
/// gigabytes above 0 (docs/cli.md "Work and memory bounds").
double memory_limit_bytes();

/// Free bytes on the filesystem that holds (or would hold) `dir`; nothing when unknown.
std::optional<double> free_bytes(const std::string& dir);

/// Registers `study` and `merge` on `app`; after parsing, `run()` runs whichever was
/// given. Input and output errors are thrown (InputError, OutputError) for main() to map
/// to messages and exit codes like every other command.
class StudyCommands {
 public:
  explicit StudyCommands(CLI::App& app);
  /// The exit code when `study` or `merge` was parsed, else nothing: 0 all cases ok,
  /// 4 some case failed or was invalid (the summary says which and why).
  std::optional<int> run() const;

 private:
  int run_study() const;
  int run_merge() const;

  CLI::App* study_ = nullptr;
  CLI::App* merge_ = nullptr;
  std::string study_file_;
  std::string output_dir_;
  unsigned jobs_ = 0;
  std::string shard_;
  std::string plots_;
  bool no_plots_ = false;
  bool list_ = false;
  bool quiet_ = false;
  std::string progress_;  // "", "bar", "lines", "none"
  std::vector<std::string> merge_dirs_;
  std::string merge_output_;
};

}  // namespace shipman::cli
