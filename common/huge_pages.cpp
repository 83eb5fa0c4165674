// Transparent huge pages (see huge_pages.h).
#include "common/huge_pages.h"

#include <algorithm>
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

size_t moveHugePages(const void* from, size_t size, void* to, size_t room) {
  size_t moved = 0;
#if defined(__linux__) && defined(MREMAP_FIXED)
  const auto up = [](std::uintptr_t a) {
    return (a + kHugePageSize - 1) / kHugePageSize * kHugePageSize;
  };
  const auto down = [](std::uintptr_t a) { return a / kHugePageSize * kHugePageSize; };
  const auto f = reinterpret_cast<std::uintptr_t>(from), t = reinterpret_cast<std::uintptr_t>(to);
  const std::uintptr_t fb = up(f), fe = down(f + size), tb = up(t), te = down(t + room);
  if (fe > fb && te > tb) {
    const size_t n = std::min(fe - fb, te - tb);
    void* src = reinterpret_cast<void*>(fb);
    if (mremap(src, n, n, MREMAP_MAYMOVE | MREMAP_FIXED, reinterpret_cast<void*>(tb)) !=
        MAP_FAILED) {
      // The range left unmapped gets fresh pages back (untouched, they cost nothing).
      mmap(src, n, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0);
      adviseHugePages(src, n);
      moved = n;
    }
  }
  if (moved) {
    const auto fbp = reinterpret_cast<const char*>(up(f)) + moved;
    releaseHugePages(fbp, size_t(static_cast<const char*>(from) + size - fbp));
    return moved;
  }
#else
  (void)to, (void)room;
#endif
  releaseHugePages(from, size);
  return moved;
}

void* allocateHugePages(size_t size) {
  void* p = std::aligned_alloc(kHugePageSize, size);
  if (p) adviseHugePages(p, size);
  return p;
}

}  // namespace geovm
