// The meshing pipeline, as `Mesh N;` and the -N flags run it: the checks of what is not
// implemented, the model's entities synchronised into the mesh, then 1D, 2D (with the
// boundary-layer points moved back into the model, as Gmsh does) and 3D in turn with
// Gmsh's log lines, and the steps Gmsh runs after (subdivision, element order). The
// background size field is compiled for each step against the mesh as it is then.
#pragma once
#include <functional>
#include <vector>

#include "common/log.h"
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/curve_mesher.h"
#include "mesh/fields/field.h"
#include "mesh/high_order.h"
#include "mesh/mesh_data.h"
#include "mesh/surface_mesher.h"
#include "mesh/volume_mesher.h"

namespace geovm::mesh {

// What the pipeline reads: each step's settings (their size-field callbacks and the 2D
// boundary layers are filled in here, from the size fields) and the size fields.
struct MeshModelSettings {
  CurveMeshSettings curves;
  SurfaceMeshSettings surfaces;
  VolumeMeshSettings volumes;
  const FieldDefinitions* fields = nullptr;  // the script's size fields (nullptr: none)
  ViewSamplers views;                        // the views PostView fields read
  int backgroundField = 0;                   // Background Field = n (0: none)
  std::vector<int> boundaryLayerFields;      // BoundaryLayer Field = n, in order
  int boundaryLayerFanElements = 5;          // Mesh.BoundaryLayerFanElements
  int subdivisionAlgorithm = 0;              // Mesh.SubdivisionAlgorithm
  OrderSettings order{1};                    // Mesh.ElementOrder, Mesh.SecondOrder*
  bool renumber = true;                      // Mesh.Renumber: continuous tags after meshing
  bool saveAll = false;                      // Mesh.SaveAll (what is saved is numbered first)
  Tag firstNodeTag = 1;                      // Mesh.FirstNodeTag
  Tag firstElementTag = 1;                   // Mesh.FirstElementTag
  // Another kernel (the OpenCASCADE one; nullptr: none) whose entities join the built-in
  // model's: the pipeline reads both through the view over them (geometry/kernel_view.h),
  // synchronising, meshing each dimension in one pass, sizing (fields), subdividing and
  // raising the order with the same settings and the model's attribute tables.
  geo::Kernel* otherKernel = nullptr;
};

// Meshes the entities of kernel k (the built-in one; `tables`: the attributes and
// physical groups of both kernels' entities) up to `dim` (0 to 3) into `mesh`. The
// kernel is brought up to date first (Kernel::beforeMeshing) and its boundary-layer
// points are moved where 2D meshing placed them. `meshedDim` is set to each dimension
// as it is reached, so after a failure it names the last one finished. Throws
// ScriptError for what cannot be meshed.
void meshModel(geo::Kernel& k, const geo::EntityTables& tables, Mesh& mesh,
               const MeshModelSettings& settings, int dim, int& meshedDim, Log& log);

// Mesh.SubdivisionAlgorithm on a finished mesh (`RefineMesh;`, and after meshing when it
// is not 0): 1 splits into quadrangles (and hexahedra), 0 keeps the element kinds; 2
// and 3 are not implemented. New nodes are snapped to kernel k's geometry (may be null).
void subdivideMesh(const geo::Kernel* k, const geo::MeshAttributes* attrs, Mesh& mesh,
                   int algorithm, bool linear, Log& log);

}  // namespace geovm::mesh
