// The table of mesh element types: Gmsh's MSH type numbers (manual §4.2) with their
// family, dimension, order, node count and name, and the node permutation that
// reverses an element's orientation (used by ReverseMesh and MSH2's negative physicals).
#pragma once
#include <span>
#include <string>

namespace geovm::mesh {

enum class Family { Point, Line, Triangle, Quadrangle, Tetrahedron, Pyramid, Prism, Hexahedron };

struct ElementType {
  int id = 0;              // MSH type number (1 = 2-node line, 2 = 3-node triangle, ...)
  const char* name = "";   // Gmsh's name, e.g. "Triangle 6"
  Family family = Family::Point;
  int dim = 0;
  int order = 0;
  int numNodes = 0;
  int numCorners = 0;      // the primary (first-order) nodes
  bool serendipity = false;
};

// The type with MSH number `id`, or nullptr when geovm does not know it.
const ElementType* findElementType(int id);
// As findElementType, but throws geovm::ScriptError naming the unknown type.
const ElementType& elementType(int id);
// The MSH type of the complete (or serendipity) element of a family and order; 0 if none.
int elementTypeId(Family family, int order, bool serendipity = false);
// All known types, in increasing MSH number.
std::span<const ElementType> allElementTypes();

// The permutation p that reverses an element: reversed[i] = nodes[p[i]]. Empty when
// the reversal of this type is not known (3D elements of order 3 and above).
std::span<const int> reversePermutation(int id);

}  // namespace geovm::mesh
