// The 0D/1D meshing driver: one node and one point element per point of the model, then
// the line elements of each curve with the 1D mesher (mesher1d.h), numbered as Gmsh
// numbers them. Settings come as a plain struct (stdlib fills it from the options).
#pragma once
#include <functional>
#include <vector>

#include "common/log.h"
#include "geometry/entities.h"
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/mesh_data.h"
#include "mesh/mesher1d.h"

namespace geovm::mesh {

// Nodes imposed at a curve's ends: parameters from the begin (end) point inward. The
// rest of the curve is meshed between the innermost ones, as Gmsh, unfiltered.
struct CurveEndNodes {
  std::vector<double> begin, end;
  bool empty() const { return begin.empty() && end.empty(); }
};

// The options the 0D/1D meshing steps read.
struct CurveMeshSettings {
  Mesh1DOptions curve;         // Mesh.MinimumCurveNodes, ... (modelSize is computed)
  double sizeFactor = 1.0;     // Mesh.MeshSizeFactor (-clscale)
  double sizeMin = 0.0;        // Mesh.MeshSizeMin (-clmin)
  double sizeMax = 1e22;       // Mesh.MeshSizeMax (-clmax)
  bool sizeFromPoints = true;  // Mesh.MeshSizeFromPoints
  int sizeFromCurvature = 0;   // Mesh.MeshSizeFromCurvature (elements per 2*pi)
  // Curves of recombined surfaces get the node parity recombination needs.
  bool recombineAll = false;       // Mesh.RecombineAll
  int recombinationAlgorithm = 1;  // Mesh.RecombinationAlgorithm
  // The background size field's size at a point of a curve (the curve's tag is for
  // fields restricted to entities; empty: no background field).
  std::function<double(int curve, double x, double y, double z)> field;
  // The background field's metric {m11, m22, m33, m12, m13, m23} at a point of a curve,
  // set when Mesh.Algorithm is 7 (BAMG) and the field is anisotropic: curves are then
  // meshed in the metric, intersected with the isotropic size (empty: not anisotropic).
  std::function<void(int curve, double x, double y, double z, double m[6])> metric;
  // The largest curvature of the surfaces a curve bounds at its parameter t, for
  // sizeFromCurvature (surface_curvature.h; empty: the curves' own curvature only).
  std::function<double(int curve, double t)> surfaceCurvature;
  // The extra nodes a 2D boundary layer puts at a curve's ends (Gmsh's
  // addBoundaryLayerPoints: mesh/boundary_layer/boundary_layer_field.h); empty: none.
  std::function<CurveEndNodes(int curve)> endNodes;
};

// Meshes every point and curve of kernel k (the built-in one, then the OpenCASCADE one:
// node and element tags continue the mesh's) into `mesh`, whose entities come from
// syncEntities (model_sync.h) and whose earlier mesh the pipeline has cleared, read
// through geo::Kernel with the attributes `attrs` holds for them: one node and one
// point element per point (Kernel::meshPoints), then the line elements of each curve
// (copied from its source's layers for a layered extrusion, Kernel::extrusion; none for
// a degenerated curve), then compound curves, with node and element tags numbered as
// Gmsh numbers them (points first, then curves by increasing tag).
void meshCurves(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                const CurveMeshSettings& settings, Log& log);

// Meshes again the straight curves `curves` between the current nodes of their end
// points (which a boundary layer moved: Gmsh remeshes the other curves on its moved GEO
// points), with the settings of meshCurves; node and element tags continue the mesh's.
// Throws ScriptError for a curve that is not straight (its moved shape is not computed).
void remeshStraightCurves(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                          const CurveMeshSettings& s, const std::vector<int>& curves, Tag& nextNode,
                          Tag& nextElement);

// Meshes `curve` (set in `in`) with the sizes of its end points (their `lc`) and the
// options; `curveTag` is the mesh entity's tag (for fields restricted to curves).
CurveMesh1D meshWithPointSizes(CurveMeshInput& in, const CurveEvaluator& curve,
                               const geo::Point& pb, const geo::Point& pe,
                               const CurveMeshSettings& s, double modelSize, int curveTag);

}  // namespace geovm::mesh
