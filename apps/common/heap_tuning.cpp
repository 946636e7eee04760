#include "heap_tuning.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#endif

#if defined(__SANITIZE_ADDRESS__)
#define SHIPMAN_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SHIPMAN_ASAN 1
#endif
#endif

namespace shipman {

void back_heap_with_huge_pages() {
#if defined(__GLIBC__) && !defined(SHIPMAN_ASAN)
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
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
