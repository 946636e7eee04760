#include "shipman/core/output_directory.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include "shipman/core/atomic_file.hpp"
#include "shipman/core/errors.hpp"

namespace shipman {
namespace fs = std::filesystem;

namespace {

std::string reason(int error) { return std::strerror(error); }

[[noreturn]] void refuse(const fs::path& dir, const std::string& why) {
  throw OutputError("cannot write " + dir.string() + ": " + why);
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }
bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

/// A hidden temporary of OutputFiles (".NAME.tmp-XXXXXX"), which a killed run of an
/// earlier version could leave.
bool is_output_temporary(std::string_view name) {
  const auto at = name.rfind(".tmp-");
  return name.size() > 1 && name[0] == '.' && at != std::string_view::npos && name.size() - at == 11;
}

/// A top-level entry that a shipman version before the manifest wrote: `predict -o`'s
/// report, JSON, CSV histories, plots and report.html; `study -o` and `merge -o`'s
/// summary files and their plots/ and cases/ directories.
bool is_legacy_output(std::string_view name, bool directory) {
  if (directory) return name == "plots" || name == "cases";
  for (std::string_view n : {"report.txt", "results.json", "report.html", "study.json", "summary.csv", "statistics.csv"})
    if (name == n) return true;
  if (is_output_temporary(name)) return true;
  bool known_extension = false;
  for (std::string_view ext : {".csv", ".svg", ".png", ".pdf"}) known_extension |= ends_with(name, ext);
  if (!known_extension) return false;
  for (std::string_view stem : {"turning_", "zigzag", "spiral", "pull_out", "reverse_spiral", "speed"})
    if (starts_with(name, stem)) return true;
  return false;
}

/// The entries of `dir`, relative, recursively, directories with a trailing "/"; sorted.
std::vector<std::string> entries_of(const fs::path& dir) {
  std::vector<std::string> out;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    std::string rel = it->path().lexically_relative(dir).generic_string();
    if (it->is_directory() && !it->is_symlink()) rel += "/";
    out.push_back(std::move(rel));
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The entries a manifest lists, or false if `file` is not a shipman manifest.
bool read_manifest(const fs::path& file, std::set<std::string>& entries) {
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line) || line != "shipman output set") return false;
  bool listing = false;
  while (std::getline(in, line)) {
    if (listing) entries.insert(line);
    else if (line == "entries:") listing = true;
  }
  return listing;
}

/// fsync of a path (a file or a directory), opened read-only: false with errno set.
bool sync_path(const fs::path& path, bool directory) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | (directory ? O_DIRECTORY : 0));
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  errno = error;
  return ok;
}

void remove_quietly(const fs::path& path) {
  std::error_code ec;
  fs::remove_all(path, ec);
}

/// `dir` absolute, symlinks resolved, without a trailing "/"; empty with `why` set if it
/// is the root, the current directory or one of its ancestors, or cannot be resolved.
fs::path resolve(const fs::path& given, std::string& why) {
  if (given.empty()) {
    why = "no directory given";
    return {};
  }
  std::error_code ec;
  fs::path resolved = fs::weakly_canonical(fs::absolute(given, ec), ec);
  if (ec) {
    why = "cannot resolve the path: " + ec.message();
    return {};
  }
  if (!resolved.has_filename()) resolved = resolved.parent_path();  // "out/" -> "out"
  if (resolved == resolved.root_path() || !resolved.has_filename()) {
    why = "the root directory cannot be an output directory";
    return {};
  }
  const fs::path cwd = fs::weakly_canonical(fs::current_path(ec), ec);
  if (!ec) {
    const auto rel = cwd.lexically_relative(resolved);
    if (!rel.empty() && *rel.begin() != "..") {
      why = "it is the current directory or holds it; shipman replaces an output directory as a whole, so give a "
            "new or dedicated directory (e.g. -o out)";
      return {};
    }
  }
  return resolved;
}

}  // namespace

