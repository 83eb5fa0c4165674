// Plugin(GaussPoints), as Gmsh 4.8.4's: a list-based view "GaussPoints" of scalar points
// at the integration points of order `Order` of the mesh's elements of dimension
// `Dimension` (all its entities, or those of physical group `PhysicalGroup` when not 0),
// each holding its element's tag; entities by tag, elements by Gmsh's family order
// within an entity. The single point of Order 0 is the reference centroid as Gmsh's
// rules store it (triangles and prisms (0.333333333333333, 0.333333333333333), the
// pyramid's Gauss-Jacobi point at w = 1/4), mapped by the first-order shape functions.
// Higher orders (Gmsh's quadrature tables) and high-order elements give a clear error.
#include <fmt/format.h>

#include <algorithm>

#include "mesh/element_types.h"
#include "post/plugins/numerical.h"
#include "post/plugins/shape_functions.h"

namespace geovm::post {

namespace {

// The order-0 integration point of a shape, in reference coordinates.
void centroid(Shape s, double uvw[3]) {
  constexpr double kThird = 0.333333333333333;  // Gmsh's tables' digits
  uvw[0] = uvw[1] = uvw[2] = 0;
  if (s == kTriangle || s == kPrism) uvw[0] = uvw[1] = kThird;
  if (s == kTetrahedron) uvw[0] = uvw[1] = uvw[2] = 0.25;
  if (s == kPyramid) uvw[2] = 0.25;
}

// Whether entity e is one of the plugin's.
bool chosen(const mesh::MeshEntity& e, int dim, int physical) {
  if (e.dim != dim) return false;
  if (!physical) return true;
  return std::any_of(e.physicals.begin(), e.physicals.end(),
                     [&](int p) { return p == physical || p == -physical; });
}

}  // namespace

void runGaussPoints(const PluginValues& v, PluginHost& host) {
  int order = int(v.number("Order")), dim = int(v.number("Dimension"));
  int physical = int(v.number("PhysicalGroup"));
  const mesh::Mesh& m = host.mesh();
  std::vector<const mesh::MeshEntity*> entities;
  for (const mesh::MeshEntity& e : m.entities())
    if (chosen(e, dim, physical)) entities.push_back(&e);
  std::sort(entities.begin(), entities.end(), [](auto* a, auto* b) { return a->tag < b->tag; });
  if (entities.empty()) return host.error("No entities");
  if (order != 0)
    return host.error(fmt::format(
        "Plugin(GaussPoints): Order {} is not implemented yet (geovm has Order 0)", order));
  mesh::NodeIndex nodes(m);
  auto out = std::make_shared<ListData>();
  for (const mesh::MeshEntity* e : entities)
    for (mesh::Family family : mesh::kGmshFamilyOrder)
      for (const mesh::ElementBlock& b : e->blocks) {
        const mesh::ElementType& t = mesh::elementType(b.type);
        if (t.family != family) continue;
        if (t.order > 1)
          return host.error(fmt::format(
              "Plugin(GaussPoints) on high-order elements ({}) is not implemented yet", t.name));
        Shape s = shapeOf(family);
        double uvw[3], N[8], dN[8][3];
        centroid(s, uvw);
        shapeFunctions(s, uvw, N, dN);
        for (size_t k = 0; k < b.size(); ++k) {
          double p[3] = {0, 0, 0};
          for (int n = 0; n < t.numNodes; ++n) {
            const double* x = nodes.xyz(b.nodes[k * size_t(t.numNodes) + size_t(n)]);
            for (int c = 0; c < 3; ++c) p[c] += N[n] * x[c];
          }
          double tag = double(b.tags[k]);
          out->addElement(3 * kPoint, false, p, {&tag, 1});
        }
      }
  addNamedView(host, out, "GaussPoints");
}

}  // namespace geovm::post
