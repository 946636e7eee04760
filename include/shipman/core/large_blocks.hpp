#pragma once
/// An allocator for the few very large arrays of a run (trajectories: 120 bytes a sample,
/// up to tens of thousands of samples), on memory the kernel maps 2 MiB at a time
/// (transparent huge pages, madvise(MADV_HUGEPAGE)) instead of faulting it in 4 KiB page
/// by page: a 4 KiB page fault costs about 12 us on this machine, and a fresh process
/// spent 2/3 of a classic prediction in them (bench/README.md). Blocks under 64 KiB come
/// from operator new; 64 KiB to 1 MiB from a pool of huge-page chunks that keeps freed
/// blocks for reuse (a growing vector's old buffers serve the next trajectory); larger
/// ones are 2 MiB-aligned blocks of their own. Thread-safe.

#include <cstddef>
#include <new>

namespace shipman {

/// For a program (not a library) to call first thing in main(): grows glibc's main heap
/// by 64 MiB at once and marks that for transparent huge pages, keeps freed memory for
/// reuse rather than giving it back, and serves blocks up to 32 MiB from the heap. A
/// classic prediction's JSON tree and strings then take a quarter of the page faults and
/// about 2 ms instead of 6-9 (bench/README.md). Does nothing without glibc or under
/// AddressSanitizer; without THP the heap is an ordinary one.
void back_heap_with_huge_pages();

void* allocate_large_block(std::size_t bytes);
void free_large_block(void* p, std::size_t bytes) noexcept;

template <class T>
struct LargeBlockAllocator {
  using value_type = T;
  LargeBlockAllocator() = default;
  template <class U>
  LargeBlockAllocator(const LargeBlockAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocate_large_block(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { free_large_block(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const LargeBlockAllocator<U>&) const noexcept { return true; }
};

}  // namespace shipman
