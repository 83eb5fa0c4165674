// The option database read into the geometry and mesh modules' settings structs: the
// one place where Geometry.* and Mesh.* option names meet those modules (which take
// plain structs), and the Mesh.Nb* statistics written back after meshing.
#pragma once
#include <memory>
#include <vector>

#include "geometry/model.h"
#include "mesh/high_order.h"
#include "mesh/io/mesh_io.h"
#include "mesh/mesh_model.h"
#include "mesh/partition/partition.h"
#include "stdlib/options.h"

namespace geovm::stdlib {

class Session;

// Geometry.* options (and General.ExpertMode), read at each call.
geo::GeoSettings geoSettings(const Session& s);
// Geometry.OldRuledSurface and Geometry.ExactExtrusion given to the built-in model, which
// reads them when it evaluates a surface (as Gmsh, at each use, not at its creation).
void applySurfaceEvaluation(Session& s);
// Point(t) = {x, y, z<, lc>}: Gmsh multiplies the coordinates and the size by
// Geometry.ScalingFactor (its value when the statement runs; both kernels).
void scalePoint(const Session& s, std::vector<double>& xyzlc);
// Mesh.* options of the 0D/1D meshers.
mesh::CurveMeshSettings curveMeshSettings(const Session& s);
// Mesh.* options of the 2D meshers.
mesh::SurfaceMeshSettings surfaceMeshSettings(const Session& s);
// Mesh.* options of the 3D meshers.
mesh::VolumeMeshSettings volumeMeshSettings(const Session& s);
// Mesh.* options of the file writers.
mesh::WriteSettings writeSettings(const Session& s);
// Mesh.SecondOrder* options, for element order `order`.
mesh::OrderSettings orderSettings(const Session& s, int order);
// Mesh.Partition* and Mesh.Metis* options of mesh partitioning (the number of parts is
// the caller's).
mesh::partition::Settings partitionSettings(const Session& s);
// Hooks for the options whose setting changes others (stdlib/partition_natives.cpp):
// Mesh.NbPartitions = N also sets Mesh.MetisAlgorithm (1 up to 8 parts, else 2) and
// clamps N at 0, as Gmsh's opt_mesh_partition_num; every other option goes to `next`.
std::unique_ptr<Options::Hooks> makeMeshOptionHooks(Session& s,
                                                    std::unique_ptr<Options::Hooks> next);
// Everything the meshing pipeline reads: the settings above and the session's size
// fields.
mesh::MeshModelSettings meshModelSettings(const Session& s);

// Sets the Mesh.Nb* statistics options from the session's mesh (Gmsh's read-only
// options, which scripts read after `Mesh N;`, e.g. to check the number of tetrahedra).
void publishMeshCounts(Session& s);

// Mesh.SaveAll, Mesh.FirstNodeTag and Mesh.FirstElementTag: how the mesh is renumbered.
struct Numbering {
  bool saveAll = false;
  mesh::Tag firstNode = 1, firstElement = 1;
};
Numbering numbering(const Session& s);
// As Gmsh after every step that changes the mesh (Mesh.Renumber): nodes and elements
// numbered continuously, what will be saved first (mesh/mesh_ops.h).
void renumberAfterChange(Session& s);

}  // namespace geovm::stdlib
