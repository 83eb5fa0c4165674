// The arena's slow path (see ast.h): new blocks, geometrically larger, the big ones
// 2 MiB-aligned and advised as huge pages (a script of 200,000 points builds a few
// hundred MiB of nodes; huge pages cut the page faults that would dominate).
#include <sys/mman.h>

#include <algorithm>

#include <cstdlib>

#include "lang/ast.h"

namespace geovm::lang {

namespace {
constexpr size_t kFirstBlock = 64 * 1024;
constexpr size_t kMaxBlock = 8 * 1024 * 1024;
constexpr size_t kHuge = 2 * 1024 * 1024;
}  // namespace

Arena::~Arena() {
  for (const BlockInfo& b : blocks_) std::free(b.p);
}

void* Arena::grow(size_t n, size_t align) {
  size_t size = blocks_.empty() ? kFirstBlock : std::min(blocks_.back().size * 2, kMaxBlock);
  while (size < n + align) size *= 2;
  char* p;
  if (size >= kHuge) {
    p = static_cast<char*>(std::aligned_alloc(kHuge, size));
    if (p) madvise(p, size, MADV_HUGEPAGE);
  } else {
    p = static_cast<char*>(std::malloc(size));
  }
  if (!p) throw std::bad_alloc();
  blocks_.push_back({p, size});
  cur_ = p;
  cap_ = size;
  size_t start = (reinterpret_cast<uintptr_t>(p) + align - 1) & ~(uintptr_t(align) - 1);
  used_ = (start - reinterpret_cast<uintptr_t>(p)) + n;
  return p + (start - reinterpret_cast<uintptr_t>(p));
}

}  // namespace geovm::lang
