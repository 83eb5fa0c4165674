// (Co)homology bases of a cell complex relative to its subdomain, by exact reduction
// over the integers: pairs of cells joined by a boundary coefficient of +1 or -1 are
// eliminated (free-face collapses first, then coreductions, then the pair of least
// fill-in), each elimination recorded so that the cells left at the end expand back to
// chains of the original cells. When no coefficient is left, each remaining cell of
// dimension k is one free generator of H_k (H^k for cohomology, on the transposed
// complex); coefficients other than +-1 left at the end (torsion) go through an integer
// Smith normal form of the small remaining complex. The generators are then shortened
// (shorten.h).
#pragma once
#include <vector>

#include "mesh/homology/cell_complex.h"

namespace geovm::mesh::homology {

struct Generator {
  int dim = 0;
  long long torsion = 1;  // 1: a free generator; n > 1: of order n
  // The chain (cochain) as original cells with their coefficients (cells in order).
  std::vector<std::pair<int, long long>> chain;
};

struct Bases {
  std::vector<Generator> generators;  // by dimension, then as found
  int remaining[4] = {0, 0, 0, 0};    // cells left after the reduction, per dimension
};

// Homology (cohomology when `dual`) bases of `cx` relative to its subdomain cells.
Bases computeBases(const CellComplex& cx, bool dual);

}  // namespace geovm::mesh::homology
