#pragma once
#include <csignal>
#include <filesystem>
#include <string_view>

namespace shipman {

/// Writes `content` to `path` atomically: to a temporary file in the same directory,
/// flushed, then renamed over `path`. On any failure the temporary is removed, `path`
/// is left as it was, and OutputError is thrown naming the path and the reason.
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
