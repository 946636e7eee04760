#include "shipman/core/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "shipman/core/errors.hpp"

namespace shipman {
namespace {

/// Writes everything to `fd`, retrying after interrupts and short writes; false with errno
/// set on failure.
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

OutputFiles::~OutputFiles() { discard(); }

void OutputFiles::discard() noexcept {
  for (Pending& f : files_) {
    if (f.fd >= 0) ::close(f.fd);
    f.fd = -1;
    if (!f.temporary.empty()) ::unlink(f.temporary.c_str());
  }
  files_.clear();
}

void OutputFiles::fail(const Pending& file, const char* what, int error) {
  const std::string message = "cannot write " + file.path.string() + ": " + what + ": " + std::strerror(error);
  discard();
  throw OutputError(message);
}

OutputFiles::Pending& OutputFiles::create(const std::filesystem::path& path) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::string name = ".";  // appended piecewise: "." + string trips GCC 12's -Wrestrict
  name += path.filename().string();
  name += ".tmp-XXXXXX";
  if (files_.size() == files_.capacity()) files_.reserve(2 * files_.size() + 8);  // the push_back below cannot throw
  Pending file{path, (dir / name).string(), -1};
  file.fd = ::mkostemp(file.temporary.data(), O_CLOEXEC);
  if (file.fd < 0) {
    const int error = errno;
    file.temporary.clear();  // nothing was created
    fail(file, "create", error);
  }
  files_.push_back(std::move(file));
  if (::fchmod(files_.back().fd, 0644) != 0) fail(files_.back(), "chmod", errno);
  return files_.back();
}

void OutputFiles::add(const std::filesystem::path& path, std::string_view content) {
  try {
    const Pending& file = create(path);
    if (!write_all(file.fd, content.data(), content.size())) fail(file, "write", errno);
  } catch (...) {
    discard();  // no half-added set: an exception leaves nothing to commit
    throw;
  }
}

void OutputFiles::add(const std::vector<std::pair<std::filesystem::path, PiecewiseContent>>& files) {
  try {
    std::string text;
    text.reserve(std::size_t{256} << 10);  // a history CSV's piece of 1024 rows is about 170 KB
    for (const auto& [path, content] : files) {
      const Pending& file = create(path);
      for (std::size_t k = 0; k < content.pieces; ++k) {
        text.clear();
        content.render(k, text);
        if (!write_all(file.fd, text.data(), text.size())) fail(file, "write", errno);
      }
    }
  } catch (...) {
    discard();
    throw;
  }
}

std::filesystem::path OutputFiles::reserve(const std::filesystem::path& target) {
  try {
    Pending& file = create(target);
    const int closed = ::close(file.fd);
    file.fd = -1;
    if (closed != 0) fail(file, "close", errno);
    return file.temporary;
  } catch (...) {
    discard();
    throw;
  }
}

void OutputFiles::commit() {
  for (Pending& f : files_) {
    if (f.fd < 0) continue;  // reserved: its writer has closed it
    const int closed = ::close(f.fd);
    f.fd = -1;
    if (closed != 0) fail(f, "close", errno);
  }
  // Checked before any file is replaced: a rename over a directory is the one failure to
  // expect once every temporary is written beside its target, and a reserved temporary
  // may have been removed or replaced by its writer.
  for (const Pending& f : files_) {
    struct stat st {};
    if (::lstat(f.path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) fail(f, "rename", EISDIR);
    if (::lstat(f.temporary.c_str(), &st) != 0) fail(f, "rename", errno);
    if (!S_ISREG(st.st_mode)) fail(f, "rename", S_ISDIR(st.st_mode) ? EISDIR : EINVAL);
  }
  for (Pending& f : files_) {
    if (std::rename(f.temporary.c_str(), f.path.c_str()) != 0) fail(f, "rename", errno);
    f.temporary.clear();  // in place: no longer ours to remove
  }
  files_.clear();
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  OutputFiles file;
  file.add(path, content);
  file.commit();
}

DeferredSignals::DeferredSignals() {
  sigset_t block;
  sigemptyset(&block);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&block, s);
  pthread_sigmask(SIG_BLOCK, &block, &saved_);
}

DeferredSignals::~DeferredSignals() { pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }

}  // namespace shipman
