// 2D meshing of the model's surfaces, plane and curved: the 1D mesh of each surface's
// boundary loops is mapped into the surface's (u, v) parameter space, triangulated and
// refined there under the metric the surface induces by the 2D kernel
// (mesh/tri2d/delaunay2d.h) with Frontal-Delaunay, Delaunay or MeshAdapt, and the new
// nodes are mapped back; the boundary mesh is kept unchanged. Transfinite, extruded and
// recombined surfaces go to their own meshers (surface_parts.h). What is not meshed yet
// stops with a clear error naming the surface.
#pragma once
#include <functional>

#include "common/log.h"
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/boundary_layer/boundary_layer_field.h"
#include "mesh/fields/field.h"
#include "mesh/mesh_data.h"
#include "mesh/model_sync.h"

namespace geovm::mesh {

struct SurfaceMeshSettings {
  int algorithm = 6;        // Mesh.Algorithm (5 Delaunay; 6 and the others Frontal)
  double sizeFactor = 1.0;  // Mesh.MeshSizeFactor
  double sizeMin = 0.0, sizeMax = 1e22;
  bool extendFromBoundary = true;  // Mesh.MeshSizeExtendFromBoundary
  int smoothing = 1;               // Mesh.Smoothing
  // Mesh.MeshSizeFromCurvature (elements per 2 pi radians of the surface's largest
  // curvature; 0: off). Read by the kernel surface mesher (the OpenCASCADE faces).
  int sizeFromCurvature = 0;

  // Size fields: the background field's size at a point of a surface (the surface's tag
  // is for fields restricted to entities; empty: no background field).
  std::function<double(int surface, double x, double y, double z)> field;
  // Anisotropic meshing (surfaces asking for algorithm 7, BAMG, under an anisotropic
  // background field): Gmsh's BGM_MeshMetric at a point, the field's metric
  // {m11, m22, m33, m12, m13, m23} intersected with the isotropic model size and scaled
  // by the size factor (empty: the field is isotropic), and the BAMG options.
  std::function<void(int surface, double x, double y, double z, double m[6])> metric;
  // The session's views (boundary layers extruded `Using View[i]`; empty: none), and the
  // background field's value at a point (`Using View[-5]`; empty: no background field).
  ViewSamplers views;
  std::function<double(double x, double y, double z)> backgroundSize;
  double anisoMax = 1e33;    // Mesh.AnisoMax
  double smoothRatio = 1.8;  // Mesh.SmoothRatio

  // 2D boundary layers (`BoundaryLayer Field = n;`): the fields, in the script's order.
  std::vector<BoundaryLayerSpec> boundaryLayers;

  // Structured meshes (transfinite and extruded surfaces).
  bool transfiniteTri = false;  // Mesh.TransfiniteTri: specific grid of 3-sided surfaces

  // Recombination into quadrangles.
  bool recombineAll = false;  // Mesh.RecombineAll
  int recombinationAlgorithm =
      1;  // Mesh.RecombinationAlgorithm (0 simple, 1 blossom, 2/3 full-quad)
  int recombineOptimizeTopology = 5;  // Mesh.RecombineOptimizeTopology (clean-up passes)

  // Compound surfaces (compound_surface.h).
  bool compoundClassify = true;     // Mesh.CompoundClassify
  double compoundSizeFactor = 0.5;  // Mesh.CompoundMeshSizeFactor

  // Quality and reporting.

  // Remeshes straight curves whose end points a boundary layer moved (set by the
  // pipeline: curve_mesher.h remeshStraightCurves with the 1D settings; empty: an error).
  std::function<void(const std::vector<int>& curves, Tag& nextNode, Tag& nextElement)> remeshCurves;
};

// Meshes every surface of kernel k (one kernel, or the view over both:
// geometry/kernel_view.h) into `mesh`, whose points and curves are meshed (meshCurves),
// with the attributes `attrs` holds for them; node and element tags continue the mesh's.
// How a surface is parametrised picks the meshers of its kind
// (Kernel::meshedInOwnParameters): Gmsh's parametrisations of the built-in kernel's
// surfaces go to tri2d/surface_param.cpp and the transfinite, recombination and
// full-quad meshers; a kernel's own (u, v), the boundary mapped there by the curves'
// images (seams and poles of OpenCASCADE faces), to tri2d/curve_image_surface.cpp.
// Throws ScriptError for a surface it cannot mesh.
void meshSurfaces(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                  const SurfaceMeshSettings& settings, Log& log);

}  // namespace geovm::mesh
