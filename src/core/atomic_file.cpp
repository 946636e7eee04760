#include "shipman/core/atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fcntl.h>
#include <mutex>
#include <string>
#include <sys/stat.h>
#include <system_error>
#include <thread>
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

void OutputFiles::add(const std::vector<std::pair<std::filesystem::path, PiecewiseContent>>& files,
                      unsigned threads) {
  try {
    write_pieces(files, threads);
  } catch (...) {
    discard();
    throw;
  }
}

void OutputFiles::write_pieces(const std::vector<std::pair<std::filesystem::path, PiecewiseContent>>& files,
                               unsigned threads) {
  const std::size_t first = files_.size();
  struct Job {
    std::size_t file, piece;
  };
  std::vector<Job> jobs;
  for (std::size_t f = 0; f < files.size(); ++f) {
    create(files[f].first);
    for (std::size_t k = 0; k < files[f].second.pieces; ++k) jobs.push_back({f, k});
  }

  // Workers render job j into slot j % slots.size() once the writer (this thread) has
  // written job j - slots.size(); the writer takes the slots in order.
  struct Slot {
    std::string text;
    bool ready = false;
    std::exception_ptr exception;
  };
  const std::size_t workers = std::min<std::size_t>(threads, jobs.size());
  std::vector<Slot> slots(std::max<std::size_t>(2 * workers, 1));
  for (Slot& s : slots) s.text.reserve(std::size_t{256} << 10);  // here, from this thread's heap
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t next = 0, written = 0;
  bool stop = false;
  auto render = [&](std::size_t j, Slot& slot) {
    slot.text.clear();
    try {
      files[jobs[j].file].second.render(jobs[j].piece, slot.text);
    } catch (...) {
      slot.exception = std::current_exception();
    }
  };
  auto work = [&] {
    std::unique_lock lock(mutex);
    for (;;) {
      const std::size_t j = next++;
      if (j >= jobs.size()) return;
      changed.wait(lock, [&] { return stop || j < written + slots.size(); });
      if (stop) return;
      Slot& slot = slots[j % slots.size()];
      lock.unlock();
      render(j, slot);
      lock.lock();
      slot.ready = true;
      changed.notify_all();
    }
  };

  std::vector<std::jthread> pool;  // they inherit this thread's signal mask
  pool.reserve(workers);
  // Declared after the pool, so destroyed before it joins: however this function is left,
  // the workers are told to stop, and none waits for ever.
  struct StopWorkers {
    std::mutex& mutex;
    std::condition_variable& changed;
    bool& stop;
    ~StopWorkers() {
      const std::lock_guard lock(mutex);
      stop = true;
      changed.notify_all();
    }
  } stop_workers{mutex, changed, stop};
  try {
    for (std::size_t t = 0; t < workers; ++t) pool.emplace_back(work);
  } catch (const std::system_error&) {
    // Fewer threads than asked for (a thread limit): those started do the work, or, with
    // none, this thread renders each piece before writing it.
  }

  std::unique_lock lock(mutex);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    Slot& slot = slots[j % slots.size()];
    if (pool.empty()) {
      render(j, slot);
      slot.ready = true;
    }
    changed.wait(lock, [&] { return slot.ready; });
    lock.unlock();
    if (slot.exception) std::rethrow_exception(slot.exception);
    Pending& file = files_[first + jobs[j].file];
    if (!write_all(file.fd, slot.text.data(), slot.text.size())) fail(file, "write", errno);
    lock.lock();
    slot.ready = false;
    ++written;
    changed.notify_all();
  }
}

void OutputFiles::commit() {
  for (Pending& f : files_) {
    const int closed = ::close(f.fd);
    f.fd = -1;
    if (closed != 0) fail(f, "close", errno);
  }
  // A rename over a directory is the one failure to expect once every temporary is
  // written beside its target; caught here, before any file is replaced.
  for (const Pending& f : files_) {
    struct stat target {};
    if (::lstat(f.path.c_str(), &target) == 0 && S_ISDIR(target.st_mode)) fail(f, "rename", EISDIR);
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
