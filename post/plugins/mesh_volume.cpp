// Plugin(MeshVolume), as Gmsh 4.8.4's: the measure of the session's mesh (lengths of
// lines, areas of surface elements, volumes of 3D elements, 1 per point element) over
// the entities of dimension `Dimension` (every entity when it is negative), only those
// of physical group `PhysicalGroup` unless it is -1; the result goes into a new view of
// one scalar point at the center of the model's box, shown as numbers. Elements are
// measured by Gauss rules on their first-order shape; curved (high-order) elements are
// an error rather than a wrong number.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

#include "common/source_loc.h"
#include "mesh/element_types.h"
#include "post/plugins/plugin.h"
#include "post/plugins/shape_functions.h"
#include "post/views/model_data.h"

namespace geovm::post {

namespace {

// The measure of the elements of one entity.
double entityMeasure(const mesh::MeshEntity& ent, const mesh::NodeIndex& nodes) {
  double sum = 0, x[8], y[8], z[8], ones[8] = {1, 1, 1, 1, 1, 1, 1, 1};
  for (const mesh::ElementBlock& b : ent.blocks) {
    const mesh::ElementType& t = mesh::elementType(b.type);
    if (t.family == mesh::Family::Point) {
      sum += double(b.size());
      continue;
    }
    if (t.order > 1 || t.numNodes > 8)
      throw ScriptError(fmt::format(
          "Plugin(MeshVolume): the volume of curved ({}) elements is not implemented yet", t.name));
    ElementGeometry g{shapeOf(t.family), x, y, z};
    for (size_t e = 0; e < b.size(); ++e) {
      for (int n = 0; n < t.numNodes; ++n) {
        const double* p = nodes.xyz(b.nodes[e * size_t(t.numNodes) + size_t(n)]);
        x[n] = p[0], y[n] = p[1], z[n] = p[2];
      }
      sum += integrateScalar(g, ones);
    }
  }
  return sum;
}

}  // namespace

void runMeshVolume(const PluginValues& v, PluginHost& host) {
  int physical = v.integer("PhysicalGroup"), dim = v.integer("Dimension");
  const mesh::Mesh& m = host.mesh();
  if (!m.numNodes()) return host.error("Plugin(MeshVolume) needs a mesh");
  mesh::NodeIndex nodes(m);
  double vol = 0;
  bool any = false;
  mesh::BBox box;
  for (const mesh::MeshEntity& e : m.entities()) {
    if (!e.box.empty) box.add(e.box);
    if (dim >= 0 && e.dim != dim) continue;
    if (physical != -1 && std::none_of(e.physicals.begin(), e.physicals.end(),
                                       [&](int p) { return std::abs(p) == physical; }))
      continue;
    any = true;
    vol += entityMeasure(e, nodes);
  }
  if (box.empty)  // entities without boxes: the box of the nodes
    for (const mesh::MeshEntity& e : m.entities())
      for (size_t n = 0; n < e.numNodes(); ++n) box.add(&e.xyz[3 * n]);
  if (!any) host.warning("The specified domain is empty");
  host.info(fmt::format("Mesh volume (physical {} | dimension {}): {:g}", physical, dim, vol));
  auto out = std::make_shared<ListData>();
  double center[3];
  for (int k = 0; k < 3; ++k) center[k] = (box.min[size_t(k)] + box.max[size_t(k)]) / 2;
  out->addElement(0, false, center, {&vol, 1});
  out->name = "MeshVolume";
  out->finalize();
  int i = host.addView(out, "MeshVolume.pos");
  host.setViewOption(i, "IntervalsType", 4);  // Numeric
}

}  // namespace geovm::post
