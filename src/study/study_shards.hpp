#pragma once
// Reading files of a shard directory as untrusted input (private to the study module):
// only regular files that lie inside the directory once every symlink is resolved, and
// no larger than a bound (docs/bad-input.md, "Shards and merge").

#include <cstdint>
#include <filesystem>
#include <string>

namespace shipman::study_shards {

constexpr std::uintmax_t kMaxStudyJsonBytes = std::uintmax_t{1} << 30;    // 1 GiB
constexpr std::uintmax_t kMaxResultsJsonBytes = std::uintmax_t{1} << 28;  // 256 MiB
constexpr int kMaxJsonDepth = 64;

/// `relative` inside the shard directory `dir`, checked: resolved through every symlink it
/// lies inside `dir` resolved, and is a regular file. Returns the path to open (dir /
/// relative). `root`: resolved_directory(dir), when the caller has it already. Throws
/// InputError naming that path, the shard directory and the case.
std::filesystem::path checked_file(const std::filesystem::path& dir, const std::filesystem::path& relative,
                                   const std::string& named_by, const std::filesystem::path* root = nullptr);
/// `dir` absolute, through every symlink (the `root` of checked_file).
std::filesystem::path resolved_directory(const std::filesystem::path& dir);

/// The bytes of `path` (a checked_file), at most `limit`. Throws InputError naming it.
std::string read_bounded(const std::filesystem::path& path, std::uintmax_t limit);

/// Throws InputError naming `source` when `text` nests arrays and objects deeper than
/// kMaxJsonDepth (the parser and the destructor of a deep value must not use the stack for
/// each level a file asks for).
void check_json_depth(const std::string& text, const std::string& source);

}  // namespace shipman::study_shards
