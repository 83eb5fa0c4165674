// The 2D triangulation data structure of the Delaunay kernel (internal to mesh/): flat
// arrays of triangles (3 vertex indices and 3 neighbour "corners" each, a corner being
// 3 * triangle + local index of the opposite vertex), a free list for deleted triangles,
// Bowyer-Watson insertion with a stochastic visibility walk, edge flips, spatial sorting
// (BRIO rounds in Hilbert order), constrained edge recovery and inside/outside
// classification. All decisions use the exact predicates of common/numerics/predicates.h.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh/tri2d/tri2d_memory.h"

namespace geovm::mesh {

// Bad input to the 2D triangulator (e.g. intersecting constraints, a node on a segment).
struct Tri2DError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace tri2d {

// Constraint kinds of an edge (stored on both of its corners).
enum : uint8_t { kFree = 0, kBoundary = 1, kEmbedded = 2 };
// Region of a triangle.
enum : int8_t { kDead = -1, kOutside = 0, kInside = 1 };

inline int nextC(int c) { return c % 3 == 2 ? c - 2 : c + 1; }
inline int prevC(int c) { return c % 3 == 0 ? c + 2 : c - 1; }

// One edge of a Bowyer-Watson cavity's boundary: vertices a -> b (counter-clockwise seen
// from inside the cavity), the corner across it outside the cavity (-1: none) and its mark.
struct CavityEdge {
  int a, b, outer;
  uint8_t cons;
  int inner;  // the cavity triangle it belongs to
};

class Triangulation {
 public:
  BigVector<double> xy;   // 2 per vertex
  BigVector<int> tv;      // 3 per triangle: vertices, counter-clockwise
  BigVector<int> tn;      // 3 per triangle: corner across the edge opposite each vertex
  BigVector<uint8_t> tc;  // 3 per triangle: constraint mark of the edge opposite each vertex
  BigVector<int8_t> reg;  // per triangle: kDead, kOutside, kInside
  BigVector<int> vt;      // per vertex: one incident triangle (only while trackVertexTri)
  bool trackVertexTri = false;
  int superV = -1;  // first of the 3 vertices of the bounding triangle
  int last = 0;     // a live triangle near the last operation (walk start)

  // Filled by findCavity / commitCavity: the deleted triangles, the cavity boundary and the
  // triangles made by the last insertion.
  std::vector<int> cavity, created;
  std::vector<CavityEdge> boundary;

  int numVertices() const { return int(xy.size() / 2); }
  int numTriangleSlots() const { return int(reg.size()); }
  const double* p(int v) const { return &xy[2 * v]; }
  int addVertex(double x, double y);
  void reserveTriangles(int n);

  // Adds the 3 vertices of a triangle enclosing the box and makes it the only triangle.
  void initBoundingTriangle(double xmin, double ymin, double xmax, double ymax);
  // Inserts vertices [first, end) in index order (no constraints yet; number them in
  // brioOrder for speed). Vertices that duplicate an existing one are recorded in
  // duplicates as (vertex, existing).
  void insertRange(int first, int end, std::vector<std::pair<int, int>>* duplicates);
  // Input numbers of the vertices, for messages (empty: the vertex numbers themselves).
  std::vector<int> label;

  // The triangle containing point q (inside or on its boundary), walking from triangle
  // `start`. With stopAtConstraint, returns -1 instead of crossing a constrained edge.
  int locate(const double* q, int start, bool stopAtConstraint);
  // Why an insertion was refused.
  enum class Refusal { None, Duplicate, OnConstraint, Encroaches, NotVisible };
  // Computes the cavity of point q found in triangle t (into cavity/boundary) without
  // changing the mesh. With `refining` (constraints present), the cavity is shrunk until
  // it is star-shaped from q, and a point that would make a flat triangle (angle near 180
  // degrees) with a constrained edge of the cavity boundary is refused.
  Refusal findCavity(const double* q, int t, bool refining);
  // Replaces the cavity by the fan of triangles around vertex v (into created).
  void commitCavity(int v);
  // findCavity + commitCavity for a vertex already added. Returns the refusal.
  Refusal insertVertex(int v, int t);

  // Flips the edge of corner c (both triangles must form a strictly convex quad). After the
  // flip, corner c's triangle and its neighbour are the two new triangles.
  void flip(int c);
  bool isConvexQuad(int c) const;
  // Removes the vertex of corner c, which must have exactly 3 incident triangles (all
  // free spokes): they become one triangle (in c's slot). The vertex stays unreferenced.
  void removeDegree3Vertex(int c);
  // MeshAdapt's local operations (see tri2d_adapt.cpp).
  // Splits the free edge of corner c, which has a triangle on both sides, at the new vertex
  // m (already added, strictly inside the edge): two triangles become four (in created).
  void splitEdge(int c, int m);
  // The corners of vertex v = tv[c]'s triangles counter-clockwise from c (triangle k is
  // (v, tv[nextC(star[k])], tv[prevC(star[k])])). False when the star is not closed.
  bool starOf(int c, std::vector<int>& star) const;
  // Collapses v = tv[star[0]] onto its neighbour w = tv[nextC(star[j])]: the two triangles
  // of edge v-w disappear and w replaces v in the others. The caller has checked that the
  // result is valid (no inverted triangle, no edge of w duplicated, free spokes).
  void collapseOnto(const std::vector<int>& star, int j);

  // True if the edge of corner c is free and violates the (constrained) Delaunay criterion.
  bool shouldFlipDelaunay(int c) const;
  // Lawson flips from a stack of corners until every free edge is locally Delaunay.
  void legalize(std::vector<int>& stack);

  void buildVertexTri();
  // The corner of v in the triangle having edge v->w counter-clockwise (the edge itself is
  // the corner's prevC), or -1 when v-w is not an edge.
  int findEdge(int v, int w) const;
  // Makes segment a-b an edge of the triangulation (flips) and marks it. Throws Tri2DError
  // when a vertex lies on the segment or a constrained edge crosses it.
  void recoverSegment(int a, int b, uint8_t kind);
  // Region of every triangle: inside when an odd number of kBoundary edges separate it from
  // the bounding triangle's vertices. Triangles touching the bounding vertices are outside.
  void classify();

  double inCircleSign(int t, const double* q, int64_t qid) const;

 private:
  std::vector<int> free_, stack_;
  BigVector<int> mark_, excl_, vscratch_;
  int stamp_ = 0;
  uint64_t rng_ = 0x9E3779B97F4A7C15ull;
  int newTriangle();
  unsigned nextRandom() {
    rng_ ^= rng_ << 13;
    rng_ ^= rng_ >> 7;
    rng_ ^= rng_ << 17;
    return unsigned(rng_ >> 32);
  }
};

// An insertion order for points: BRIO rounds (a random half last, a quarter before...),
// each round along a Hilbert curve.
std::vector<int> brioOrder(const std::vector<double>& xy);

// Hilbert-curve index of (x, y) quantised on a 2^16 x 2^16 grid of the box.
uint32_t hilbertKey(double x, double y, double x0, double y0, double scale);

}  // namespace tri2d
}  // namespace geovm::mesh
