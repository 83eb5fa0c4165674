// Meshes of surfaces made by `Extrude … { …; Layers{…}; [Recombine;] }` (see
// surface_parts.h), Gmsh's rules:
// - a lateral surface sweeps its source curve's mesh: each interior node of the curve
//   gives one node per layer boundary (node by node, bottom to top; the top and the
//   lateral curves already carry theirs), then each line of the curve, layer by layer,
//   gives a quadrangle (Recombine) or two triangles, found by position; cells that
//   collapse (a node on the rotation axis) give one triangle;
// - a top ("Copied") surface copies its source surface's mesh moved by the whole
//   extrusion: new nodes for the source's own nodes, the same triangles and quadrangles;
// - the elements are then oriented along the surface's normal (orientSurfaceElements),
//   except on boundary layers;
// - where a node goes at each layer boundary is LayerPlacement's (the extrusion's
//   transform, or the normals of a boundary layer: boundary_layer_extrude.h).
#include <fmt/format.h>

#include <cmath>
#include <unordered_map>

#include "common/source_loc.h"
#include "mesh/structured/extrude_common.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {
namespace {

constexpr int kLine = 1, kTriangle = 2, kQuadrangle = 3;

geo::Vec3 coordsOf(const MeshEntity& e, size_t i) {
  return {e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]};
}

// Node tags to coordinates: the boundary's nodes, then the surface's own.
class Coords {
 public:
  Coords(const NodeIndex& boundary, const MeshEntity& e) : boundary_(boundary) {
    for (size_t i = 0; i < e.nodeTags.size(); ++i) own_.emplace(e.nodeTags[i], coordsOf(e, i));
  }
  geo::Vec3 operator()(Tag t) const {
    if (boundary_.has(t)) {
      const double* x = boundary_.xyz(t);
      return {x[0], x[1], x[2]};
    }
    return own_.at(t);
  }

 private:
  const NodeIndex& boundary_;
  std::unordered_map<Tag, geo::Vec3> own_;
};

// The locator of the nodes on the surface's boundary curves and their end points.
PointLocator boundaryLocator(const SurfaceMeshContext& ctx, int s, double tol) {
  PointLocator pos(tol);
  for (int c : surfaceCurves(ctx.kernel, s)) {
    const auto [beg, end] = ctx.kernel.curveEndPoints(std::abs(c));
    for (int d : {1, 0})
      for (int t : d == 1 ? std::vector<int>{std::abs(c)} : std::vector<int>{beg, end})
        if (const MeshEntity* e = ctx.mesh.find(d, t)) pos.insertEntity(*e);
  }
  return pos;
}

class Finder {
 public:
  Finder(const PointLocator& pos, int surface) : pos_(pos), surface_(surface) {}
  Tag operator()(const geo::Vec3& x) const {
    Tag t = pos_.find(x);
    if (!t)
      throw ScriptError(
          fmt::format("Could not find extruded node ({:.16g}, {:.16g}, {:.16g}) in surface {}",
                      x.x(), x.y(), x.z(), surface_));
    return t;
  }

 private:
  const PointLocator& pos_;
  int surface_;
};

// Gmsh's cell of an extruded line: v = {a, b at layer k; a, b at layer k+1}.
void addCell(SurfaceMeshContext& ctx, MeshEntity& e, const Tag v[4], bool recombine, int surface) {
  auto tri = [&](Tag a, Tag b, Tag c) {
    ElementBlock& t = e.block(kTriangle);
    t.tags.push_back(ctx.nextElement++);
    t.nodes.insert(t.nodes.end(), {a, b, c});
  };
  if (v[0] == v[1] || v[1] == v[3]) {
    tri(v[0], v[3], v[2]);
  } else if (v[0] == v[2] || v[2] == v[3]) {
    tri(v[0], v[1], v[3]);
  } else if (v[0] == v[3] || v[1] == v[2]) {
    throw ScriptError(fmt::format("Incoherent extruded quadrangle in surface {}", surface));
  } else if (recombine) {
    ElementBlock& q = e.block(kQuadrangle);
    q.tags.push_back(ctx.nextElement++);
    q.nodes.insert(q.nodes.end(), {v[0], v[1], v[3], v[2]});
  } else {
    tri(v[0], v[1], v[3]);
    tri(v[0], v[3], v[2]);
  }
}

