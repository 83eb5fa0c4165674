// Node location by position, layer heights and surface element orientation for the
// structured meshers (see extrude_common.h).
#include "mesh/structured/extrude_common.h"

#include <fmt/format.h>

#include <cmath>
#include <unordered_map>

#include "common/source_loc.h"
#include "mesh/boundary_layer/boundary_layer_extrude.h"

namespace geovm::mesh {

PointLocator::PointLocator(double tolerance)
    : tol_(tolerance > 0 ? tolerance : 1e-12), grid_(1000 * tol_) {}

void PointLocator::insert(Tag t, const geo::Vec3& x) {
  const double p[3] = {x.x(), x.y(), x.z()};
  grid_.insert(t, p);
}

void PointLocator::insertEntity(const MeshEntity& e) {
  grid_.reserve(e.nodeTags.size());
  for (size_t i = 0; i < e.nodeTags.size(); ++i) grid_.insert(e.nodeTags[i], &e.xyz[3 * i]);
}

Tag PointLocator::find(const geo::Vec3& x) const {
  const double p[3] = {x.x(), x.y(), x.z()};
  return Tag(grid_.nearest(p, tol_, 0));
}

double layerFraction(const geo::ExtrudeLayers& l, int j, int k) {
  auto h = [&](int i) {
    return i < int(l.heights.size()) ? l.heights[i] : double(i + 1) / l.numElements.size();
  };
  const double n = std::max(1, l.numElements[j]);
  const double h0 = j == 0 ? 0. : h(j - 1);
  return h0 + (h(j) - h0) * k / n;
}

std::vector<double> layerFractions(const geo::ExtrudeLayers& l) {
  std::vector<double> f{0.};
  for (size_t j = 0; j < l.numElements.size(); ++j)
    for (int k = 1; k <= l.numElements[j]; ++k) f.push_back(layerFraction(l, int(j), k));
  return f;
}

LayerPlacement::LayerPlacement(const geo::ExtrusionInfo& x, const BoundaryLayerNormals* normals,
                               const char* what, int tag)
    : x_(x), normals_(normals), f_(layerFractions(x.layers)) {
  const bool layer = x.transform.kind == geo::ExtrudeKind::BoundaryLayer;
  if (layer && !normals)
    throw ScriptError(
        fmt::format("Boundary layer {} {} has no normal field to be extruded along", what, tag));
  if (!layer) normals_ = nullptr;
  lastLayer_ = f_.size() - (x.layers.numElements.empty() ? 0 : x.layers.numElements.back());
}

geo::Vec3 LayerPlacement::at(const geo::Vec3& p, size_t i) const {
  if (!normals_) return x_.transform.apply(p, f_[i]);
  const int index = x_.layers.boundaryLayerIndex;
  double t = f_[i];
  // ScaleLastLayer: the last layer's own height scales (Gmsh's ExtrudeParams::Extrude).
  if (i >= lastLayer_ && normals_->scaled(index)) {
    const double base = f_[lastLayer_ - 1];
    t = (t - base) * normals_->scale(index, p) + base;
  }
  return p + t * normals_->normal(index, p);
}

void checkLayerOptions(const geo::ExtrusionInfo& x, const char* what, int tag) {
  const geo::ExtrudeLayers& l = x.layers;
  if (l.numElements.empty())
    throw ScriptError(fmt::format("Extruded {} {} has no layers", what, tag));
  if (l.scaleLast && x.transform.kind != geo::ExtrudeKind::BoundaryLayer)
    throw ScriptError(fmt::format(
        "ScaleLastLayer is not implemented yet outside boundary layers ({} {})", what, tag));
  if (l.quadToTri)
    throw ScriptError(fmt::format("QuadTri extrusion is not implemented yet ({} {})", what, tag));
}

void reverseSurfaceElements(MeshEntity& e) {
  for (ElementBlock& b : e.blocks) {
    if (b.type == 2)
      for (size_t k = 0; k < b.size(); ++k) std::swap(b.nodes[3 * k + 1], b.nodes[3 * k + 2]);
    else if (b.type == 3)
      for (size_t k = 0; k < b.size(); ++k) std::swap(b.nodes[4 * k + 1], b.nodes[4 * k + 3]);
  }
}

namespace {
// Normal of a triangle or a quadrangle (cross product of its diagonals).
geo::Vec3 elementNormal(const CoordsOf& coords, const Tag* v, int n) {
  geo::Vec3 p0 = coords(v[0]), p1 = coords(v[1]), p2 = coords(v[2]);
  if (n == 3) return (p1 - p0).cross(p2 - p0);
  return (p2 - p0).cross(coords(v[3]) - p1);
}
}  // namespace

void orientSurfaceElements(MeshEntity& e, const CoordsOf& coords, const NormalAt& normal) {
  std::unordered_map<Tag, size_t> own;
  for (size_t i = 0; i < e.nodeTags.size(); ++i) own.emplace(e.nodeTags[i], i);
  for (const ElementBlock& b : e.blocks) {
    if (b.type != 2 && b.type != 3) continue;
    const int n = b.type == 2 ? 3 : 4;
    for (size_t k = 0; k < b.size(); ++k) {
      const Tag* v = &b.nodes[n * k];
      for (int j = 0; j < n; ++j) {
        auto it = own.find(v[j]);
        if (it == own.end()) continue;
        const size_t i = it->second;
        geo::Vec3 x(e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]);
        const double* uv = e.hasParams ? &e.params[2 * i] : nullptr;
        if (elementNormal(coords, v, n).dot(normal(x, uv)) < 0) reverseSurfaceElements(e);
        return;
      }
    }
  }
  for (const ElementBlock& b : e.blocks) {
    if ((b.type != 2 && b.type != 3) || b.size() == 0) continue;
    const int n = b.type == 2 ? 3 : 4;
    geo::Vec3 c = geo::Vec3::Zero();
    for (int j = 0; j < n; ++j) c += coords(b.nodes[j]) / n;
    if (elementNormal(coords, b.nodes.data(), n).dot(normal(c, nullptr)) < 0)
      reverseSurfaceElements(e);
    return;
  }
}

