#include "shipman/core/large_blocks.hpp"

#include <array>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <mutex>
#include <sys/mman.h>
#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace shipman {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kSmallest = std::size_t{64} << 10;  // below this, operator new
constexpr std::size_t kClasses = 5;                       // 64, 128, 256, 512 KiB, 1 MiB
constexpr std::size_t kChunk = 4 * kHugePage;             // carved into blocks of one class or another

#if defined(__SANITIZE_ADDRESS__)
#define SHIPMAN_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SHIPMAN_ASAN 1
#endif
#endif
#if defined(SHIPMAN_ASAN)
constexpr bool kPooled = false;  // AddressSanitizer must see every block come and go
#else
constexpr bool kPooled = true;
#endif

/// Blocks of 64 KiB to 1 MiB, in power-of-two classes, carved from huge-page chunks and
/// kept for reuse when freed: a growing trajectory's discarded buffers serve the next one,
/// so a process faults in its peak, not the sum of every buffer it ever held. The chunks
/// are never returned to the system.
class Pool {
 public:
  static Pool& instance() {
    static Pool* pool = new Pool;  // never destroyed: blocks may be freed during exit
    return *pool;
  }
  static std::size_t class_of(std::size_t bytes) {
    std::size_t k = 0;
    while ((kSmallest << k) < bytes) ++k;
    return k;
  }
  void* allocate(std::size_t k) {
    const std::lock_guard lock(mutex_);
    if (FreeBlock* block = free_[k]) {
      free_[k] = block->next;
      return block;
    }
    const std::size_t size = kSmallest << k;
    if (static_cast<std::size_t>(end_ - next_) < size) new_chunk();
    void* p = next_;
    next_ += size;
    return p;
  }
  void release(void* p, std::size_t k) noexcept {
    const std::lock_guard lock(mutex_);
    free_[k] = new (p) FreeBlock{free_[k]};  // the free list lives in the free blocks
  }

 private:
  void new_chunk() {
    // Over-allocate by a huge page to align the chunk on one; trim the ends.
    void* raw = ::mmap(nullptr, kChunk + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto base = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (base + kHugePage - 1) / kHugePage * kHugePage;
    if (aligned > base) ::munmap(raw, aligned - base);
    if (const std::uintptr_t tail = base + kChunk + kHugePage - (aligned + kChunk); tail > 0)
      ::munmap(reinterpret_cast<void*>(aligned + kChunk), tail);
    next_ = reinterpret_cast<char*>(aligned);
    end_ = next_ + kChunk;
    ::madvise(next_, kChunk, MADV_HUGEPAGE);  // advice only: without THP these are plain pages
  }
  struct FreeBlock {
    FreeBlock* next;
  };
  std::mutex mutex_;
  std::array<FreeBlock*, kClasses> free_{};
  char* next_ = nullptr;
  char* end_ = nullptr;
};

}  // namespace

void* allocate_large_block(std::size_t bytes) {
  if (bytes < kSmallest || !kPooled) return ::operator new(bytes);
  if (bytes <= (kSmallest << (kClasses - 1))) return Pool::instance().allocate(Pool::class_of(bytes));
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (!p) throw std::bad_alloc();
  ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: without THP it is a plain block
  return p;
}

void free_large_block(void* p, std::size_t bytes) noexcept {
  if (bytes < kSmallest || !kPooled)
    ::operator delete(p);
  else if (bytes <= (kSmallest << (kClasses - 1)))
    Pool::instance().release(p, Pool::class_of(bytes));
  else
    std::free(p);
}

void back_heap_with_huge_pages() {
#if defined(__GLIBC__) && !defined(SHIPMAN_ASAN)
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);  // blocks up to 32 MiB from the heap, where freed ones are reused
  ::mallopt(M_TRIM_THRESHOLD, 1 << 30);   // and not given back to the system between maneuvers
  // Grow the heap by 64 MiB once, and advise that: later growth, and the other threads'
  // arenas, are left at glibc's default padding.
  ::mallopt(M_TOP_PAD, 64 << 20);
  const auto start = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  void* volatile probe = std::malloc(std::size_t{1} << 20);  // larger than the initial heap: it grows
  std::free(probe);
  const auto end = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  ::mallopt(M_TOP_PAD, 128 << 10);  // glibc's default (DEFAULT_TOP_PAD)
  const std::uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
  if (start != static_cast<std::uintptr_t>(-1) && end > aligned)
    ::madvise(reinterpret_cast<void*>(aligned), end - aligned, MADV_HUGEPAGE);  // advice only
#endif
}

}  // namespace shipman
