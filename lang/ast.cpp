// The arena's slow path (see ast.h): new blocks, geometrically larger, the big ones
// 2 MiB-aligned and advised as huge pages (a script of 200,000 points builds a few
// hundred MiB of nodes; huge pages cut the page faults that would dominate).
#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <string>

#include "common/huge_pages.h"
#include "lang/ast.h"

namespace geovm::lang {

double Number::value(const Program& p) const {
  const char* b = p.source.data() + loc.begin + literalAt;
  const char* e = p.source.data() + loc.end;
  double v = 0;
  auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e) v = std::strtod(std::string(b, e).c_str(), nullptr);
  return negated ? -v : v;
}

namespace {
constexpr size_t kMaxBlock = 8 * 1024 * 1024;
constexpr size_t kHuge = kHugePageSize;
}  // namespace

void Arena::expect(size_t bytes) {
  while (firstBlock_ < kMaxBlock && firstBlock_ < bytes) firstBlock_ *= 2;
}

Arena::~Arena() {
  for (const BlockInfo& b : blocks_) std::free(b.p);
}

void* Arena::grow(Region& r, size_t n, size_t align) {
  size_t size = r.lastBlock ? std::min(r.lastBlock * 2, kMaxBlock) : firstBlock_;
  while (size < n + align) size *= 2;
  char* p;
  if (size >= kHuge) {
    p = static_cast<char*>(allocateHugePages(size));
  } else {
    p = static_cast<char*>(std::malloc(size));
  }
  if (!p) throw std::bad_alloc();
  blocks_.push_back({p, size});
  r.cur = p;
  r.cap = size;
  r.lastBlock = size;
  size_t start = (reinterpret_cast<uintptr_t>(p) + align - 1) & ~(uintptr_t(align) - 1);
  r.used = (start - reinterpret_cast<uintptr_t>(p)) + n;
  return p + (start - reinterpret_cast<uintptr_t>(p));
}

}  // namespace geovm::lang
