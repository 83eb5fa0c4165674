// The point grid (see point_grid.h).
#include "common/numerics/point_grid.h"

#include <algorithm>

namespace geovm::numerics {

PointGrid::PointGrid(double cellSize) : cellSize_(cellSize), slots_(1024) {}

// The cell index of a coordinate, clamped so that far or non-finite values (a tiny cell
// size) stay well defined: equal coordinates always share a cell.
std::int64_t PointGrid::cell(double v) const {
  constexpr double kLimit = 4.0e18;
  const double c = std::floor(v / cellSize_);
  if (!(c > -kLimit)) return -std::int64_t(kLimit);
  if (c > kLimit) return std::int64_t(kLimit);
  return std::int64_t(c);
}

void PointGrid::range(const double x[3], double r, std::int64_t lo[3], std::int64_t hi[3]) const {
  for (int d = 0; d < 3; ++d) lo[d] = cell(x[d] - r), hi[d] = cell(x[d] + r);
}

size_t PointGrid::hash(const Key& k) {
  // splitmix64's finaliser over the three cell indices.
  std::uint64_t h = 0;
  for (std::int64_t c : k) {
    h += std::uint64_t(c) + 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
    h ^= h >> 31;
  }
  return size_t(h);
}

size_t PointGrid::slotOf(const Key& k) const {
  const size_t mask = slots_.size() - 1;
  for (size_t i = hash(k) & mask;; i = (i + 1) & mask)
    if (slots_[i].head < 0 || slots_[i].key == k) return i;
}

// Rehashes into a table of at least `cells` slots for cells occupying at most 70% of it
// (a power of two; the cells' order in queries never depends on the table).
void PointGrid::grow(size_t cells) {
  size_t size = slots_.size();
  while (10 * cells > 7 * size) size *= 2;
  if (size == slots_.size()) return;
  std::vector<Slot> old(size);
  old.swap(slots_);
  for (const Slot& s : old)
    if (s.head >= 0) slots_[slotOf(s.key)] = s;
}

void PointGrid::reserve(size_t n) {
  // Geometric growth: callers reserve entity by entity, and an exact reserve each time
  // would copy every entry again.
  if (entries_.size() + n > entries_.capacity())
    entries_.reserve(std::max(entries_.size() + n, 2 * entries_.capacity()));
  grow(used_ + n);
}

void PointGrid::insert(std::uint64_t id, const double x[3]) {
  if (10 * (used_ + 1) > 7 * slots_.size()) grow(used_ + 1);
  const Key k{cell(x[0]), cell(x[1]), cell(x[2])};
  Slot& s = slots_[slotOf(k)];
  const std::int32_t e = std::int32_t(entries_.size());
  entries_.push_back({id, {x[0], x[1], x[2]}, -1});
  if (s.head < 0) {
    s.key = k, s.head = e, ++used_;
  } else {
    entries_[s.tail].next = e;
  }
  s.tail = e;
}

std::uint64_t PointGrid::nearest(const double x[3], double r, std::uint64_t none) const {
  std::uint64_t best = none;
  double bestDist = r;
  const Slot* bestCell = nullptr;
  std::int64_t lo[3], hi[3];
  range(x, r, lo, hi);
  for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      for (std::int64_t k = lo[2]; k <= hi[2]; ++k) {
        const Slot& s = slots_[slotOf({i, j, k})];
        for (std::int32_t e = s.head; e >= 0; e = entries_[e].next) {
          const double* p = entries_[e].x;
          const double d =
              std::max({std::abs(p[0] - x[0]), std::abs(p[1] - x[1]), std::abs(p[2] - x[2])});
          // A tie goes to a later cell, never to a later point of the same cell.
          if (d < bestDist || (d == bestDist && bestCell != &s))
            bestDist = d, best = entries_[e].id, bestCell = &s;
        }
      }
  return best;
}

}  // namespace geovm::numerics
