// Plugin(SimplePartition), as Gmsh 4.8.4's: the mesh cut into NumSlicesX x NumSlicesY x
// NumSlicesZ slabs of the bounding box, each element in the slab of its barycentre. The
// slab ends are MappingX/Y/Z(t) (an expression of t in [0, 1], the MathEval language of
// mesh/fields) scaled to the box; the partitioned entities are then made as PartitionMesh
// makes them (mesh/partition, through the host), with the topology if CreateTopology.
#include <fmt/format.h>

#include <array>
#include <string>
#include <vector>

#include "mesh/fields/field_expr.h"
#include "mesh/mesh_data.h"
#include "post/plugins/plugin.h"

namespace geovm::post {

namespace {

constexpr const char* kVars[] = {"t"};

// The n + 1 slab ends along one axis: lo + f(p / n) (hi - lo), f the mapping (t itself
// where it cannot be evaluated, as Gmsh's mathEvaluator falls back).
std::vector<double> slabEnds(int n, const std::string& mapping, double lo, double hi,
                             PluginHost& host) {
  mesh::FieldExpression f;
  std::string err;
  const bool ok = f.compile(mapping, err, kVars);
  if (!ok) host.error(fmt::format("Plugin(SimplePartition): {}: {}", mapping, err));
  std::vector<double> ends(size_t(n) + 1);
  for (int p = 0; p <= n; p++) {
    double t = double(p) / double(n);
    if (ok) t = f.eval(0, 0, 0, nullptr, &t);
    ends[size_t(p)] = lo + t * (hi - lo);
  }
  return ends;
}

// The 1-based part of a point, 0 when it is in no slab (Gmsh's test: a slab is
// (end[k], end[k+1]], the first one also holds end[0]; an axis with one end is ignored).
int partOf(const std::array<double, 3>& c, const std::array<std::vector<double>, 3>& ends) {
  std::array<int, 3> slab{};
  for (int a = 0; a < 3; a++) {
    const std::vector<double>& e = ends[size_t(a)];
    const size_t n = e.size() - 1;
    if (e[0] == e[n]) continue;  // a flat axis: every point is in the first slab
    int found = -1;
    for (size_t k = 0; k < n && found < 0; k++)
      if ((k == 0 && e[0] == c[size_t(a)]) || (e[k] < c[size_t(a)] && c[size_t(a)] <= e[k + 1]))
        found = int(k);
    if (found < 0) return 0;
    slab[size_t(a)] = found;
  }
  const int ny = int(ends[1].size()) - 1, nz = int(ends[2].size()) - 1;
  return slab[0] * ny * nz + slab[1] * nz + slab[2] + 1;
}

}  // namespace

void runSimplePartition(const PluginValues& v, PluginHost& host) {
  const std::array<int, 3> slices = {v.integer("NumSlicesX"), v.integer("NumSlicesY"),
                                     v.integer("NumSlicesZ")};
  const bool topology = v.number("CreateTopology") != 0;
  if (host.mesh().numElements() == 0) {
    host.error("Plugin(SimplePartition) requires a mesh");
    return;
  }
  if (slices[0] < 1 || slices[1] < 1 || slices[2] < 1) {
    host.error("Number of slices should be strictly positive");
    return;
  }
  host.unpartitionMesh();
  const mesh::Mesh& m = host.mesh();
  mesh::BBox box;
  for (const mesh::MeshEntity& e : m.entities())
    for (size_t k = 0; k < e.numNodes(); k++) box.add(&e.xyz[3 * k]);
  const char* mappings[] = {"MappingX", "MappingY", "MappingZ"};
  std::array<std::vector<double>, 3> ends;
  for (size_t a = 0; a < 3; a++)
    ends[a] = slabEnds(slices[a], v.string(mappings[a]), box.min[a], box.max[a], host);

  const mesh::NodeIndex nodes(m);
  std::vector<std::pair<mesh::Tag, int>> parts;
  bool all = true;
  for (const mesh::MeshEntity& e : m.entities())
    for (const mesh::ElementBlock& b : e.blocks) {
      const size_t n = size_t(b.nodesPerElement());
      for (size_t i = 0; i < b.size(); i++) {
        std::array<double, 3> c{0, 0, 0};
        for (size_t k = 0; k < n; k++)
          for (size_t a = 0; a < 3; a++) c[a] += nodes.xyz(b.nodes[i * n + k])[a] / double(n);
        const int part = partOf(c, ends);
        if (part)
          parts.emplace_back(b.tags[i], part);
        else
          all = false;
      }
    }
  if (!all) {
    host.error("All elements are not partitioned");
    return;
  }
  host.partitionMesh(slices[0] * slices[1] * slices[2], parts, topology);
}

}  // namespace geovm::post