NormalAt surfaceNormal(const SurfaceMeshContext& ctx, int s,
                       const std::shared_ptr<const geo::SurfaceShape>& geom) {
  if (!geom->planar())
    return [geom](const geo::Vec3& x, const double* uv) {
      Eigen::Vector2d p = uv ? Eigen::Vector2d(uv[0], uv[1]) : geom->project(x);
      return geom->normal(p[0], p[1]);
    };
  double area2 = 0;
  const auto loops = ctx.kernel.surfaceWires(s);
  if (!loops.empty())
    for (int c : loops[0]) {
      std::vector<Tag> chain = curveChain(ctx.kernel, ctx.mesh, c);
      for (size_t i = 0; i + 1 < chain.size(); ++i) {
        const double *a = ctx.boundary.xyz(chain[i]), *b = ctx.boundary.xyz(chain[i + 1]);
        const Eigen::Vector2d pa = geom->project({a[0], a[1], a[2]}),
                              pb = geom->project({b[0], b[1], b[2]});
        area2 += pa[0] * pb[1] - pb[0] * pa[1];
      }
    }
  // A plane's tangents are its frame's axes, the same everywhere.
  const geo::Vec3 n = (area2 < 0 ? -1. : 1.) * geom->du(0, 0).cross(geom->dv(0, 0));
  return [n](const geo::Vec3&, const double*) { return n; };
}

void orientSurfaceMesh(const SurfaceMeshContext& ctx, int s,
                       const std::shared_ptr<const geo::SurfaceShape>& geom, MeshEntity& e,
                       const CoordsOf& coords) {
  orientSurfaceElements(e, coords, surfaceNormal(ctx, s, geom));
  if (ctx.attrs.surface(s).reverseMesh) reverseSurfaceElements(e);
}

}  // namespace geovm::mesh
