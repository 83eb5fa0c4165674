// Shorter representatives of the same (co)homology classes: a chain is changed by the
// boundary of one cell of the relative complex (a cochain by the coboundary of one
// cell) while that lowers its measure (the total length, area or volume of its
// elements: shortcuts of paths, flattened cuts), and a generator by a combination of
// the others of its dimension when that is smaller (a unimodular change: still a basis).
#pragma once
#include <vector>

#include "mesh/homology/cell_complex.h"
#include "mesh/homology/reduction.h"

namespace geovm::mesh::homology {

void shortenChains(const CellComplex& cx, bool dual, std::vector<Generator>& gens);
void shortenBasis(std::vector<Generator>& gens, const std::vector<double>& measure);

}  // namespace geovm::mesh::homology
