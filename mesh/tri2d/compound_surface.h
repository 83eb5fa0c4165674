// `Compound Surface{s1, s2, ...};`: the surfaces meshed as one, as Gmsh 4.8 does it. The
// members are first meshed on their own (finer, by Mesh.CompoundMeshSizeFactor, and
// without their embedded points and curves); the union of these meshes is mapped onto
// the unit disk (compound_param.h); a discrete surface of tag 100000 + s1, bounded by
// the curves used by one member only (a curve of a `Compound Curve` replaced by the
// compound's discrete curve), is meshed in that disk with the metric of the map, with
// the members' embedded entities; its nodes are mapped back onto the members' mesh.
// With Mesh.CompoundClassify (the default) the new mesh replaces the members' (each node
// on the member whose triangle holds it, each triangle on the member of its first
// interior node, else on s1) and the discrete surface keeps no mesh; without, the
// members keep their meshes and the discrete surface gets the new one and the members'
// physical groups.
#pragma once
#include "mesh/surface_parts.h"

namespace geovm::mesh {

// Whether surface `tag` of kernel k is a member of a compound surface (`attrs`).
bool isCompoundMember(const geo::Kernel& k, const geo::MeshAttributes& attrs, int tag);

// Meshes every compound surface of the model (its members are meshed); returns the
// number of compounds meshed. Throws ScriptError for a compound it cannot mesh.
size_t meshCompoundSurfaces(SurfaceMeshContext& ctx);

}  // namespace geovm::mesh
