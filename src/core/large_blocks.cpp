#include "shipman/core/large_blocks.hpp"

#include <cstdlib>
#include <sys/mman.h>

namespace shipman {
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
}

void* allocate_large_block(std::size_t bytes) {
  if (bytes < kHugePage) return ::operator new(bytes);
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (!p) throw std::bad_alloc();
  ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: without THP it is a plain block
  return p;
}

void free_large_block(void* p, std::size_t bytes) noexcept {
  if (bytes < kHugePage)
    ::operator delete(p);
  else
    std::free(p);
}

}  // namespace shipman
