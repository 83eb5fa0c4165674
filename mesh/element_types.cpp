// The element type table (see element_types.h) and the reversal permutations, built
// once per process as constant data: explicit for 3D elements of order 1 and 2, from
// the integer lattice of the reference element for lines, triangles and quadrangles.
#include "mesh/element_types.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "common/source_loc.h"

namespace geovm::mesh {
namespace {

using F = Family;
constexpr ElementType kTypes[] = {
    {1, "Line 2", F::Line, 1, 1, 2, 2, false},
    {2, "Triangle 3", F::Triangle, 2, 1, 3, 3, false},
    {3, "Quadrilateral 4", F::Quadrangle, 2, 1, 4, 4, false},
    {4, "Tetrahedron 4", F::Tetrahedron, 3, 1, 4, 4, false},
    {5, "Hexahedron 8", F::Hexahedron, 3, 1, 8, 8, false},
    {6, "Prism 6", F::Prism, 3, 1, 6, 6, false},
    {7, "Pyramid 5", F::Pyramid, 3, 1, 5, 5, false},
    {8, "Line 3", F::Line, 1, 2, 3, 2, false},
    {9, "Triangle 6", F::Triangle, 2, 2, 6, 3, false},
    {10, "Quadrilateral 9", F::Quadrangle, 2, 2, 9, 4, false},
    {11, "Tetrahedron 10", F::Tetrahedron, 3, 2, 10, 4, false},
    {12, "Hexahedron 27", F::Hexahedron, 3, 2, 27, 8, false},
    {13, "Prism 18", F::Prism, 3, 2, 18, 6, false},
    {14, "Pyramid 14", F::Pyramid, 3, 2, 14, 5, false},
    {15, "Point", F::Point, 0, 0, 1, 1, false},
    {16, "Quadrilateral 8", F::Quadrangle, 2, 2, 8, 4, true},
    {17, "Hexahedron 20", F::Hexahedron, 3, 2, 20, 8, true},
    {18, "Prism 15", F::Prism, 3, 2, 15, 6, true},
    {19, "Pyramid 13", F::Pyramid, 3, 2, 13, 5, true},
    {20, "Triangle 9", F::Triangle, 2, 3, 9, 3, true},
    {21, "Triangle 10", F::Triangle, 2, 3, 10, 3, false},
    {22, "Triangle 12", F::Triangle, 2, 4, 12, 3, true},
    {23, "Triangle 15", F::Triangle, 2, 4, 15, 3, false},
    {24, "Triangle 15I", F::Triangle, 2, 5, 15, 3, true},
    {25, "Triangle 21", F::Triangle, 2, 5, 21, 3, false},
    {26, "Line 4", F::Line, 1, 3, 4, 2, false},
    {27, "Line 5", F::Line, 1, 4, 5, 2, false},
    {28, "Line 6", F::Line, 1, 5, 6, 2, false},
    {29, "Tetrahedron 20", F::Tetrahedron, 3, 3, 20, 4, false},
    {30, "Tetrahedron 35", F::Tetrahedron, 3, 4, 35, 4, false},
    {31, "Tetrahedron 56", F::Tetrahedron, 3, 5, 56, 4, false},
    {36, "Quadrilateral 16", F::Quadrangle, 2, 3, 16, 4, false},
    {37, "Quadrilateral 25", F::Quadrangle, 2, 4, 25, 4, false},
    {38, "Quadrilateral 36", F::Quadrangle, 2, 5, 36, 4, false},
    {39, "Quadrilateral 12", F::Quadrangle, 2, 3, 12, 4, true},
    {40, "Quadrilateral 16I", F::Quadrangle, 2, 4, 16, 4, true},
    {41, "Quadrilateral 20", F::Quadrangle, 2, 5, 20, 4, true},
    {42, "Triangle 28", F::Triangle, 2, 6, 28, 3, false},
    {43, "Triangle 36", F::Triangle, 2, 7, 36, 3, false},
    {62, "Line 7", F::Line, 1, 6, 7, 2, false},
    {63, "Line 8", F::Line, 1, 7, 8, 2, false},
    // The lines of a mesh cut by a level set (mesh/levelset/levelset.h): a level-set curve's
    // element, a piece of a split line.
    {67, "Line Border", F::Line, 1, 1, 2, 2, false},
    {70, "Line Child", F::Line, 1, 1, 2, 2, false},
    {90, "Prism 40", F::Prism, 3, 3, 40, 6, false},
    {91, "Prism 75", F::Prism, 3, 4, 75, 6, false},
    {92, "Hexahedron 64", F::Hexahedron, 3, 3, 64, 8, false},
    {93, "Hexahedron 125", F::Hexahedron, 3, 4, 125, 8, false},
    {118, "Pyramid 30", F::Pyramid, 3, 3, 30, 5, false},
    {119, "Pyramid 55", F::Pyramid, 3, 4, 55, 5, false},
};

// Explicit reversals of the 3D elements of order 1 and 2, as Gmsh 4.8 reverses them
// (checked against its MSH2 output for negative physical groups): tetrahedra swap nodes
// 0 and 1, hexahedra 0<->2 and 4<->6, prisms 1<->2 and 4<->5, 5-node pyramids 0<->2 but
// 13- and 14-node ones 1<->3; the edge and face nodes follow their edges and faces.
const std::vector<std::pair<int, std::vector<int>>>& explicitReversals() {
  static const std::vector<std::pair<int, std::vector<int>>> r = {
      {15, {0}},
      {4, {1, 0, 2, 3}},
      {11, {1, 0, 2, 3, 4, 6, 5, 9, 8, 7}},
      {5, {2, 1, 0, 3, 6, 5, 4, 7}},
      {17, {2, 1, 0, 3, 6, 5, 4, 7, 11, 13, 14, 8, 12, 9, 10, 15, 18, 19, 16, 17}},
      {12, {2,  1,  0,  3,  6,  5,  4,  7,  11, 13, 14, 8,  12, 9,
            10, 15, 18, 19, 16, 17, 20, 23, 24, 21, 22, 25, 26}},
      {6, {0, 2, 1, 3, 5, 4}},
      {18, {0, 2, 1, 3, 5, 4, 7, 6, 8, 9, 11, 10, 13, 12, 14}},
      {13, {0, 2, 1, 3, 5, 4, 7, 6, 8, 9, 11, 10, 13, 12, 14, 16, 15, 17}},
      {7, {2, 1, 0, 3, 4}},
      {19, {0, 3, 2, 1, 4, 6, 5, 7, 10, 12, 8, 11, 9}},
      {14, {0, 3, 2, 1, 4, 6, 5, 7, 10, 12, 8, 11, 9, 13}},
  };
  return r;
}

using Lattice = std::vector<std::array<int, 2>>;

// The nodes of a triangle of order p on the integer lattice, in Gmsh's order: corners,
// the edges 0-1, 1-2, 2-0, then the interior as a triangle of order p-3.
void triangleLattice(int p, int off, bool interior, Lattice& out) {
  if (p == 0) {
    out.push_back({off, off});
    return;
  }
  out.push_back({off, off});
  out.push_back({off + p, off});
  out.push_back({off, off + p});
  for (int k = 1; k < p; k++) out.push_back({off + k, off});
  for (int k = 1; k < p; k++) out.push_back({off + p - k, off + k});
  for (int k = 1; k < p; k++) out.push_back({off, off + p - k});
  if (interior && p >= 3) triangleLattice(p - 3, off + 1, true, out);
}

// The nodes of a quadrangle of order p: corners, edges 0-1, 1-2, 2-3, 3-0, interior.
void quadLattice(int p, int off, bool interior, Lattice& out) {
  if (p == 0) {
    out.push_back({off, off});
    return;
  }
  out.push_back({off, off});
  out.push_back({off + p, off});
  out.push_back({off + p, off + p});
  out.push_back({off, off + p});
  for (int k = 1; k < p; k++) out.push_back({off + k, off});
  for (int k = 1; k < p; k++) out.push_back({off + p, off + k});
  for (int k = 1; k < p; k++) out.push_back({off + p - k, off + p});
  for (int k = 1; k < p; k++) out.push_back({off, off + p - k});
  if (interior && p >= 2) quadLattice(p - 2, off + 1, true, out);
}

// The reversal of a 2D element as the reflection (i, j) -> (j, i) of its lattice.
std::vector<int> latticeReversal(const ElementType& t) {
  Lattice l;
  if (t.family == F::Triangle)
    triangleLattice(t.order, 0, !t.serendipity, l);
  else
    quadLattice(t.order, 0, !t.serendipity, l);
  std::vector<int> perm(l.size(), -1);
  for (size_t i = 0; i < l.size(); i++) {
    std::array<int, 2> m = {l[i][1], l[i][0]};
    perm[i] = int(std::find(l.begin(), l.end(), m) - l.begin());
  }
  return perm;
}

struct Tables {
  std::array<const ElementType*, 256> byId{};
  std::array<std::vector<int>, 256> reversal;
  Tables() {
    for (const ElementType& t : kTypes) {
      byId[t.id] = &t;
      std::vector<int>& r = reversal[t.id];
      if (t.family == F::Line) {
        r = {1, 0};
        for (int j = 0; j < t.numNodes - 2; j++) r.push_back(t.numNodes - 1 - j);
      } else if (t.family == F::Triangle || t.family == F::Quadrangle) {
        r = latticeReversal(t);
      }
    }
    for (const auto& [id, perm] : explicitReversals()) reversal[id] = perm;
  }
};

const Tables& tables() {
  static const Tables t;  // immutable after construction
  return t;
}

}  // namespace

const ElementType* findElementType(int id) {
  if (id <= 0 || id >= 256) return nullptr;
  return tables().byId[id];
}

const ElementType& elementType(int id) {
  if (const ElementType* t = findElementType(id)) return *t;
  throw ScriptError(fmt::format("unknown mesh element type {}", id));
}

int elementTypeId(Family family, int order, bool serendipity) {
  if (family == F::Point) return 15;
  for (const ElementType& t : kTypes)
    if (t.family == family && t.order == order && t.serendipity == serendipity) return t.id;
  return 0;
}

std::span<const ElementType> allElementTypes() { return kTypes; }

std::span<const int> reversePermutation(int id) {
  if (!findElementType(id)) return {};
  return tables().reversal[id];
}

}  // namespace geovm::mesh
