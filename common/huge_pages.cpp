// Transparent huge pages (see huge_pages.h).
#include "common/huge_pages.h"

#include <cstdint>
#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace geovm {

namespace {

// Applies `advice` to the whole huge pages inside [p, p + size).
void adviseWholeHugePages(const void* p, size_t size, int advice) {
#if defined(__linux__)
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t begin = (a + kHugePageSize - 1) / kHugePageSize * kHugePageSize;
  const std::uintptr_t end = (a + size) / kHugePageSize * kHugePageSize;
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, advice);
#else
  (void)p, (void)size, (void)advice;
#endif
}

}  // namespace

void adviseHugePages(const void* p, size_t size) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  adviseWholeHugePages(p, size, MADV_HUGEPAGE);
#else
  (void)p, (void)size;
#endif
}

void releaseHugePages(const void* p, size_t size) {
#if defined(__linux__)
  adviseWholeHugePages(p, size, MADV_DONTNEED);
#else
  (void)p, (void)size;
#endif
}

void* allocateHugePages(size_t size) {
  void* p = std::aligned_alloc(kHugePageSize, size);
  if (p) adviseHugePages(p, size);
  return p;
}

}  // namespace geovm
