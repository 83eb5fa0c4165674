// Helpers shared by the structured meshers (transfinite_surface.cpp, extrude_surface.cpp,
// volume_extrude.cpp): locating existing nodes by position (Gmsh finds the nodes of an
// extruded mesh by their coordinates, within Geometry.Tolerance times the model size),
// the normalised height of a layer boundary, and reorienting a surface's elements
// against the surface's normal as Gmsh does after meshing each surface.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "common/numerics/point_grid.h"
#include "geometry/entities.h"
#include "mesh/mesh_data.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {

// Gmsh's Geometry.Tolerance (relative to the model's size) for finding nodes.
inline constexpr double kNodeTolerance = 1e-8;

// Nodes by position: the node nearest to a position within the tolerance, on the point
// grid (common/numerics/point_grid.h) with cells much larger than the tolerance, so a
// query looks at the (at most 8) cells the tolerance box touches.
class PointLocator {
 public:
  explicit PointLocator(double tolerance);
  void insert(Tag t, const geo::Vec3& x);
  // Every node of the entity.
  void insertEntity(const MeshEntity& e);
  // Room for n more nodes without rehashing.
  void reserve(size_t n) { grid_.reserve(n); }
  // The node nearest to x within the tolerance, 0 if none.
  Tag find(const geo::Vec3& x) const;
  // Announces a coming find(x) (numerics::PointGrid::prefetch).
  void prefetch(const geo::Vec3& x) const {
    const double p[3] = {x.x(), x.y(), x.z()};
    grid_.prefetch(p, tol_);
  }

 private:
  double tol_;
  numerics::PointGrid grid_;
};

// Normalised height (0 at the source, 1 at the top) of boundary k (0..numElements[j]) of
// layer j: Gmsh's heights are cumulated, each layer split into equal steps. For a
// boundary layer the heights are distances along the normal.
double layerFraction(const geo::ExtrudeLayers& l, int j, int k);

// The layer boundaries' fractions, bottom to top (index 0 is the source).
std::vector<double> layerFractions(const geo::ExtrudeLayers& l);

class BoundaryLayerNormals;

// Where a layered extrusion puts a source point at each layer boundary: the
// extrusion's transform at that fraction or, for a boundary layer, the point moved by
// that height along the normal field's normal at the point (the last layer scaled by
// the field's scale there when its index asks for ScaleLastLayer).
class LayerPlacement {
 public:
  // `normals` is required for boundary-layer extrusions (ScriptError without it).
  LayerPlacement(const geo::ExtrusionInfo& x, const BoundaryLayerNormals* normals, const char* what,
                 int tag);
  size_t size() const { return f_.size(); }  // layer boundaries, the source included
  const std::vector<double>& fractions() const { return f_; }
  geo::Vec3 at(const geo::Vec3& p, size_t i) const;
  geo::Vec3 top(const geo::Vec3& p) const { return at(p, f_.size() - 1); }

 private:
  const geo::ExtrusionInfo& x_;
  const BoundaryLayerNormals* normals_;
  std::vector<double> f_;
  size_t lastLayer_;  // first boundary inside the last layer
};

// Throws ScriptError for layer options not implemented (QuadTri*; ScaleLastLayer
// outside boundary layers).
void checkLayerOptions(const geo::ExtrusionInfo& x, const char* what, int tag);

// The surface normal a surface's elements must agree with, at a node of the surface
// (uv set) or at an element's centre (uv null).
using NormalAt = std::function<geo::Vec3(const geo::Vec3& xyz, const double* uv)>;
// Node coordinates by tag.
using CoordsOf = std::function<geo::Vec3(Tag)>;

// Reorients the triangles (type 2) and quadrangles (type 3) of surface entity e as Gmsh
// does after meshing a surface: the normal of the first element touching a node of the
// surface is compared with the surface's normal there (or, when no element does, at the
// first element's centre); when they disagree every element is reversed.
void orientSurfaceElements(MeshEntity& e, const CoordsOf& coords, const NormalAt& normal);

// Gmsh's normal of surface s: du x dv of its parametrisation; for plane surfaces, the
// plane's normal turned so that the outer loop runs counter-clockwise around it.
NormalAt surfaceNormal(const SurfaceMeshContext& ctx, int s,
                       const std::shared_ptr<const geo::SurfaceShape>& geom);

// Orients surface s's elements (orientSurfaceElements with surfaceNormal), then applies
// the surface's ReverseMesh.
void orientSurfaceMesh(const SurfaceMeshContext& ctx, int s,
                       const std::shared_ptr<const geo::SurfaceShape>& geom, MeshEntity& e,
                       const CoordsOf& coords);

// Reverses every triangle (a,c,b) and quadrangle (a,d,c,b) of e, as Gmsh reverses them.
void reverseSurfaceElements(MeshEntity& e);

}  // namespace geovm::mesh
