// Commands that change a finished mesh: `RefineMesh;`, `SetOrder N;`, `RecombineMesh;`,
// `OptimizeMesh "Laplace2D";`, `RenumberMeshNodes;`, `RenumberMeshElements;`,
// `Coherence Mesh;` (the steps
// Gmsh runs after meshing are in mesh/mesh_model.cpp).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <map>
#include <unordered_set>

#include "mesh/element_types.h"
#include "mesh/high_order.h"
#include "mesh/mesh_model.h"
#include "mesh/mesh_ops.h"
#include "mesh/quad/recombine.h"
#include "stdlib/model_binding.h"

namespace geovm::stdlib {

using vm::Value;
using Args = std::span<Value>;

namespace {

// Every node's coordinates (pointers valid while no node is added).
struct AllNodes {
  mesh::NodeIndex index;
  explicit AllNodes(const mesh::Mesh& m) : index(m) {}
  mesh::NodeCoords coords() const {
    return [this](mesh::Tag t) -> const double* {
      if (!index.has(t)) throw ScriptError(fmt::format("node {} has no coordinates", t));
      return index.xyz(t);
    };
  }
};

void requireFirstOrder(const mesh::Mesh& m, const char* message) {
  for (const mesh::MeshEntity& e : m.entities())
    for (const mesh::ElementBlock& b : e.blocks)
      if (b.size() && mesh::elementType(b.type).order > 1) throw ScriptError(message);
}

const geo::SurfaceGeom* geomOf(const Session& s, const mesh::MeshEntity& e,
                               std::optional<geo::SurfaceGeom>& g) {
  g.reset();
  if (!e.discrete && s.model.surfaces().count(e.tag)) g = s.model.surfaceGeom(e.tag);
  return g ? &*g : nullptr;
}

// `RefineMesh;`: Mesh.SubdivisionAlgorithm's subdivision of the finished mesh.
Value RefineMesh(vm::VM& vm, Args) {
  Session::of(vm).refineMesh(false);
  return {};
}

// Delete Meshes; every node and element goes, the model and its entities stay (Gmsh's
// deleteMesh): the next Mesh N meshes again from scratch.
Value DeleteMeshes(vm::VM& vm, Args a) {
  decodeCommand(a);
  Session& s = Session::of(vm);
  s.mesh.clearMesh();
  s.meshedDim = -1;
  publishMeshCounts(s);
  return {};
}

Value SetOrder(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  std::vector<double> v = c.operands.nums("SetOrder");
  if (v.size() != 1) throw ScriptError("SetOrder needs an order");
  mesh::setOrder(&s.entityKernel(), &s.tables.mesh, s.mesh,
                 orderSettings(s, toInt(v[0], "SetOrder")), s.log);
  renumberAfterChange(s);
  publishMeshCounts(s);
  return {};
}

// Recombines the triangles of every surface (as Gmsh's RecombineMesh, whatever the
// surfaces' Recombine attribute), keeping curve edges.
Value RecombineMesh(vm::VM& vm, Args) {
  Session& s = Session::of(vm);
  requireFirstOrder(s.mesh, "RecombineMesh: the mesh must be of first order");
  const auto start = std::chrono::steady_clock::now();
  const AllNodes nodes(s.mesh);
  std::unordered_set<uint64_t> curveEdges;
  for (const mesh::MeshEntity& e : s.mesh.entities())
    for (const mesh::ElementBlock& b : e.blocks)
      for (size_t i = 0; e.dim == 1 && b.type == 1 && i < b.size(); ++i)
        curveEdges.insert(mesh::EdgeNodes::key(b.nodes[2 * i], b.nodes[2 * i + 1]));
  auto fixed = [&](mesh::Tag x, mesh::Tag y) {
    return curveEdges.count(mesh::EdgeNodes::key(x, y)) > 0;
  };
  const int algo = int(s.options.number("Mesh.RecombinationAlgorithm"));
  const int smoothing = int(s.options.number("Mesh.Smoothing"));
  mesh::Tag next = s.mesh.maxElementTag() + 1;
  std::optional<geo::SurfaceGeom> g;
  for (mesh::MeshEntity& e : s.mesh.entities()) {
    if (e.dim != 2) continue;
    const double angle = s.tables.mesh.surface(e.tag).recombineAngle;  // 45 if unset
    mesh::RecombineStats st = mesh::recombineTriangles(e, nodes.coords(), fixed,
                                                       algo == 1 || algo == 3 ? 1 : 0, angle, next);
    if (st.quads)
      mesh::smoothSurface(e, nodes.coords(), geomOf(s, e, g),
                          mesh::kQuadSmoothingSweeps * smoothing);
  }
  s.log.infof("Done recombining 2D mesh (Wall {:g}s)",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  renumberAfterChange(s);
  publishMeshCounts(s);
  return {};
}

Value OptimizeMesh(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  if (c.operands.size() != 1 || !c.operands.item(0).isStr())
    throw ScriptError("OptimizeMesh needs a method name");
  const std::string method = c.operands.item(0).str();
  if (method != "Laplace2D")
    throw ScriptError(
        fmt::format("OptimizeMesh \"{}\" is not implemented (\"Laplace2D\" is)", method));
  s.log.infof("Optimizing mesh ({})...", method);
  requireFirstOrder(
      s.mesh,
      "Surface mesh smoothing only valid for first order mesh (use the high-order optimization "
      "tools for high-order meshes)");
  const AllNodes nodes(s.mesh);
  std::optional<geo::SurfaceGeom> g;
  for (mesh::MeshEntity& e : s.mesh.entities())
    if (e.dim == 2)
      mesh::smoothSurface(e, nodes.coords(), geomOf(s, e, g),
                          std::max(1, int(s.options.number("Mesh.Smoothing"))));
  s.log.infof("Done optimizing mesh ({})", method);
  renumberAfterChange(s);
  return {};
}

// `RenumberMeshNodes;` and `RenumberMeshElements;`: Gmsh's renumbering on demand
// (whatever Mesh.Renumber says).
Value RenumberMeshNodes(vm::VM& vm, Args) {
  Session& s = Session::of(vm);
  const Numbering n = numbering(s);
  mesh::renumberMeshNodes(s.mesh, n.saveAll, n.firstNode);
  return {};
}

Value RenumberMeshElements(vm::VM& vm, Args) {
  Session& s = Session::of(vm);
  const Numbering n = numbering(s);
  mesh::renumberMeshElements(s.mesh, n.saveAll, n.firstElement);
  return {};
}

// `Coherence Mesh;`: Gmsh's removeDuplicateMeshVertices. Nodes within Geometry.Tolerance
// times the box diagonal (in each coordinate) of an earlier node, in entity order of
// increasing dimension, are replaced by it in every element; tags are not renumbered.
Value CoherenceMesh(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  decodeCommand(a);
  const double tol =
      mesh::defaultCoherenceTolerance(s.mesh, s.options.number("Geometry.Tolerance"));
  s.log.info("Removing duplicate mesh nodes...");
  const size_t n = mesh::coherenceMesh(s.mesh, tol);
  s.log.infof("Found {} duplicate nodes ", n);
  if (!n) {
    s.log.info("No duplicate nodes found");
  } else {
    s.log.infof("Removed {} duplicate mesh node{}", n, n > 1 ? "s" : "");
    s.log.info("Done removing duplicate mesh nodes");
  }
  publishMeshCounts(s);
  return {};
}

// clang-format off
const vm::NativeReg kMeshEditNatives[] = {
    {"mesh.Coherence Mesh", 1, -1, CoherenceMesh},
    {"mesh.RefineMesh", 1, -1, RefineMesh},
    {"mesh.Delete Meshes", 1, -1, DeleteMeshes},
    {"mesh.SetOrder", 1, -1, SetOrder},
    {"mesh.RecombineMesh", 1, -1, RecombineMesh},
    {"mesh.OptimizeMesh", 1, -1, OptimizeMesh},
    {"mesh.RenumberMeshNodes", 1, -1, RenumberMeshNodes},
    {"mesh.RenumberMeshElements", 1, -1, RenumberMeshElements},
};
// clang-format on

}  // namespace

std::span<const vm::NativeReg> meshEditNatives() { return kMeshEditNatives; }

}  // namespace geovm::stdlib
