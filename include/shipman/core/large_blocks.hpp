#pragma once
/// An allocator for the few very large arrays of a run (trajectories: ~120 bytes a
/// sample, tens of thousands of samples). Blocks of 2 MiB or more are 2 MiB-aligned and
/// marked for transparent huge pages (madvise(MADV_HUGEPAGE)), so that the kernel maps
/// them in 2 MiB at a time instead of faulting them in 4 KiB page by page: on this
/// machine a fresh process spent 2/3 of a classic prediction in page faults
/// (bench/README.md). Smaller blocks come from operator new. Stateless.

#include <cstddef>
#include <new>

namespace shipman {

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
