// 2D boundary layers (`BoundaryLayer Field = n;`, manual §1.2.2), as Gmsh 4.8 builds them
// in a plane surface: from the constrained triangulation of its boundary (which gives each
// layer curve's interior side), columns of nodes along the normals of the layer curves'
// 1D mesh (heights Size, Size (1 + Ratio), ... up to Thickness; a bisector at a corner,
// a fan of columns at a fan point, the next curve's nodes at the end of an open layer),
// quadrangles between neighbouring columns (triangles in fans and where columns differ),
// whole column tops removed where elements overlap, and the rest of the surface meshed by
// the 2D kernel inside the layer's front (with MeshAdapt, as Gmsh 4.8: only triangulated).
// The 1D mesh is unchanged. Quads = 0 splits each
// quadrangle into two triangles.
#pragma once
#include <vector>

#include "common/log.h"
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/boundary_layer/boundary_layer_field.h"
#include "mesh/mesh_data.h"
#include "mesh/tri2d/delaunay2d.h"

namespace geovm::mesh {

// A surface's domain as the unstructured mesher builds it: the kernel's input (one point
// per node: plane surfaces only) and the node of each input point.
struct BoundaryLayerDomain {
  const geo::Kernel& kernel;
  const geo::MeshAttributes& attrs;
  const Mesh& mesh;
  int surface;
  const Tri2DInput& in;
  const std::vector<Tag>& tags;
};

struct BoundaryLayerResult {
  // xy: the domain's points, then the layer's nodes, then the kernel's; tris and quads
  // counter-clockwise in (u, v).
  Tri2DMesh mesh;
  std::vector<int> quads;  // 4 per quadrangle
  size_t columns = 0, layerNodes = 0;
};

// The curves of `layers` that grow a layer into the surface (boundaryLayerCurves), over
// all the fields; logs Gmsh's error for a listed curve two surfaces share.
std::vector<int> surfaceLayerCurves(const geo::Kernel& k, const geo::MeshAttributes& attrs,
                                    const std::vector<BoundaryLayerSpec>& layers, int surface,
                                    Log& log);

// Meshes the domain with the boundary layers of `layers` and the kernel (options `opt`)
// for the rest. Throws Tri2DError when the kernel fails on the remaining domain.
BoundaryLayerResult meshWithBoundaryLayers(const BoundaryLayerDomain& dom,
                                           const std::vector<BoundaryLayerSpec>& layers,
                                           const Tri2DOptions& opt, Log& log);

}  // namespace geovm::mesh
