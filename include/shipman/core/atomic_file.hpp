#pragma once
#include <csignal>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shipman {

/// A file's content as pieces, rendered and written one after another so that a large
/// file is never whole in memory: render(i, text) appends piece i (0 <= i < pieces) to
/// `text`.
struct PiecewiseContent {
  std::size_t pieces = 1;
  std::function<void(std::size_t piece, std::string& text)> render;
};

/// A set of output files that replace their predecessors together. add() writes each
/// file's content to a temporary name in the file's own directory, on the calling thread;
/// reserve() makes such a temporary for a file that someone else writes. commit() renames
/// them all into place, in the order added, after checking that no target is a directory
/// and that every reserved temporary is still there (the failures to expect; a directory
/// changed under the run could still fail a later rename after earlier ones). A failed
/// add(), reserve() or commit() throws OutputError naming the path, the step and the
/// reason (or rethrows what a renderer threw) and empties the set; a set destroyed before
/// commit() removes its temporaries, so no file of a failed run is replaced or
/// half-written. The files are not forced to disk (no fsync, which cost more than the
/// whole rest of a classic run here): the replacement is atomic for a run that fails or is
/// interrupted, while a system crash can lose what the kernel had not yet written back, as
/// for any ordinary file. Not thread-safe: one set per writer.
class OutputFiles {
 public:
  OutputFiles() = default;
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  void add(const std::filesystem::path& path, std::string_view content);
  /// Writes each file's pieces in order, rendering each into one buffer that is reused.
  void add(const std::vector<std::pair<std::filesystem::path, PiecewiseContent>>& files);
  /// Creates an empty temporary file (mode 0644) beside `target` and returns its path, for
  /// a writer that opens files by name (a PLplot driver, say) to write in its place, before
  /// commit(). commit() renames it over `target` like the others (left unwritten, it
  /// replaces `target` with an empty file; removed, it fails the set before any rename); a
  /// failed or abandoned set removes it. The temporary's name hides it (".name.tmp-XXXXXX")
  /// and does not end in target's extension. Throws OutputError if it cannot be created.
  std::filesystem::path reserve(const std::filesystem::path& target);
  /// Renames each file over its path, in the order added.
  void commit();

 private:
  struct Pending {
    std::filesystem::path path;
    std::string temporary;
    int fd = -1;  // -1 once closed, and for a reserved file
  };
  Pending& create(const std::filesystem::path& path);
  [[noreturn]] void fail(const Pending& file, const char* what, int error);
  void discard() noexcept;
  std::vector<Pending> files_;
};

/// One file written atomically: an OutputFiles set of one, committed.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// While alive, SIGINT, SIGTERM, SIGHUP and SIGQUIT are held back (blocked for this
/// thread; the program's other threads must not be writing outputs) and delivered when
/// it is destroyed. Wrap the writing of a set of outputs in one: an interrupt then
/// leaves either all the previous files or all the new ones, and no temporary file.
class DeferredSignals {
 public:
  DeferredSignals();
  ~DeferredSignals();
  DeferredSignals(const DeferredSignals&) = delete;
  DeferredSignals& operator=(const DeferredSignals&) = delete;

 private:
  sigset_t saved_;  // the signal mask before
};

}  // namespace shipman
