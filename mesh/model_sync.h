// From the geometry model to the mesh: fills the mesh's entities (topology with
// orientation signs, physical groups, names, bounding boxes) from the built-in CAD
// model, as Gmsh synchronises its GEO kernel into its model, and meshes points (0D)
// and curves (1D) with the 1D mesher. Settings come as a plain struct (stdlib fills it
// from the option database).
#pragma once
#include <functional>

#include "common/log.h"
#include "geometry/model.h"
#include "mesh/mesh_data.h"
#include "mesh/mesher1d.h"

namespace geovm::mesh {

// The options the 0D/1D meshing steps read.
struct MeshSettings {
  Mesh1DOptions curve;            // Mesh.MinimumCurveNodes, ... (modelSize is computed)
  double sizeFactor = 1.0;        // Mesh.MeshSizeFactor (-clscale)
  double sizeMin = 0.0;           // Mesh.MeshSizeMin (-clmin)
  double sizeMax = 1e22;          // Mesh.MeshSizeMax (-clmax)
  bool sizeFromPoints = true;     // Mesh.MeshSizeFromPoints
  int sizeFromCurvature = 0;      // Mesh.MeshSizeFromCurvature (elements per 2*pi)
  // Curves of recombined surfaces get the node parity recombination needs.
  bool recombineAll = false;       // Mesh.RecombineAll
  int recombinationAlgorithm = 1;  // Mesh.RecombinationAlgorithm
  // The background size field's size at a point of a curve (the curve's tag is for
  // fields restricted to entities; empty: no background field).
  std::function<double(int curve, double x, double y, double z)> field;
};

// Replaces the entities of `mesh` (and their mesh) by those of `model`.
void syncEntities(const geo::Model& model, Mesh& mesh);

// Meshes every point and curve of `model` into `mesh` (whose entities come from
// syncEntities): one node and one point element per point, then the line elements of
// each curve, with node and element tags numbered as Gmsh numbers them (points first,
// then curves by increasing tag).
void meshCurves(const geo::Model& model, Mesh& mesh, const MeshSettings& settings, Log& log);

// Meshes `curve` (set in `in`) with the sizes of its end points (their `lc`) and the
// options; `curveTag` is the mesh entity's tag (for fields restricted to curves).
// Also used for the curves of the OpenCASCADE kernel (stdlib/occ_mesh_adapter.cpp).
CurveMesh1D meshWithPointSizes(CurveMeshInput& in, const CurveEvaluator& curve, const geo::Point& pb,
                               const geo::Point& pe, const MeshSettings& s, double modelSize,
                               int curveTag);

}  // namespace geovm::mesh
