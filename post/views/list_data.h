// List-based view data (Gmsh's "parsed" format, manual §1.4): one flat array of doubles
// per primitive list (SP VP TP SL ... TY) and for 2D/3D text, the time values, and the
// statistics computed once the data is complete (number of time steps, min/max over the
// whole view and per step, bounding box). Independent of the language and the VM.
#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "post/views/view_data.h"

namespace geovm::post {

// Element shapes, in Gmsh's list order.
enum Shape : int {
  kPoint,
  kLine,
  kTriangle,
  kQuadrangle,
  kTetrahedron,
  kHexahedron,
  kPrism,
  kPyramid,
  kNumShapes
};
// The simplices each shape is split into (node indices into the element), as Gmsh's
// level-set plugin splits them: quadrangles into 2 triangles, hexahedra into 6
// tetrahedra, prisms into 3, pyramids into 2. Used by the cutting plugins and the sampler.
struct SimplexSplit {
  int count, nodes;  // simplices, nodes per simplex
  int n[6][4];
};
constexpr SimplexSplit kSimplexSplits[kNumShapes] = {
    {1, 1, {{0}}},
    {1, 2, {{0, 1}}},
    {1, 3, {{0, 1, 2}}},
    {2, 3, {{0, 1, 2}, {0, 2, 3}}},
    {1, 4, {{0, 1, 2, 3}}},
    {6, 4, {{0, 1, 3, 7}, {0, 4, 1, 7}, {1, 4, 5, 7}, {1, 2, 3, 7}, {1, 6, 2, 7}, {1, 5, 6, 7}}},
    {3, 4, {{0, 1, 2, 4}, {0, 2, 4, 5}, {0, 3, 4, 5}}},
    {2, 4, {{0, 1, 3, 4}, {1, 2, 3, 4}}}};
// 24 element lists: list = 3 * shape + field (0 scalar, 1 vector, 2 tensor).
constexpr int kNumLists = 3 * kNumShapes;

// Thrown on inconsistent data (wrong number of coordinates or values); the caller adds
// the location.

inline Shape listShape(int list) { return Shape(list / 3); }
inline int listComponents(int list) { return list % 3 == 0 ? 1 : list % 3 == 1 ? 3 : 9; }
// "SP", "VT", ...
std::string listName(int list);
// Nodes of a shape at order 1 or 2 (SL2 has 3, ST2 6, SQ2 9, SS2 10, SH2 27, SI2 18, SY2 14).
int shapeNodes(Shape s, bool order2);
// The list of a primitive name ("ST", "VQ2", ...), or -1; order2 tells a trailing '2'.
int findList(std::string_view type, bool& order2);

// One element list: `count` elements of `stride` doubles each. An element holds, as
// Gmsh stores it, the x of its nodes, then their y, then their z, then its values, time
// step by time step, node by node, component by component.
struct ElementList {
  std::vector<double> data;
  size_t count = 0;
  int nodes = 0;   // nodes per element (set by the first element)
  int stride = 0;  // doubles per element
  bool order2 = false;
};

// 2D text (T2: x, y, style, index into chars) or 3D text (T3: x, y, z, style, index);
// chars holds the strings of each item one after the other, each NUL-terminated (one
// string per time step).
struct TextList {
  std::vector<double> data;
  std::vector<char> chars;
  size_t count = 0;
};

class ListData : public ViewData {
 public:
  std::array<ElementList, kNumLists> lists;
  TextList text2d, text3d;
  // time (ViewData): TIME{...}, completed with 0, 1, 2... by finalize()
  // INTERPOLATION_SCHEME matrices (2: values; 4: values and geometry), for the shape
  // of the first list with elements when the scheme was given.
  struct Matrix {
    int rows = 0, cols = 0;
    std::vector<double> v;  // row by row
  };
  std::vector<Matrix> interpolation;
  int interpolationShape = -1;
  // Sets the scheme (2 or 4 matrices); throws DataError on ragged rows.
  void setInterpolation(std::vector<Matrix> matrices);

  // Adds an element from interleaved coordinates (x1 y1 z1 x2 ...) and its values.
  // Throws DataError when the coordinates do not fit the shape or the numbers differ
  // from those of the first element of the same list; finalize() checks the values
  // against the shape and the interpolation scheme (which may come after the elements).
  void addElement(int list, bool order2, std::span<const double> coords,
                  std::span<const double> values);
  // Room for `elements` more elements of `stride` doubles in a list (exact sizes avoid
  // the slack of growing arrays on large views).
  void reserve(int list, size_t elements, size_t stride);
  // A text item: coordinates (2 or 3) plus the style, then one string per time step.
  void addText(int dim, std::span<const double> coordsAndStyle,
               std::span<const std::string> strings);

  // Checks every list against its shape (DataError: wrong number of coordinates or
  // values) and computes the statistics below (call after the last change).
  void finalize();
  size_t numElements() const;

 private:
  void statList(int list, bool& first);
  void checkList(int list) const;
};

}  // namespace geovm::post