// A lateral surface swept from curve `source`.
void sweepCurve(SurfaceMeshContext& ctx, int s, const geo::ExtrusionInfo& x, MeshEntity& e,
                PointLocator& pos, const LayerPlacement& at) {
  const MeshEntity* from = ctx.mesh.find(1, std::abs(x.source));
  if (!from) throw ScriptError(fmt::format("Unknown source curve {} for extrusion", x.source));
  for (size_t i = 0; i < from->nodeTags.size(); ++i) {
    const geo::Vec3 p = coordsOf(*from, i);
    for (size_t l = 1; l + 1 < at.size(); ++l) {
      const geo::Vec3 q = at.at(p, l);
      e.addNode(ctx.nextNode, q.x(), q.y(), q.z());
      pos.insert(ctx.nextNode++, q);
    }
  }
  const Finder find(pos, s);
  const Coords coords(ctx.boundary, *from);
  for (const ElementBlock& b : from->blocks) {
    if (b.type != kLine) continue;
    for (size_t i = 0; i < b.size(); ++i) {
      const geo::Vec3 a = coords(b.nodes[2 * i]), c = coords(b.nodes[2 * i + 1]);
      for (size_t l = 0; l + 1 < at.size(); ++l) {
        const Tag v[4] = {find(at.at(a, l)), find(at.at(c, l)), find(at.at(a, l + 1)),
                          find(at.at(c, l + 1))};
        addCell(ctx, e, v, x.layers.recombine, s);
      }
    }
  }
}

// A top surface copying surface `source`'s mesh.
void copySurface(SurfaceMeshContext& ctx, int s, const geo::ExtrusionInfo& x, MeshEntity& e,
                 PointLocator& pos, const LayerPlacement& at) {
  const MeshEntity* from = ctx.mesh.find(2, std::abs(x.source));
  if (!from) throw ScriptError(fmt::format("Unknown source surface {} for extrusion", x.source));
  for (size_t i = 0; i < from->nodeTags.size(); ++i) {
    const geo::Vec3 q = at.top(coordsOf(*from, i));
    e.addNode(ctx.nextNode, q.x(), q.y(), q.z());
    pos.insert(ctx.nextNode++, q);
  }
  const Finder find(pos, s);
  const Coords coords(ctx.boundary, *from);
  for (int type : {kTriangle, kQuadrangle})
    for (const ElementBlock& b : from->blocks) {
      if (b.type != type) continue;
      const int n = type == kTriangle ? 3 : 4;
      ElementBlock& out = e.block(type);
      for (size_t i = 0; i < b.size(); ++i) {
        out.tags.push_back(ctx.nextElement++);
        for (int j = 0; j < n; ++j) out.nodes.push_back(find(at.top(coords(b.nodes[n * i + j]))));
      }
    }
}

}  // namespace

bool extrudedSurfaceReady(const geo::Kernel& k, int s, const std::set<int>& meshed) {
  const geo::ExtrusionInfo* x = k.extrusion(2, s);
  if (!x || x->mode != geo::ExtrusionInfo::Copied) return true;
  return meshed.count(std::abs(x->source)) > 0;
}

size_t meshExtrudedSurface(SurfaceMeshContext& ctx, int s) {
  const geo::ExtrusionInfo& x = *ctx.kernel.extrusion(2, s);
  checkLayerOptions(x, "surface", s);
  const LayerPlacement at(x, ctx.normals, "surface", s);
  const geo::BoundingBox box = ctx.kernel.modelBox();
  const double size = box.empty() ? 1. : (box.max - box.min).norm();
  PointLocator pos = boundaryLocator(ctx, s, kNodeTolerance * (size > 0 ? size : 1.));
  MeshEntity& e = ctx.mesh.entity(2, s);
  if (x.mode == geo::ExtrusionInfo::Extruded)
    sweepCurve(ctx, s, x, e, pos, at);
  else
    copySurface(ctx, s, x, e, pos, at);
  // As Gmsh, a boundary-layer surface keeps the orientation of its extrusion (its
  // geometry sits on its source until meshed: it has no normal of its own).
  if (ctx.kernel.boundaryLayerEntity(2, s)) return e.numElements();
  const std::shared_ptr<const geo::SurfaceShape> geom = ctx.kernel.surfaceShape(s);
  const Coords coords(ctx.boundary, e);
  orientSurfaceMesh(ctx, s, geom, e, [&](Tag t) { return coords(t); });
  return e.numElements();
}

}  // namespace geovm::mesh
