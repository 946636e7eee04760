#pragma once
/// An output directory replaced as a whole (docs/faults.md): every file of a run is
/// written into a private staging directory beside the target, which then takes the
/// target's place in one rename. After a failure, an interrupt, a SIGKILL or a power loss
/// the target holds the previous complete set or the new complete set.

#include <filesystem>
#include <string>
#include <string_view>

namespace shipman {

/// The name of the file that marks a directory as a shipman output set and lists its
/// entries (written into every set by OutputDirectory::commit()).
inline constexpr std::string_view kOutputManifest = ".shipman-output";

/// Replaces the directory `dir` as a whole with the files written into staging().
///
/// The constructor, in order: resolves `dir` (symlinks followed; refuses the root and the
/// current directory or one of its ancestors), creates its parent if missing, takes a
/// non-blocking lock (flock on ".NAME.lock" in the parent; a second run into the same
/// directory is refused), removes what killed runs left (".NAME.staging-*" and
/// ".NAME.old-*" in the parent), checks that `dir` is absent, empty, or a previous shipman
/// output set holding only what shipman wrote (its manifest; a set written before the
/// manifest existed is recognized by its file names), and creates the staging directory
/// ".NAME.staging-XXXXXX" in the parent. Each refusal throws OutputError naming the path,
/// what is in the way and what to do. Nothing in `dir` is touched before commit().
///
/// commit() writes the manifest, forces every file and directory of the staging directory
/// to disk (fsync), puts it in place of `dir` (renameat2 RENAME_EXCHANGE, or a create
/// that cannot replace when `dir` is absent), forces the parent directory, then removes
/// the previous set. SIGINT, SIGTERM, SIGHUP and SIGQUIT are held back during commit()
/// (it is short) and act after it; before it they end the run at once and the staging
/// directory is left for the next run into `dir` to remove. A filesystem without
/// RENAME_EXCHANGE gets two renames (the previous set aside, then the new one in): a
/// crash between them leaves `dir` missing and the previous set in ".NAME.old-*".
///
/// Destroyed without commit() (an exception, say), it removes the staging directory.
/// Not thread-safe; the writers it serves may be on other threads before commit().
class OutputDirectory {
 public:
  /// `kind` names the writer in the manifest ("predict", "study", "merge").
  OutputDirectory(const std::filesystem::path& dir, std::string_view kind);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// Where the writers write (an empty directory until they do).
  const std::filesystem::path& staging() const { return staging_; }
  /// `dir` as given to the constructor.
  const std::filesystem::path& target() const { return given_; }
  /// The path that `staged` (a path under staging()) will have after commit(), under
  /// target().
  std::filesystem::path final_path(const std::filesystem::path& staged) const;

  /// `message` (a writer's error) with the staging directory's path replaced by the
  /// target's, so that it names the file the user asked for.
  std::string name_in_message(std::string message) const;

  /// Puts the staged set in place of the target. Throws OutputError (the target is then
  /// unchanged) if a file cannot be forced to disk or the rename fails.
  void commit();

 private:
  std::filesystem::path given_;    // as given
  std::filesystem::path parent_;   // resolved
  std::string name_;               // the target's name in parent_
  std::filesystem::path staging_;  // parent_ / ".NAME.staging-XXXXXX"
  std::string kind_;
  int parent_fd_ = -1;
  int lock_fd_ = -1;
  bool committed_ = false;
};

/// True if `dir` is an output set that OutputDirectory may replace: absent, empty, or a
/// shipman output set holding only what shipman wrote. Otherwise false, with `why` saying
/// what is in the way.
bool replaceable_output_directory(const std::filesystem::path& dir, std::string& why);

}  // namespace shipman