bool replaceable_output_directory(const fs::path& given, std::string& why) {
  const fs::path dir = resolve(given, why);
  if (dir.empty()) return false;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (!fs::exists(st)) return true;
  if (!fs::is_directory(st)) {
    why = "it exists and is not a directory";
    return false;
  }
  std::vector<std::string> entries;
  try {
    entries = entries_of(dir);
  } catch (const fs::filesystem_error& e) {
    why = std::string("cannot read what it holds: ") + e.code().message();
    return false;
  }
  if (entries.empty()) return true;
  const std::string manifest(kOutputManifest);
  std::set<std::string> listed;
  const auto not_ours = [&](const std::string& entry) {
    why = "it holds " + entry + ", which shipman did not write; shipman replaces an output directory as a whole, so "
          "it writes only into a new or empty directory or one of its own output sets (move that away, or choose "
          "another directory)";
    return false;
  };
  if (std::find(entries.begin(), entries.end(), manifest) != entries.end()) {
    if (!read_manifest(dir / manifest, listed)) return not_ours(manifest);
    for (const auto& e : entries)
      if (e != manifest && !listed.count(e)) return not_ours(e);
    return true;
  }
  // Written before the manifest existed: recognized by the names shipman gives.
  bool has_results = false;
  for (const auto& e : entries) {
    const auto slash = e.find('/');
    const std::string top = e.substr(0, slash);
    if (slash != std::string::npos && slash + 1 < e.size()) continue;  // inside plots/ or cases/: judged by its top
    if (!is_legacy_output(top, slash != std::string::npos)) return not_ours(e);
    has_results |= top == "results.json" || top == "study.json";
  }
  if (!has_results) return not_ours(entries.front());
  return true;
}

OutputDirectory::OutputDirectory(const fs::path& dir, std::string_view kind) : given_(dir), kind_(kind) {
  std::string why;
  const fs::path resolved = resolve(dir, why);
  if (resolved.empty()) refuse(dir, why);
  parent_ = resolved.parent_path();
  name_ = resolved.filename().string();

  std::error_code ec;
  fs::create_directories(parent_, ec);
  if (ec) throw OutputError("cannot create output directory " + dir.string() + ": cannot create " + parent_.string() +
                            ": " + ec.message());
  parent_fd_ = ::open(parent_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (parent_fd_ < 0) throw OutputError("cannot create output directory " + dir.string() + ": " + reason(errno));
  try {
    const std::string lock = "." + name_ + ".lock";
    lock_fd_ = ::openat(parent_fd_, lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd_ < 0) refuse(dir, "cannot create the lock file " + (parent_ / lock).string() + ": " + reason(errno));
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno == EWOULDBLOCK)
        refuse(dir, "another shipman run is writing it (it holds " + (parent_ / lock).string() +
                        "); wait for that run to end, or choose another directory");
      refuse(dir, "cannot lock " + (parent_ / lock).string() + ": " + reason(errno));
    }
    // What killed runs into this directory left: theirs, since we hold the lock.
    const std::string staging_prefix = "." + name_ + ".staging-", old_prefix = "." + name_ + ".old-";
    for (const auto& entry : fs::directory_iterator(parent_, ec)) {
      const std::string n = entry.path().filename().string();
      if (starts_with(n, staging_prefix) || starts_with(n, old_prefix)) remove_quietly(entry.path());
    }
    if (!replaceable_output_directory(resolved, why)) refuse(dir, why);
    std::string staging = (parent_ / (staging_prefix + "XXXXXX")).string();
    if (::mkdtemp(staging.data()) == nullptr)
      throw OutputError("cannot create output directory " + dir.string() + ": cannot create " + staging + ": " +
                        reason(errno));
    staging_ = staging;
    ::chmod(staging_.c_str(), 0755);  // mkdtemp's 0700, opened to what mkdir would give
  } catch (...) {
    if (lock_fd_ >= 0) ::close(lock_fd_);
    ::close(parent_fd_);
    throw;
  }
}

