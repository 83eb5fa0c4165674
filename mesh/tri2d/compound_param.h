// A parametrisation of a triangulated surface patch (the union of the meshes of the
// members of a `Compound Surface{...}`), as Gmsh 4.8 builds it for its discrete surfaces:
// the triangles are oriented consistently, the longest boundary loop (3D length) goes to
// the unit circle by arc length and the other nodes solve the discrete harmonic equation
// with mean-value weights (tan(a/2) + tan(b/2)) / |e| (Floater), so that the map is one
// to one onto the disk for a simply connected patch. Points of the patch are then found
// from (u, v) (linear on each triangle), and the first fundamental form of the map is
// constant on each triangle. As Gmsh again, a planar patch is parametrised by
// coordinates in its plane instead.
#pragma once
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace geovm::mesh {

class CompoundParam {
 public:
  // xyz: 3 per node; tris: 3 node indices per triangle. Throws ParamError (with the
  // reason) when the patch cannot be parametrised: a non-manifold or non-orientable
  // triangulation, several connected pieces, no boundary, or folded parameter triangles.
  CompoundParam(std::vector<double> xyz, std::vector<int> tris);

  struct ParamError : std::runtime_error {
    using std::runtime_error::runtime_error;
  };

  size_t numNodes() const { return xyz_.size() / 3; }
  size_t numTriangles() const { return tris_.size() / 3; }
  // Whether triangle t was reversed to make the orientation consistent (the first
  // triangle keeps its own).
  bool flipped(size_t t) const { return flip_[t] != 0; }
  std::array<double, 2> nodeParam(int i) const { return {uv_[2 * i], uv_[2 * i + 1]}; }
  int numBoundaryLoops() const { return loops_; }
  // Whether the patch is planar: (u, v) are then coordinates in its plane.
  bool planar() const { return planar_; }

  // The triangle holding (u, v) and the barycentric coordinates there (the nearest
  // triangle, coordinates clamped, when the point is just outside the patch).
  struct Location {
    int tri = -1;
    double b[3] = {0, 0, 0};
  };
  Location locate(double u, double v) const;
  std::array<double, 3> point(const Location& l) const;
  // g = J^T J of the map (u, v) -> xyz on triangle t: {du.du, du.dv, dv.dv}.
  const double* firstForm(int t) const { return &form_[3 * t]; }

  // (u, v) of a 3D point on the patch's boundary (closest point on the boundary edges) or
  // anywhere on the patch (closest point on the triangles).
  std::array<double, 2> boundaryParam(const double* x) const;
  std::array<double, 2> projectParam(const double* x) const;

 private:
  std::vector<double> xyz_, uv_;
  std::vector<int> tris_;  // oriented consistently (counter-clockwise in (u, v))
  std::vector<char> flip_;
  std::vector<int> boundaryEdges_;  // 2 per edge
  std::vector<double> form_;        // 3 per triangle
  int loops_ = 0;
  bool planar_ = false;
  // Bucket grid over the parameter triangles.
  double u0_ = 0, v0_ = 0, cell_ = 1;
  int nu_ = 1, nv_ = 1;
  std::vector<int> cellStart_, cellTris_;

  void orient();
  std::vector<std::vector<int>> boundaryLoops();
  bool projectOnPlane();
  void solveHarmonic(const std::vector<int>& outer);
  void buildGrid();
  void computeForms();
  double baryIn(int t, double u, double v, double b[3]) const;
};

}  // namespace geovm::mesh
