// Plugin(ExtractEdges), as Gmsh 4.8.4's: the sharp edges of the session's triangle mesh
// as a new list-based view "ExtractEdges" of scalar lines holding 1. The triangles of
// every surface (surfaces by tag, triangles in their order) are joined by their edges
// (an edge keyed by its two node tags keeps the first triangle and the last other one,
// and the orientation it had in the first); an edge between two triangles is kept when
// the angle between their normals exceeds `Angle` degrees, the edges of one triangle
// are added when IncludeBoundary is set. Shared edges come sorted by decreasing angle
// (the same unstable sort on the same sequence as Gmsh's, so ties keep Gmsh's order),
// then the boundary edges in the order of their node tags.
#include <algorithm>
#include <cmath>
#include <map>

#include "mesh/element_types.h"
#include "post/plugins/numerical.h"

namespace geovm::post {

namespace {

struct Triangle {
  const double* p[3];
};

struct EdgeAngle {
  const double *v1, *v2;
  double angle;
  bool operator<(const EdgeAngle& o) const { return o.angle < angle; }
};

// The unit normal (0 when degenerate) of a triangle, formed as Gmsh forms it.
void unitNormal(const Triangle& t, double c[3]) {
  double a[3], b[3];
  for (int k = 0; k < 3; ++k) a[k] = t.p[0][k] - t.p[1][k], b[k] = t.p[0][k] - t.p[2][k];
  c[2] = a[0] * b[1] - a[1] * b[0];
  c[1] = -a[0] * b[2] + a[2] * b[0];
  c[0] = a[1] * b[2] - a[2] * b[1];
  double mod = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  if (mod != 0.0)
    for (int k = 0; k < 3; ++k) c[k] *= 1. / mod;
}

// The angle between the normals of two triangles.
double dihedral(const Triangle& t1, const Triangle& t2) {
  double c1[3], c2[3], c3[3];
  unitNormal(t1, c1);
  unitNormal(t2, c2);
  c3[2] = c1[0] * c2[1] - c1[1] * c2[0];
  c3[1] = -c1[0] * c2[2] + c1[2] * c2[0];
  c3[0] = c1[1] * c2[2] - c1[2] * c2[1];
  double cosa = c1[0] * c2[0] + c1[1] * c2[1] + c1[2] * c2[2];
  return std::atan2(std::sqrt(c3[0] * c3[0] + c3[1] * c3[1] + c3[2] * c3[2]), cosa);
}

struct Adjacent {
  const double *v1, *v2;  // as in the first triangle
  int t1 = -1, t2 = -1;
};

void addEdge(const EdgeAngle& e, ListData& out) {
  double coords[6] = {e.v1[0], e.v1[1], e.v1[2], e.v2[0], e.v2[1], e.v2[2]}, ones[2] = {1, 1};
  out.addElement(3 * kLine, false, coords, ones);
}

}  // namespace

void runExtractEdges(const PluginValues& v, PluginHost& host) {
  const mesh::Mesh& m = host.mesh();
  std::vector<const mesh::MeshEntity*> surfaces;
  for (const mesh::MeshEntity& e : m.entities())
    if (e.dim == 2) surfaces.push_back(&e);
  std::sort(surfaces.begin(), surfaces.end(), [](auto* a, auto* b) { return a->tag < b->tag; });
  mesh::NodeIndex nodes(m);
  std::vector<Triangle> tris;
  std::map<std::pair<mesh::Tag, mesh::Tag>, Adjacent> adj;
  for (const mesh::MeshEntity* s : surfaces)
    for (const mesh::ElementBlock& b : s->blocks) {
      const mesh::ElementType& t = mesh::elementType(b.type);
      if (t.family != mesh::Family::Triangle) continue;
      for (size_t k = 0; k < b.size(); ++k) {
        const mesh::Tag* n = &b.nodes[k * size_t(t.numNodes)];
        int ti = int(tris.size());
        tris.push_back({{nodes.xyz(n[0]), nodes.xyz(n[1]), nodes.xyz(n[2])}});
        for (int j = 0; j < 3; ++j) {
          mesh::Tag a = n[j], c = n[(j + 1) % 3];
          auto [it, added] = adj.try_emplace({std::min(a, c), std::max(a, c)});
          if (added)
            it->second = {nodes.xyz(a), nodes.xyz(c), ti, -1};
          else
            it->second.t2 = ti;
        }
      }
    }
  if (tris.empty()) return host.error("No triangles in mesh to extract edges from");
  std::vector<EdgeAngle> shared, boundary;
  for (const auto& [key, a] : adj) {
    if (a.t2 >= 0)
      shared.push_back({a.v1, a.v2, dihedral(tris[size_t(a.t1)], tris[size_t(a.t2)])});
    else
      boundary.push_back({a.v1, a.v2, 0});
  }
  std::sort(shared.begin(), shared.end());
  auto out = std::make_shared<ListData>();
  double threshold = v.number("Angle") / 180. * M_PI;
  for (const EdgeAngle& e : shared) {
    if (e.angle <= threshold) break;
    addEdge(e, *out);
  }
  if (v.number("IncludeBoundary") != 0)
    for (const EdgeAngle& e : boundary) addEdge(e, *out);
  addNamedView(host, out, "ExtractEdges");
}

}  // namespace geovm::post
