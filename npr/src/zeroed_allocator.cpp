#include "npr/zeroed_allocator.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

namespace npr {
namespace {

// Below this, calloc (which zeroes small blocks itself) is cheaper than a mapping of our own.
constexpr std::size_t kMapFrom = std::size_t(1) << 20;
constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;

}  // namespace

void* allocateZeroed(std::size_t bytes) {
  if (bytes < kMapFrom) {
    void* p = std::calloc(bytes ? bytes : 1, 1);
    if (!p) throw std::bad_alloc();
    return p;
  }
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  // A hint, before any page is touched: 4 KiB page faults on a 200³ float volume cost more than
  // sampling the steam adaptively.
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(p), end = begin + bytes;
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1), last = end & ~(kHugePage - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  return p;
}

void releaseZeroed(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  if (bytes < kMapFrom) std::free(p);
  else ::munmap(p, bytes);
}

}  // namespace npr
