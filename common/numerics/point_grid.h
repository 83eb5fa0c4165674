// A spatial hash of points for merging and finding points by position: the one point grid
// of geovm (geometry's Coherence, the mesh's Coherence Mesh and readers, the structured
// meshers' node look-up). Points go into cubic cells of a given size; a query visits the
// cells that a box around the query point touches, in increasing (x, y, z) cell order and,
// within a cell, in insertion order, so results do not depend on hashing. Storage is flat:
// an open-addressing table of cells, each the head of a chain of entries.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace geovm::numerics {

class PointGrid {
 public:
  // `cellSize` > 0; queries are fastest with cells a few times larger than their radius.
  explicit PointGrid(double cellSize);

  // Adds point `id` at x.
  void insert(std::uint64_t id, const double x[3]);
  // Room for n more points without rehashing.
  void reserve(size_t n);
  size_t size() const { return entries_.size(); }

  // The first point (in the order above) within the box of half-width r around x for
  // which accept(id, xyz) holds; `none` if there is none.
  template <class Accept>
  std::uint64_t first(const double x[3], double r, std::uint64_t none, Accept&& accept) const {
    std::int64_t lo[3], hi[3];
    range(x, r, lo, hi);
    for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
          for (std::int32_t e = headOf({i, j, k}); e >= 0; e = entries_[e].next)
            if (accept(entries_[e].id, entries_[e].x)) return entries_[e].id;
    return none;
  }

  // Starts loading the table's memory for a query at x with radius r: a caller that knows
  // its next queries asks for them a few queries ahead (the table is large and queries
  // far apart in it, so each would otherwise wait for memory). Changes no result.
  void prefetch(const double x[3], double r) const {
    const Key k{cell(x[0] - r), cell(x[1] - r), cell(x[2] - r)};
    __builtin_prefetch(&slots_[hash(k) & (slots_.size() - 1)]);
  }

  // The point nearest to x in the max-norm within distance r (`none` if there is none).
  // Of equally near points, the one in the last cell visited, the earliest inserted of it.
  std::uint64_t nearest(const double x[3], double r, std::uint64_t none) const;

 private:
  using Key = std::array<std::int64_t, 3>;
  struct Slot {
    Key key{};
    std::int32_t head = -1;  // -1: empty slot
    std::int32_t tail = -1;
  };
  struct Entry {
    std::uint64_t id;
    double x[3];
    std::int32_t next;
  };
  std::int64_t cell(double v) const;
  void range(const double x[3], double r, std::int64_t lo[3], std::int64_t hi[3]) const;
  static size_t hash(const Key& k);
  size_t slotOf(const Key& k) const;  // the slot holding k, or the empty one where it goes
  std::int32_t headOf(const Key& k) const { return slots_[slotOf(k)].head; }
  void grow(size_t cells);
  double cellSize_;
  std::vector<Slot> slots_;
  size_t used_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace geovm::numerics
