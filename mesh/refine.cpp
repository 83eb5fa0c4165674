// Mesh refinement (`RefineMesh;`, Mesh.SubdivisionAlgorithm 1) and the pieces it shares
// with the element order (high_order.cpp) and the full-quad recombination: nodes made on
// curve edges and inside surfaces, snapped to the geometry; see high_order.h. Also the
// barycentric refinement of -barycentric_refine.
#include "mesh/high_order.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/source_loc.h"
#include "common/stopwatch.h"
#include "mesh/element_types.h"
#include "mesh/mesh_ops.h"

namespace geovm::mesh {
namespace {

constexpr int kLine = 1, kTriangle = 2, kQuadrangle = 3;

// Boundary-layer entities have no geometry of their own (they sit on their source): as
// Gmsh, their new nodes stay straight.
bool hasShape(const geo::Kernel* k, const MeshEntity& e) {
  return k && !e.discrete && k->hasEntity(e.dim, e.tag) && !k->boundaryLayerEntity(e.dim, e.tag);
}

}  // namespace

Eigen::Vector2d projectNear(const geo::SurfaceShape& g, geo::SurfaceForm form, const geo::Vec3& p,
                            const Eigen::Vector2d& uv0) {
  if (form == geo::SurfaceForm::Plane || form == geo::SurfaceForm::OnSphere) return g.project(p);
  const geo::ParamRange ru = g.rangeU(), rv = g.rangeV();
  double u = uv0.x(), v = uv0.y();
  for (int it = 0; it < 20; ++it) {
    const geo::Vec3 r = p - g.point(u, v), a = g.du(u, v), b = g.dv(u, v);
    Eigen::Matrix2d m;
    m << a.dot(a), a.dot(b), a.dot(b), b.dot(b);
    if (std::abs(m.determinant()) < 1e-300) break;
    const Eigen::Vector2d step = m.inverse() * Eigen::Vector2d(a.dot(r), b.dot(r));
    const double nu = std::clamp(u + step[0], ru.min, ru.max),
                 nv = std::clamp(v + step[1], rv.min, rv.max);
    const bool done = std::abs(nu - u) + std::abs(nv - v) < 1e-14;
    u = nu, v = nv;
    if (done) break;
  }
  return {u, v};
}

// Snapshot of every node's position, by tag.
NodePos nodePositions(const Mesh& mesh) {
  auto table = std::make_shared<std::vector<double>>(3 * (mesh.maxNodeTag() + 1), 0.0);
  for (const MeshEntity& e : mesh.entities())
    for (size_t i = 0; i < e.numNodes(); ++i)
      std::copy(&e.xyz[3 * i], &e.xyz[3 * i] + 3, table->begin() + long(3 * e.nodeTags[i]));
  return [table](Tag t) {
    const double* p = table->data() + 3 * t;
    return geo::Vec3(p[0], p[1], p[2]);
  };
}

SurfaceNodeMaker surfaceNodeMaker(const geo::Kernel* k, MeshEntity& e, bool linear, NodePos pos,
                                  Tag& nextNode) {
  std::shared_ptr<const geo::SurfaceShape> g;
  geo::SurfaceForm form = geo::SurfaceForm::Other;
  if (!linear && hasShape(k, e)) g = k->surfaceShape(e.tag), form = k->surfaceForm(e.tag);
  // Parameters of the surface's own nodes: the start of the projections.
  auto uvOf = std::make_shared<std::unordered_map<Tag, Eigen::Vector2d>>();
  if (g && e.hasParams)
    for (size_t i = 0; i < e.nodeTags.size() && 2 * i + 1 < e.params.size(); ++i)
      (*uvOf)[e.nodeTags[i]] = {e.params[2 * i], e.params[2 * i + 1]};
  return [&e, g, form, uvOf, pos = std::move(pos), &nextNode](std::span<const Tag> nodes) {
    geo::Vec3 p = geo::Vec3::Zero();
    for (Tag t : nodes) p += pos(t);
    p /= double(nodes.size());
    double uv[2] = {0, 0};
    if (g) {
      const Tag* known = nullptr;
      for (const Tag& t : nodes)
        if (uvOf->count(t)) known = &t;
      Eigen::Vector2d q = known ? projectNear(*g, form, p, uvOf->at(*known)) : g->project(p);
      uv[0] = q.x(), uv[1] = q.y();
      p = g->point(uv[0], uv[1]);
    }
    e.addNode(nextNode, p.x(), p.y(), p.z(), uv);
    return nextNode++;
  };
}

std::vector<Tag> curveEdgeNodes(const geo::Kernel* k, const geo::MeshAttributes* attrs,
                                MeshEntity& e, bool linear, const NodePos& pos, EdgeNodes& mids,
                                Tag& nextNode) {
  std::vector<Tag> out;
  const ElementBlock* lines = nullptr;
  for (const ElementBlock& b : e.blocks)
    if (b.type == kLine) lines = &b;
  if (!lines) return out;
  const ElementBlock L = *lines;  // addNode below does not touch blocks, but stay safe
  std::unordered_map<Tag, double> param;
  if (e.hasParams)
    for (size_t i = 0; i < e.nodeTags.size() && i < e.params.size(); ++i)
      param[e.nodeTags[i]] = e.params[i];
  std::unique_ptr<geo::CurveShape> g;
  geo::ParamRange range;
  bool reversed = false;
  if (!linear && hasShape(k, e)) {
    g = k->curveShape(e.tag), range = g->range();
    reversed = attrs && attrs->curve(e.tag).reverseMesh;
  }
  const size_t n = L.size();
  auto paramOf = [&](Tag t, size_t i, int end) {
    auto it = param.find(t);
    if (it != param.end()) return it->second;
    if (i == 0 && end == 0) return reversed ? range.max : range.min;
    if (i + 1 == n && end == 1) return reversed ? range.min : range.max;
    return g->project(pos(t));
  };
  for (size_t i = 0; i < n; ++i) {
    const Tag a = L.nodes[2 * i], b = L.nodes[2 * i + 1];
    geo::Vec3 p = 0.5 * (pos(a) + pos(b));
    double t = 0;
    if (!g && param.count(a) && param.count(b)) t = 0.5 * (param[a] + param[b]);
    if (g) {
      t = 0.5 * (paramOf(a, i, 0) + paramOf(b, i, 1));
      p = g->point(t);
    }
    e.addNode(nextNode, p.x(), p.y(), p.z(), &t);
    mids.add(a, b, nextNode);
    out.push_back(nextNode++);
  }
  return out;
}

void splitSurfaceElements(MeshEntity& e, EdgeNodes& mids, bool toQuads,
                          const SurfaceNodeMaker& make, Tag& nextElement) {
  auto mid = [&](Tag a, Tag b) {
    Tag m = mids.find(a, b);
    if (!m) {
      const Tag ab[2] = {a, b};
      m = make(ab);
      mids.add(a, b, m);
    }
    return m;
  };
  ElementBlock tris{kTriangle, {}, {}}, quads{kQuadrangle, {}, {}};
  auto quad = [&](Tag a, Tag b, Tag c, Tag d) {
    quads.nodes.insert(quads.nodes.end(), {a, b, c, d});
  };
  for (const ElementBlock& b : e.blocks) {
    if (b.type != kTriangle && b.type != kQuadrangle) {
      if (elementType(b.type).dim == 2)
        throw ScriptError(
            fmt::format("Surface {}: refining {} elements is not implemented (first order "
                        "triangles and quadrangles only)",
                        e.tag, elementType(b.type).name));
      continue;
    }
    const size_t m = b.type == kTriangle ? 3 : 4;
    for (size_t i = 0; i < b.size(); ++i) {
      const Tag* v = &b.nodes[m * i];
      Tag em[4];
      for (size_t k = 0; k < m; ++k) em[k] = mid(v[k], v[(k + 1) % m]);
      if (m == 3 && !toQuads) {
        tris.nodes.insert(tris.nodes.end(), {v[0], em[0], em[2], v[1], em[1], em[0], v[2], em[2],
                                             em[1], em[0], em[1], em[2]});
        continue;
      }
      const Tag c = make(std::span<const Tag>(v, m));
      for (size_t k = 0; k < m; ++k) quad(v[k], em[k], c, em[(k + m - 1) % m]);
    }
  }
  std::erase_if(e.blocks,
                [](const ElementBlock& b) { return b.type == kTriangle || b.type == kQuadrangle; });
  for (ElementBlock* nb : {&tris, &quads}) {
    if (nb->nodes.empty()) continue;
    const size_t count = nb->nodes.size() / size_t(nb->type == kTriangle ? 3 : 4);
    for (size_t i = 0; i < count; ++i) nb->tags.push_back(nextElement++);
    e.blocks.push_back(std::move(*nb));
  }
}

void refineMesh(const geo::Kernel* k, const geo::MeshAttributes* attrs, Mesh& mesh, bool toQuads,
                bool linear, Log& log) {
  for (const MeshEntity& e : mesh.entities())
    for (const ElementBlock& b : e.blocks) {
      const ElementType& t = elementType(b.type);
      if (b.size() && (t.dim == 3 || t.order > 1))
        throw ScriptError(
            fmt::format("RefineMesh: refining {} elements is not implemented (first order "
                        "lines, triangles and quadrangles only)",
                        t.name));
    }
  const NodePos pos = nodePositions(mesh);
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  EdgeNodes mids;
  for (MeshEntity& e : mesh.entities()) {
    if (e.dim != 1) continue;
    std::vector<Tag> m = curveEdgeNodes(k, attrs, e, linear, pos, mids, nextNode);
    for (ElementBlock& b : e.blocks) {
      if (b.type != kLine) continue;
      ElementBlock nb{kLine, {}, {}};
      for (size_t i = 0; i < b.size(); ++i) {
        nb.nodes.insert(nb.nodes.end(), {b.nodes[2 * i], m[i], m[i], b.nodes[2 * i + 1]});
        nb.tags.push_back(nextElement++);
        nb.tags.push_back(nextElement++);
      }
      b = std::move(nb);
    }
  }
  for (MeshEntity& e : mesh.entities())
    if (e.dim == 2)
      splitSurfaceElements(e, mids, toQuads, surfaceNodeMaker(k, e, linear, pos, nextNode),
                           nextElement);
  renumberElements(mesh);
  log.infof("Done refining mesh: {} nodes, {} elements", mesh.numNodes(), mesh.numElements());
}

// -barycentric_refine, as Gmsh's BarycentricRefineMesh: without volumes each triangle
// becomes three around a new node at its barycentre (on the triangle's surface entity, no
// parameters), otherwise each tetrahedron becomes four and the triangles stay. Other
// elements are kept as they are; high-order triangles and tetrahedra give their corners.
void barycentricRefine(Mesh& mesh, bool hasVolumes, Log& log) {
  log.info("Barycentrically refining mesh...");
  const Stopwatch clock;
  const int dim = hasVolumes ? 3 : 2;
  const int corners = dim + 1;
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  const NodePos pos = nodePositions(mesh);
  for (MeshEntity& e : mesh.entities()) {
    if (e.dim != dim) continue;
    ElementBlock out{dim == 2 ? kTriangle : 4, {}, {}};
    const Family family = elementType(out.type).family;
    int first = -1;  // the new block takes the place of the first one split
    for (size_t bi = 0; bi < e.blocks.size(); ++bi) {
      ElementBlock& b = e.blocks[bi];
      if (elementType(b.type).family != family || !b.size()) continue;
      if (first < 0) first = int(bi);
      const size_t n = size_t(b.nodesPerElement());
      for (size_t i = 0; i < b.size(); ++i) {
        const Tag* v = &b.nodes[n * i];
        geo::Vec3 c = geo::Vec3::Zero();
        for (int k = 0; k < corners; ++k) c += pos(v[k]);
        c /= double(corners);
        const Tag mid = nextNode++;
        e.addNode(mid, c.x(), c.y(), c.z());
        // Gmsh's faces in order: (0 1 c) (1 2 c) (2 0 c), or (0 1 2 c) (1 2 3 c) ...
        for (int k = 0; k < corners; ++k) {
          for (int j = 0; j < dim; ++j) out.nodes.push_back(v[(k + j) % corners]);
          out.nodes.push_back(mid);
          out.tags.push_back(nextElement++);
        }
      }
      b.tags.clear(), b.nodes.clear();
    }
    if (first < 0) continue;
    e.blocks[size_t(first)] = std::move(out);
    std::erase_if(e.blocks, [](const ElementBlock& b) { return b.size() == 0; });
  }
  log.infof("Done barycentrically refining mesh ({})", clock.note());
}

}  // namespace geovm::mesh
