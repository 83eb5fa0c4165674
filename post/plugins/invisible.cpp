// Plugin(Invisible), as Gmsh 4.8.4's: with DeleteElements, the elements of every hidden
// curve, surface and volume are removed from the session's mesh (their nodes stay);
// with ReverseElements, those of the hidden entities are reversed and the entities
// shown again. Each says how many elements it changed.
#include <fmt/format.h>

#include "mesh/mesh_ops.h"
#include "post/plugins/plugin.h"

namespace geovm::post {

void runInvisible(const PluginValues& v, PluginHost& host) {
  mesh::Mesh& m = host.editMesh();
  if (v.number("DeleteElements") != 0) {
    size_t n = 0;
    for (mesh::MeshEntity& e : m.entities()) {
      if (e.dim < 1 || host.entityVisible(e.dim, e.tag)) continue;
      n += e.numElements();
      e.blocks.clear();
    }
    host.info(fmt::format("Removed {} elements", n));
  }
  if (v.number("ReverseElements") != 0) {
    size_t n = 0;
    mesh::DimTags hidden;
    for (const mesh::MeshEntity& e : m.entities()) {
      if (e.dim < 1 || host.entityVisible(e.dim, e.tag)) continue;
      n += e.numElements();
      hidden.emplace_back(e.dim, e.tag);
    }
    if (!hidden.empty()) mesh::reverseMesh(m, hidden);
    for (auto [dim, tag] : hidden) host.showEntity(dim, tag);
    host.info(fmt::format("Reversed {} elements", n));
  }
}

}  // namespace geovm::post
