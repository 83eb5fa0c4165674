// Internal interface between the 2D meshing driver (surface_mesher.cpp) and the
// per-kind surface meshers: unstructured (tri2d/surface_param.cpp; a kernel's own
// parametrisation: tri2d/curve_image_surface.cpp), transfinite (structured/), extruded
// with layers (structured/) and the recombination of triangles into quadrangles (quad/).
// Each mesher adds the surface's interior nodes and its elements to the surface's mesh
// entity.
#pragma once
#include <set>
#include <string>
#include <vector>

#include "common/log.h"
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/mesh_data.h"
#include "mesh/surface_mesher.h"

namespace geovm::mesh {

class BoundaryLayerNormals;

// What every surface mesher needs: the kernel and the attributes of its entities, the
// mesh being built, the node index of the points' and curves' nodes (built once: meshing
// a surface does not move them), the settings, the log and the node/element tag counters
// (advanced by each mesher).
struct SurfaceMeshContext {
  const geo::Kernel& kernel;
  const geo::MeshAttributes& attrs;
  Mesh& mesh;
  const NodeIndex& boundary;
  const SurfaceMeshSettings& settings;
  Log& log;
  Tag& nextNode;
  Tag& nextElement;
  std::string progress = {};  // "[ 40%] " while meshing the surfaces (Gmsh's log prefix)
  // The normals boundary-layer surfaces are extruded along (boundary_layer_extrude.h).
  const BoundaryLayerNormals* normals = nullptr;
};

// The nodes of a signed curve's mesh, from its begin to its end point (throws
// ScriptError when the curve has no mesh).
std::vector<Tag> curveChain(const geo::Kernel& k, const Mesh& mesh, int signedCurve);

// The curves of a surface's boundary wires, outer wire first (signed, in wire order).
std::vector<int> surfaceCurves(const geo::Kernel& k, int surface);

// The record of a layered extrusion that made surface s (Layers{}), or nullptr.
const geo::ExtrusionInfo* layeredExtrusion(const geo::Kernel& k, int surface);

// Each returns the number of elements it made on surface s.
size_t meshUnstructuredSurface(SurfaceMeshContext& ctx, int s);
// The meshers of the surfaces meshed in their own parameters (tri2d/curve_image_surface.cpp): the
// triangles and the transfinite grid (4 corners); recombineSurface recombines them.
size_t meshCurveImageSurface(SurfaceMeshContext& ctx, int s);
size_t meshCurveImageTransfinite(SurfaceMeshContext& ctx, int s);
size_t meshTransfiniteSurface(SurfaceMeshContext& ctx, int s);
size_t meshExtrudedSurface(SurfaceMeshContext& ctx, int s);
// False for a top ("Copied") surface of a layered extrusion whose source is not in
// `meshed` yet: as Gmsh, the driver meshes it in a later pass.
bool extrudedSurfaceReady(const geo::Kernel& k, int s, const std::set<int>& meshed);

// Recombines the triangles of surface s (already meshed, of either kernel) into quadrangles,
// as `Recombine Surface` and Mesh.RecombineAll ask, with Gmsh's clean-up passes and smoothing
// on the surface (recombine.cpp).
void recombineSurface(SurfaceMeshContext& ctx, int s);
// Meshes surface s with all quadrangles (Mesh.RecombinationAlgorithm 2 and 3:
// recombine_fullquad.cpp).
size_t meshFullQuadSurface(SurfaceMeshContext& ctx, int s);

// The Gmsh-like progress line before meshing surface s of kernel k, the index-th of
// count ("[ 40%] Meshing surface 12 (Plane, Frontal-Delaunay)"), and the summary line
// after meshing dimension dim (element counts, gamma min/mean, wall time):
// quality_report.cpp.
std::string progressPrefix(size_t index, size_t count);
std::string surfaceProgress(const geo::Kernel& k, int s, const geo::SurfaceAttributes& a,
                            const SurfaceMeshSettings& settings, size_t index, size_t count);
std::string meshReport(const Mesh& mesh, int dim, double seconds, int threads = 1);

}  // namespace geovm::mesh
