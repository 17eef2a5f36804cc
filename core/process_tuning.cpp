#include "core/process_tuning.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace simchair {
namespace {

// Skipped when the allocator is not glibc's brk heap (the probe is not just
// below the heap's top).
void BackTheHeapWithHugePages() {
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  constexpr std::size_t kPad = std::size_t{64} << 20;
  mallopt(M_TOP_PAD, static_cast<int>(kPad));
  void* probe = std::malloc(std::size_t{1} << 20);  // larger than the heap's free top: grows it by 1 MB + the pad
  const auto p = reinterpret_cast<std::uintptr_t>(probe);
  const auto top = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  if (probe != nullptr && p < top && top - p <= kPad + 2 * kHugePage) {
    const std::uintptr_t begin = (p + kHugePage - 1) & ~(kHugePage - 1), end = top & ~(kHugePage - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
  std::free(probe);
}

}  // namespace

void TuneAllocatorForLargeSolves() {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  BackTheHeapWithHugePages();
}

}  // namespace simchair
