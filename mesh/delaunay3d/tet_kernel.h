// The 3D Delaunay kernel's tetrahedral mesh: flat arrays of points, tetrahedra and
// face neighbours, walking point location and Bowyer-Watson insertion of one point by
// cavity (exact orient3d/insphere from common/numerics/predicates.h). Faces marked constrained
// (the volume's boundary, embedded surfaces, pyramid sides) are never crossed by a
// cavity, and edges marked constrained (embedded curves) are never removed, so the
// mesh stays conforming to the complex it was built from. Freed tetrahedron slots are
// reused: no allocation per tetrahedron.
#pragma once
#include <cstddef>
#include <cstdint>
#include <unordered_set>
#include <vector>

namespace geovm::mesh::d3 {

// Tetrahedron t has corners tets[4t..4t+3], positively oriented (MSH convention:
// orient3d(a, b, c, d) < 0); face i is the one opposite corner i. nb[4t+i] is
// 4*u+j when face i of t is face j of u, -1 on the boundary. A free slot has
// tets[4t] == -1.
struct TetMesh {
  std::vector<double> xyz;  // 3 per point
  // Two sizes at each point, as Gmsh keeps them: `size` interpolated from the boundary
  // (never capped by the field), `sizeBgm` the background field's at the point.
  std::vector<double> size, sizeBgm;
  std::vector<int> tets;
  std::vector<int> nb;
  std::vector<char> constrained;  // 4 per tetrahedron: face i may not be crossed
  std::vector<int> freeSlots;
  std::unordered_set<uint64_t> constrainedEdges;  // edgeKey of embedded segments

  size_t numPoints() const { return size.size(); }
  size_t numSlots() const { return tets.size() / 4; }
  bool alive(int t) const { return tets[4 * size_t(t)] >= 0; }
  const double* point(int i) const { return &xyz[3 * size_t(i)]; }
};

uint64_t edgeKey(int a, int b);

// Builds the mesh from positively oriented tetrahedra (4 indices each) over `xyz`, with
// their neighbours; faces in `constrainedFaces` (3 indices each) and faces with no
// neighbour are constrained.
TetMesh buildTetMesh(std::vector<double> xyz, std::vector<double> size, std::vector<double> sizeBgm,
                     const std::vector<int>& tets, const std::vector<int>& constrainedFaces,
                     const std::vector<int>& constrainedEdges);

// The circumcentre of tetrahedron t and its circumradius.
double circumcentre(const TetMesh& m, int t, double* c);

// Where a point lies, and why an insertion failed.
enum class Insert { Ok, Outside, TooClose, NotStarShaped, Lost };

// Reusable work arrays of insertion (kept between calls so nothing is allocated).
struct InsertWork {
  std::vector<int> cavity, shell;  // shell: 4*t+i, faces of the cavity's boundary
  std::vector<uint32_t> tetMark, pointMark;
  uint32_t stamp = 0;
  // A small hash table of the edges of one insertion's shell (open addressing; slots
  // of an older stamp are empty): how many shell faces hold each edge, then the new
  // tetrahedra's faces to pair.
  struct EdgeSlot {
    uint64_t key = 0;
    int value = -1, count = 0;
    uint32_t stamp = 0;
  };
  std::vector<EdgeSlot> edges;
  uint32_t edgeStamp = 0;
  int edgeShift = 58;        // the table's 2^(64 - edgeShift) slots in use
  std::vector<int> created;  // the tetrahedra the last insertion made
  uint64_t rng = 0x9E3779B97F4A7C15ull;
};

// Walks from tetrahedron `start` toward p without crossing constrained faces; returns
// the tetrahedron containing p (on its closure), or -1 when a constrained face or the
// step limit stops the walk.
int locate(const TetMesh& m, int start, const double* p, InsertWork& w);

// Inserts point p (sizes h and hBgm) found in tetrahedron t: the cavity of the tetrahedra
// whose circumsphere holds p, reached without crossing constrained faces, shrunk until
// star-shaped from p, is replaced by p's star. Refused (the mesh unchanged) when p is
// closer than `minDistance` to a corner of the cavity, when the cavity would remove a
// point or a constrained edge, or cannot be made star-shaped. On success the new
// point's index is numPoints()-1 and w.created lists the new tetrahedra.
Insert insertPoint(TetMesh& m, int t, const double* p, double h, double hBgm, double minDistance,
                   InsertWork& w);

// The tetrahedra (4 indices each) of the mesh's live slots.
std::vector<int> liveTets(const TetMesh& m);

}  // namespace geovm::mesh::d3
