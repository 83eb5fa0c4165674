// Mesh operations that need only the data model: Delete Mesh, Coherence Mesh (merging
// duplicate nodes with a spatial hash), renumbering, TransformMesh and ReverseMesh.
#pragma once
#include <array>
#include <utility>
#include <vector>

#include "common/source_loc.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

using DimTags = std::vector<std::pair<int, int>>;  // (dim, tag); empty means every entity

// Removes every node and element (entities and physical groups stay).
void deleteMesh(Mesh& mesh);

// For points xyz (3 per point), the index of the first earlier point within `tol` of
// each point in every coordinate (itself when none), found with a spatial hash: O(n).
std::vector<size_t> mergeClosePoints(const std::vector<double>& xyz, double tol);

// Coherence Mesh: merges nodes closer than `tol` (max-norm), keeping the first in entity
// order (lowest dimension first), rewrites elements and periodic links. Returns the
// number of nodes removed.
size_t coherenceMesh(Mesh& mesh, double tol);
// Gmsh's default tolerance: Geometry.Tolerance (relTol) times the mesh's bounding box
// diagonal.
double defaultCoherenceTolerance(const Mesh& mesh, double relTol = 1e-8);

// Renumbers nodes (resp. elements) densely from `first`, in entity order.
void renumberNodes(Mesh& mesh, Tag first = 1);
void renumberElements(Mesh& mesh, Tag first = 1);
// Mesh.Renumber after mesh generation, as Gmsh does it: nodes and elements numbered
// first, first + 1, ... (Mesh.FirstNodeTag, Mesh.FirstElementTag) in entity order, those
// that will be saved (the physical-group rule, unless `saveAll`) first, so that the saved
// file has continuous tags. renumberMeshNodes / renumberMeshElements do one half each
// (the RenumberMeshNodes; and RenumberMeshElements; commands).
void renumberMesh(Mesh& mesh, bool saveAll, Tag firstNode = 1, Tag firstElement = 1);
void renumberMeshNodes(Mesh& mesh, bool saveAll, Tag first = 1);
void renumberMeshElements(Mesh& mesh, bool saveAll, Tag first = 1);

// TransformMesh: applies the affine map m (4x4 row-major, or the first 12 entries) to
// the nodes of `entities` and the nodes their elements use.
void transformMesh(Mesh& mesh, const std::array<double, 16>& m, const DimTags& entities = {});

// ReverseMesh: reverses the orientation of the elements of `entities`. Throws
// ScriptError for element types whose reversal is not known.
void reverseMesh(Mesh& mesh, const DimTags& entities = {});

}  // namespace geovm::mesh
