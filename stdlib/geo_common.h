// What the geometry and mesh natives share: the session's model, the Geometry.* and
// Mesh.* options read into the modules' settings structs, entity selections out of
// command blocks, and command results (tags, or (dim, tag) pairs when nested).
#pragma once
#include <initializer_list>
#include <span>
#include <vector>

#include "geometry/model.h"
#include "mesh/io/mesh_io.h"
#include "mesh/model_sync.h"
#include "mesh/surface_mesher.h"
#include "mesh/volume_mesher.h"
#include "stdlib/command_args.h"
#include "stdlib/session.h"
#include "vm/native.h"

namespace geovm::stdlib {

std::span<const vm::NativeReg> geoNatives();      // geo_natives.cpp: §2.2 commands
std::span<const vm::NativeReg> geoMeshNatives();  // geo_mesh_natives.cpp: §2.3 attributes, Mesh, Save
std::span<const vm::NativeReg> geoQueryNatives(); // geo_queries.cpp: entity queries
std::span<const vm::NativeReg> fieldNatives();    // field_natives.cpp: mesh size fields
std::span<const vm::NativeReg> meshCmdNatives();  // mesh_cmd_natives.cpp: RefineMesh, SetOrder, ...
std::span<const vm::NativeReg> levelsetNatives(); // levelset_natives.cpp: Levelset X, CutMesh

// The session, after checking that the built-in kernel is in effect for `command`
// (SetFactory("OpenCASCADE") makes geometry commands fail with a clear error).
Session& builtinKernel(vm::VM& vm, const char* command);

// Geometry.* options (and General.ExpertMode), read at each call.
geo::GeoSettings geoSettings(const Session& s);
// Mesh.* options for the 0D/1D meshers and for the writers.
mesh::MeshSettings meshSettings(const Session& s);
// Mesh.* options for the 2D meshers.
mesh::SurfaceMeshSettings surfaceMeshSettings(const Session& s);
// Mesh.* options for the 3D meshers.
mesh::VolumeMeshSettings volumeMeshSettings(const Session& s);
mesh::WriteSettings writeSettings(const Session& s);

// Every tag of dimension `dim` in Gmsh's model: both kernels' (ascending).
std::vector<int> allTags(Session& s, int dim);
// Fills the session's mesh entities from both kernels, as Gmsh synchronises its model.
void syncModelEntities(Session& s);

// The OpenCASCADE natives (occ_natives.cpp): registered after geoNatives(), they take
// over the commands both kernels have and call the built-in ones without
// SetFactory("OpenCASCADE").
std::span<const vm::NativeReg> occNatives();
// The glue from the OpenCASCADE kernel to the mesh (occ_mesh_adapter.cpp): adds its
// entities (and their physical groups) to the session's mesh after mesh::syncEntities.
void syncOccEntities(Session& s);
// Throws the clear "not implemented yet" error for what cannot be meshed yet with
// OpenCASCADE entities (surfaces and volumes, or both kernels at once), up to `dim`.
void checkOccMeshable(const Session& s, int dim);
// Meshes the OpenCASCADE kernel's points and curves (after mesh::meshCurves).
void meshOccCurves(Session& s, const mesh::MeshSettings& settings);
// Merge "x.step|stp|iges|igs|brep" (occ_natives.cpp).
void registerOccReaders(Session& s);

// The tag in `Cmd(tag) = ...` (a number).
int entityTag(const CommandArgs& c, const char* what);

// The entities of a block: Point{..}/Curve{..}/Surface{..}/Volume{..} ({:} for all),
// Physical X{..} (the groups' entities), Duplicata{..} (copies made now), nested
// commands (their results). Other items (Layers, Recombine...) are skipped.
std::vector<geo::DimTag> selection(Session& s, const ItemBlock& block, const char* what);

// The value a command returns: its tags (mode 1), (dim, tag) pairs (mode 2, nested),
// or nothing (a statement).
vm::Value result(const CommandArgs& c, const std::vector<geo::DimTag>& ents);

// Meshes the model up to `dim` (0 or 1; 2 and 3 throw "not implemented") into the
// session's mesh, as `Mesh dim;` and the -N flags do.
void meshModel(Session& s, int dim);
// After meshing up to `dim` (meshModel): Mesh.SubdivisionAlgorithm (dim >= 2) and
// Mesh.ElementOrder, as Gmsh runs them (mesh_cmd_natives.cpp).
void finishMesh(Session& s, int dim);
// Sets the Mesh.Nb* statistics options from the current mesh.
void publishMeshCounts(Session& s);
// Writes the session's mesh (synchronising the entities first if it was never meshed).
void saveMesh(Session& s, const std::string& path);
// Merge "file.msh" / "file.stl" and mesh files on the command line: their mesh becomes
// discrete entities of the session's mesh, kept when the CAD model is synchronised.
void registerMeshReaders(Session& s);

}  // namespace geovm::stdlib
