// What the geometry and mesh natives share: the session's model (with the check that the
// built-in kernel is in effect), the options read into the modules' settings
// (option_settings.h), entity selections out of command blocks, and command results
// (tags, or (dim, tag) pairs when nested).
#pragma once
#include <initializer_list>
#include <span>
#include <vector>

#include "geometry/model.h"
#include "stdlib/command_args.h"
#include "stdlib/option_settings.h"
#include "stdlib/session.h"
#include "vm/native.h"

namespace geovm::stdlib {

std::span<const vm::NativeReg> geoNatives();  // geo_natives.cpp: §2.2 commands
std::span<const vm::NativeReg>
meshAttributeNatives();  // mesh_attribute_natives.cpp: §2.3 attributes, Mesh, Save
std::span<const vm::NativeReg> geoQueryNatives();  // geo_queries.cpp: entity queries
std::span<const vm::NativeReg> fieldNatives();     // field_natives.cpp: mesh size fields
std::span<const vm::NativeReg>
meshEditNatives();  // mesh_edit_natives.cpp: RefineMesh, SetOrder, ...
std::span<const vm::NativeReg> levelsetNatives();   // levelset_natives.cpp: Levelset X, CutMesh
std::span<const vm::NativeReg> partitionNatives();  // partition_natives.cpp: PartitionMesh

// The session, after checking that the built-in kernel is in effect for `command`
// (SetFactory("OpenCASCADE") makes geometry commands fail with a clear error).
Session& builtinKernel(vm::VM& vm, const char* command);

// Publishes the model's bounding box as General.MinX ... General.MaxZ, as Gmsh 4.8.4 reads
// them (GModel::bounds of its synchronised model: the built-in points, mesh nodes and the
// OpenCASCADE entities' boxes), after each synchronisation of a kernel and each Merge; 0
// when the model is empty. (Gmsh's widening of flat boxes and the -1..1 box of an empty
// model, in SetBoundingBox, are its drawing context's, not these options'.)
void publishModelBox(Session& s);
// The OpenCASCADE kernel's synchronisation into Gmsh's model, and the box published.
void synchronizeOcc(Session& s);

// Every tag of dimension `dim` in Gmsh's model: both kernels' (ascending).
std::vector<int> allTags(Session& s, int dim);
// Fills the session's mesh entities from both kernels, as Gmsh synchronises its model.
void syncModelEntities(Session& s);

// The OpenCASCADE natives (occ_natives.cpp): registered after geoNatives(), they take
// over the commands both kernels have and call the built-in ones without
// SetFactory("OpenCASCADE").
std::span<const vm::NativeReg> occNatives();
// The OpenCASCADE entities' bounding entity lists in the mesh as Gmsh's model has them
// (after mesh::syncEntities over the view).
void setOccBoundaryLists(Session& s);
// Merge "x.step|stp|iges|igs|brep" (occ_natives.cpp).
void registerOccReaders(Session& s);

// The kernel whose entities the mesh-attribute commands name (their tags are checked
// in it): the view over both kernels (Session::kernels) once the OpenCASCADE one has
// entities, synchronised first as Gmsh does before such a command; else the built-in one.
const geo::Kernel& attributeKernel(Session& s);

// The tag in `Cmd(tag) = ...` (a number).
int entityTag(const CommandArgs& c, const char* what);

// The entities of a block: Point{..}/Curve{..}/Surface{..}/Volume{..} ({:} for all),
// Physical X{..} (the groups' entities), Duplicata{..} (copies made now), nested
// commands (their results). Other items (Layers, Recombine...) are skipped.
std::vector<geo::DimTag> selection(Session& s, const ItemBlock& block, const char* what);

// The mesh items of an extrusion block (Layers, Recombine, QuadTri..., ScaleLastLayer)
// into `l`; false if there is none (geo_natives.cpp, for both kernels).
bool extrudeLayers(const ItemBlock& block, geo::ExtrudeLayers& l);

// The value a command returns: its tags (mode 1), (dim, tag) pairs (mode 2, nested),
// or nothing (a statement).
vm::Value result(const CommandArgs& c, const std::vector<geo::DimTag>& ents);

}  // namespace geovm::stdlib