OutputDirectory::~OutputDirectory() {
  if (!committed_ && !staging_.empty()) remove_quietly(staging_);
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
  if (parent_fd_ >= 0) ::close(parent_fd_);
}

fs::path OutputDirectory::final_path(const fs::path& staged) const {
  return given_ / staged.lexically_relative(staging_);
}

std::string OutputDirectory::name_in_message(std::string message) const {
  const std::string from = staging_.string(), to = given_.string();
  for (auto at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size()))
    message.replace(at, from.size(), to);
  return message;
}

void OutputDirectory::commit() {
  if (committed_) return;
  const auto fail = [&](const std::string& what, int error) {
    throw OutputError("cannot write " + given_.string() + ": " + what + ": " + reason(error) +
                      " (the previous contents are unchanged)");
  };
  // The manifest: what this set holds, so that the next run knows it may replace it.
  std::vector<std::string> entries;
  try {
    entries = entries_of(staging_);
  } catch (const fs::filesystem_error& e) {
    fail("cannot list " + staging_.string(), e.code().value());
  }
  std::ostringstream manifest;
  manifest << "shipman output set\nwritten by: shipman " << kind_
           << "\nThis directory is replaced as a whole by the next shipman run into it (docs/faults.md).\nentries:\n";
  for (const auto& e : entries) manifest << e << "\n";
  write_file_atomically(staging_ / kOutputManifest, manifest.str());
  entries.push_back(std::string(kOutputManifest));

  // Every file, then every directory deepest first, then the staging directory itself.
  // Interruptible (it can take seconds for a large set): the target is untouched until the
  // swap below, and the next run removes the staging directory.
  for (const auto& e : entries)
    if (e.back() != '/' && !sync_path(staging_ / e, false)) fail("cannot force " + e + " to disk", errno);
  for (auto it = entries.rbegin(); it != entries.rend(); ++it)
    if (it->back() == '/' && !sync_path(staging_ / *it, true)) fail("cannot force " + *it + " to disk", errno);
  if (!sync_path(staging_, true)) fail("cannot force " + staging_.string() + " to disk", errno);

  const DeferredSignals defer;  // from here on an interrupt waits for the set to be in place

  const std::string staged = staging_.filename().string();
  struct stat st {};
  const bool exists = ::fstatat(parent_fd_, name_.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
  bool old_in_staging = false;  // after an exchange the previous set is at staging_
  fs::path old_aside;
  if (exists) {
    if (::renameat2(parent_fd_, staged.c_str(), parent_fd_, name_.c_str(), RENAME_EXCHANGE) == 0) {
      old_in_staging = true;
    } else if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) {
      // No RENAME_EXCHANGE here (NFS, say): the previous set aside, then the new one in.
      std::string aside = (parent_ / ("." + name_ + ".old-XXXXXX")).string();
      if (::mkdtemp(aside.data()) == nullptr) fail("cannot create " + aside, errno);
      old_aside = aside;
      if (std::rename((parent_ / name_).c_str(), aside.c_str()) != 0) {
        const int error = errno;
        remove_quietly(old_aside);
        fail("cannot move the previous set aside", error);
      }
      if (std::rename(staging_.c_str(), (parent_ / name_).c_str()) != 0) {
        const int error = errno;
        std::rename(aside.c_str(), (parent_ / name_).c_str());  // put it back
        fail("cannot put the new set in place", error);
      }
    } else {
      fail("cannot put the new set in place", errno);
    }
  } else if (::renameat2(parent_fd_, staged.c_str(), parent_fd_, name_.c_str(), RENAME_NOREPLACE) != 0) {
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) fail("cannot put the new set in place", errno);
    if (::renameat(parent_fd_, staged.c_str(), parent_fd_, name_.c_str()) != 0) fail("cannot put the new set in place", errno);
  }
  committed_ = true;
  ::fsync(parent_fd_);  // the rename itself: after a power loss the new set, not the old
  if (old_in_staging) remove_quietly(staging_);
  if (!old_aside.empty()) remove_quietly(old_aside);
}

}  // namespace shipman
