// The cell complex of a mesh for (co)homology: every element of the domain and of the
// subdomain with all its faces, edges and vertices, each cell once (identified by its
// vertex set), with the oriented boundary relation between cells of adjacent
// dimensions, in flat arrays. The relative complex (domain modulo subdomain) is the
// complex without the subdomain's cells (see reduction.h).
#pragma once
#include <cstdint>
#include <vector>

#include "mesh/mesh_data.h"

namespace geovm::mesh::homology {

struct CellComplex {
  // Cell c: its dimension, its vertices (first-order nodes) in vertOffset[c] ..
  // vertOffset[c + 1] in the order that defines its orientation, and whether it belongs
  // to the subdomain. 3D cells are oriented by space (their boundary faces point
  // outwards) and keep their element's node order; orient3[c] is +1 when that order is
  // positive and -1 otherwise.
  std::vector<std::int8_t> dim;
  std::vector<std::uint32_t> vertOffset{0};
  std::vector<Tag> verts;
  std::vector<std::int8_t> subdomain;
  std::vector<std::int8_t> orient3;
  // The cell's length, area or volume (1 for a vertex): what shorter chains minimise.
  std::vector<double> measure;
  // Boundary of cell c: the faces bdCell[bdOffset[c] .. bdOffset[c + 1]] with
  // coefficients bdCoef (+1 or -1).
  std::vector<std::uint32_t> bdOffset{0};
  std::vector<int> bdCell;
  std::vector<int> bdCoef;

  int size() const { return int(dim.size()); }
  // The number of cells of dimension d (all cells, subdomain ones too).
  int count(int d) const;
  int numVerts(int c) const { return int(vertOffset[c + 1] - vertOffset[c]); }
  const Tag* vertsOf(int c) const { return verts.data() + vertOffset[c]; }
};

// One element of the domain or subdomain: its MSH type and first-order nodes.
struct ComplexElement {
  int type = 0;
  const Tag* nodes = nullptr;
};

// Builds the complex of the subdomain's and the domain's elements (a cell of both is a
// subdomain cell). Node coordinates orient the 3D cells. Throws ScriptError on an
// element type the homology solver does not know (polygons, polyhedra).
CellComplex buildCellComplex(const Mesh& mesh, const std::vector<ComplexElement>& domain,
                             const std::vector<ComplexElement>& subdomain);

}  // namespace geovm::mesh::homology
