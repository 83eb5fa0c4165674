// Plugin(NewView): a mesh-based view "New view" on the session's mesh holding `Value`
// in each of its `NumComp` components, at every node (Type "NodeData") or on every
// element (Type "ElementData", those of the physical group `PhysicalGroup` or all), by
// increasing tag. As in Gmsh 4.8.4, `ViewTag` reaches the view's time, not its tag
// (Gmsh passes it where the constructor takes the time).
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "post/plugins/plugin.h"

namespace geovm::post {

void runNewView(const PluginValues& v, PluginHost& host) {
  int numComp = v.integer("NumComp");
  double value = v.number("Value");
  int phys = v.integer("PhysicalGroup");
  const std::string& type = v.string("Type");
  const mesh::Mesh& m = host.mesh();
  if (m.numElements() == 0)
    return host.error("No mesh available to create the view: please mesh your model!");
  if (numComp < 1) return host.error("Bad number of components for Plugin(NewView)");
  if (type != "NodeData" && type != "ElementData")
    return host.error("Unknown data type for Plugin(NewView)");
  bool nodeData = type == "NodeData";
  std::vector<mesh::Tag> tags;
  for (const mesh::MeshEntity& e : m.entities()) {
    if (nodeData) {
      tags.insert(tags.end(), e.nodeTags.begin(), e.nodeTags.end());
      continue;
    }
    if (phys != -1 && std::none_of(e.physicals.begin(), e.physicals.end(),
                                   [&](int p) { return std::abs(p) == phys; }))
      continue;
    for (const mesh::ElementBlock& b : e.blocks)
      tags.insert(tags.end(), b.tags.begin(), b.tags.end());
  }
  std::sort(tags.begin(), tags.end());
  tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
  auto d = std::make_shared<ModelData>(nodeData ? ModelKind::NodeData : ModelKind::ElementData);
  d->name = "New view";
  ModelStep& st = d->step(0);
  st.time = v.number("ViewTag");
  st.numComp = numComp;
  st.values.reserve(tags.size() * size_t(numComp));
  for (mesh::Tag t : tags) {
    double* r = st.addRecord(t, 1);
    std::fill(r, r + numComp, value);
    st.noteLastRecord();
  }
  st.partitions.push_back(1);
  d->finalize(m);
  host.addView(d, "New view.msh");
}

}  // namespace geovm::post
