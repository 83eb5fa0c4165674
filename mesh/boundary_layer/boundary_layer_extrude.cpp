// Boundary-layer extrusions (see boundary_layer_extrude.h): the normal field of the
// sources, the placement of the boundary-layer points and the meshes of the
// boundary-layer curves, and the order in which the 2D driver meshes the surfaces.
#include "mesh/boundary_layer/boundary_layer_extrude.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <span>
#include <tuple>

#include "common/source_loc.h"
#include "mesh/mesher1d.h"
#include "mesh/structured/volume_extrude.h"

namespace geovm::mesh {

// ---- the normal field -------------------------------------------------------------

BoundaryLayerNormals::BoundaryLayerNormals(double tolerance) {
  for (int i = 0; i < kIndices; ++i) fields_.emplace_back(tolerance);
}

int BoundaryLayerNormals::check(int index) {
  if (!valid(index))
    throw ScriptError(
        fmt::format("Boundary layer index should be 0 or 1 (Using Index[{}])", index));
  return index;
}

size_t BoundaryLayerNormals::slot(Field& f, const geo::Vec3& x) {
  if (Tag t = f.pos.find(x)) return size_t(t - 1);
  f.x.push_back(x);
  f.n.push_back(geo::Vec3::Zero());
  f.count.push_back(0);
  f.s.push_back(1.);
  f.scaleCount.push_back(0);
  f.pos.insert(Tag(f.n.size()), x);
  return f.n.size() - 1;
}

// Gmsh's running means (smooth_data): the mean of the contributions, and for scales
// the values within 1e-12 of 1 taken as 1.
void BoundaryLayerNormals::add(int index, const geo::Vec3& x, const geo::Vec3& n) {
  Field& f = fields_[check(index)];
  const size_t i = slot(f, x);
  const double c = f.count[i];
  f.n[i] = c / (c + 1) * f.n[i] + n / (c + 1);
  f.count[i]++;
}

void BoundaryLayerNormals::addScale(int index, const geo::Vec3& x, double s) {
  constexpr double eps = 1e-12;
  Field& f = fields_[check(index)];
  const size_t i = slot(f, x);
  if (std::abs(1. - s) <= eps) s = 1.;
  const double c = f.scaleCount[i];
  if (s != 1. || f.s[i] != 1.) f.s[i] = c / (c + 1) * f.s[i] + s / (c + 1);
  if (std::abs(1. - f.s[i]) <= eps) f.s[i] = 1.;
  f.scaleCount[i]++;
}

void BoundaryLayerNormals::normalize() {
  for (Field& f : fields_)
    for (geo::Vec3& n : f.n)
      if (const double l = n.norm(); l > 0) n /= l;
}

void BoundaryLayerNormals::scaleBy(
    const std::vector<std::function<bool(const geo::Vec3&, double&)>>& f) {
  for (Field& field : fields_)
    for (size_t i = 0; i < field.n.size(); ++i)
      for (const auto& g : f)
        if (double d = 1; g(field.x[i], d)) {
          field.n[i] *= d;
          break;
        }
}

void BoundaryLayerNormals::snapToAxes() {
  for (Field& f : fields_)
    for (geo::Vec3& n : f.n)
      for (int k = 0; k < 3; ++k) n[k] = n[k] < -0.1 ? -1. : n[k] > 0.1 ? 1. : 0.;
}

geo::Vec3 BoundaryLayerNormals::normal(int index, const geo::Vec3& x) const {
  if (!valid(index)) return geo::Vec3::Zero();
  const Field& f = fields_[index];
  const Tag t = f.pos.find(x);
  return t ? f.n[t - 1] : geo::Vec3::Zero();
}

double BoundaryLayerNormals::scale(int index, const geo::Vec3& x) const {
  if (!valid(index)) return 1.;
  const Field& f = fields_[index];
  const Tag t = f.pos.find(x);
  return t ? f.s[t - 1] : 1.;
}

// ---- the sources --------------------------------------------------------------------

namespace {

bool layered(const geo::ExtrusionInfo* x) { return x && x->layers.enabled; }

// One use of a source entity by a boundary layer (Gmsh's (invert, index, view) set).
struct SourceUse {
  bool invert = false;
  int index = 0;
  int view = -1;
  friend bool operator<(const SourceUse& a, const SourceUse& b) {
    return std::tie(a.invert, a.index, a.view) < std::tie(b.invert, b.index, b.view);
  }
};

struct Sources {
  std::map<int, std::set<SourceUse>> uses;  // source tag -> uses
  std::map<int, bool> skipScale;            // source tag -> its elements scale by 1
  std::set<int> scaledIndices;              // indices with ScaleLastLayer
  bool box = false;                         // some use has View[-3]
  bool byField = false;                     // some use has View[-5]
};

// The sources of dimension dim: those of the boundary-layer tops (copied entities).
Sources collectSources(const geo::Kernel& k, int dim) {
  const char* what = dim == 2 ? "surface" : "curve";
  Sources out;
  for (int tag : k.entityTags(dim)) {
    const geo::ExtrusionInfo* x = k.extrusion(dim, tag);
    if (!k.boundaryLayerEntity(dim, tag) || !layered(x) || x->mode != geo::ExtrusionInfo::Copied)
      continue;
    const geo::ExtrudeLayers& l = x->layers;
    if (l.viewIndex < -1 && l.viewIndex != -3 && l.viewIndex != -5)
      throw ScriptError(
          fmt::format("Boundary layer {} {}: unknown View[{}]", what, tag, l.viewIndex));
    out.box |= l.viewIndex == -3;
    out.byField |= l.viewIndex == -5;
    const int src = std::abs(x->source);
    out.uses[src].insert({x->source < 0, l.boundaryLayerIndex, l.viewIndex});
    out.skipScale[src] = !l.scaleLast;
    if (l.scaleLast) out.scaledIndices.insert(l.boundaryLayerIndex);
  }
  return out;
}

geo::Vec3 nodeAt(const NodeIndex& nodes, Tag t) {
  const double* p = nodes.xyz(t);
  return {p[0], p[1], p[2]};
}

// Gmsh's mean edge length of an element: its n edges around (2 for a line).
double meanEdgeLength(const std::vector<geo::Vec3>& v) {
  double sum = 0;
  for (size_t i = 0; i + 1 < v.size(); ++i) sum += (v[i + 1] - v[i]).norm();
  sum += (v.back() - v.front()).norm();
  return sum / double(v.size());
}

// Calls f(type, nodes, corners) for each line (type 1), then each triangle (2), then
// each quadrangle (3) of entity e: `nodes` its node tags, `corners` their positions.
template <class F>
void forEachSourceElement(const MeshEntity& e, const NodeIndex& nodes, F&& f) {
  for (int type : {1, 2, 3})
    for (const ElementBlock& b : e.blocks) {
      if (b.type != type) continue;
      const int n = type == 1 ? 2 : type == 2 ? 3 : 4;
      std::vector<geo::Vec3> v(n);
      for (size_t k = 0; k < b.size(); ++k) {
        for (int j = 0; j < n; ++j) v[j] = nodeAt(nodes, b.nodes[n * k + j]);
        f(type, std::span<const Tag>(&b.nodes[n * k], size_t(n)), v);
      }
    }
}

// Adds the normals (and scales) of entity e's lines, triangles and quadrangles.
void addEntityNormals(BoundaryLayerNormals& out, const MeshEntity& e, const NodeIndex& nodes,
                      const SourceUse& use, bool skipScale) {
  forEachSourceElement(
      e, nodes, [&](int type, std::span<const Tag>, const std::vector<geo::Vec3>& v) {
        geo::Vec3 normal = type == 1
                               ? geo::Vec3((v[1] - v[0]).normalized().cross(geo::Vec3::UnitZ()))
                               : geo::Vec3((v[1] - v[0]).cross(v[2] - v[0]));
        if (type != 1 && normal.norm() > 0) normal.normalize();
        if (use.invert) normal = -normal;
        const double scale = skipScale ? 1. : meanEdgeLength(v);
        for (size_t j = 0; j < v.size(); ++j) {
          out.add(use.index, v[j], normal);
          if (out.scaled(use.index) && scale != 0.) out.addScale(use.index, v[j], scale);
        }
      });
}

// Adds the directions a vector view gives at the nodes of entity e's lines, triangles
// and quadrangles (each node once per element kind, as Gmsh), and the last layer's
// scales as for the normals.
void addViewDirections(BoundaryLayerNormals& out, const MeshEntity& e, const NodeIndex& nodes,
                       const SourceUse& use, bool skipScale, const ViewSampler& view) {
  std::set<Tag> seen;
  int seenType = 0;
  forEachSourceElement(e, nodes,
                       [&](int type, std::span<const Tag> tags, const std::vector<geo::Vec3>& v) {
                         if (type != seenType) seen.clear(), seenType = type;
                         const double scale = skipScale ? 1. : meanEdgeLength(v);
                         for (size_t j = 0; j < v.size(); ++j) {
                           if (out.scaled(use.index) && scale != 0.)
                             out.addScale(use.index, v[j], scale);
                           if (!seen.insert(tags[j]).second) continue;
                           double d[3] = {0, 0, 0};
                           view.vector(v[j].x(), v[j].y(), v[j].z(), d);
                           out.add(use.index, v[j], geo::Vec3(d[0], d[1], d[2]));
                         }
                       });
}

}  // namespace

bool hasBoundaryLayers(const geo::Kernel& k) {
  for (int d = 1; d <= 2; ++d)
    for (int tag : k.entityTags(d))
      if (k.boundaryLayerEntity(d, tag)) return true;
  return false;
}

std::set<int> boundaryLayerSourceSurfaces(const geo::Kernel& k) {
  std::set<int> out;
  for (const auto& [src, uses] : collectSources(k, 2).uses)
    // The source and, as Gmsh, the surfaces its mesh copies (it may be a layered top).
    for (int s = src; s && k.hasEntity(2, s) && out.insert(s).second;) {
      const geo::ExtrusionInfo* x = k.extrusion(2, s);
      s = layered(x) && x->mode == geo::ExtrusionInfo::Copied ? std::abs(x->source) : 0;
    }
  return out;
}

BoundaryLayerNormals boundaryLayerNormals(const geo::Kernel& k, const Mesh& mesh,
                                          const ViewSamplers& views, const BackgroundSize& field) {
  Sources faces = collectSources(k, 2);
  const bool inSurfaces = !faces.uses.empty();
  const Sources sources = inSurfaces ? std::move(faces) : collectSources(k, 1);
  BoundaryLayerNormals out(nodeTolerance(k));
  for (int index : sources.scaledIndices) out.setScaled(index);
  bool normalize = true;
  std::vector<std::shared_ptr<const ViewSampler>> used;
  const NodeIndex nodes(mesh);
  for (const auto& [src, uses] : sources.uses) {
    const MeshEntity* e = mesh.find(inSurfaces ? 2 : 1, src);
    if (!e)
      throw ScriptError(fmt::format("Unknown source {} {} for boundary layer",
                                    inSurfaces ? "surface" : "curve", src));
    for (const SourceUse& use : uses) {
      if (use.view < 0) {
        addEntityNormals(out, *e, nodes, use, sources.skipScale.at(src));
        continue;
      }
      std::string error = "no post-processing views";
      std::shared_ptr<const ViewSampler> v = views ? views(use.view, -1, error) : nullptr;
      if (!v)
        throw ScriptError(fmt::format("Boundary layer from {} {}: Using View[{}]: {}",
                                      inSurfaces ? "surface" : "curve", src, use.view, error));
      used.push_back(v);
      if (v->hasVectors()) {
        normalize = false;
        addViewDirections(out, *e, nodes, use, sources.skipScale.at(src), *v);
      } else {
        addEntityNormals(out, *e, nodes, use, sources.skipScale.at(src));
      }
    }
  }
  // As Gmsh: the normals are made unit (snapped to the axes, scaled by the background
  // field, then by the scalar views) unless a vector view gave directions.
  if (normalize) {
    out.normalize();
    if (sources.box) out.snapToAxes();
    if (sources.byField && field)
      out.scaleBy({[&field](const geo::Vec3& x, double& d) {
        d = field(x.x(), x.y(), x.z());
        return true;
      }});
    std::vector<std::function<bool(const geo::Vec3&, double&)>> scale;
    for (const auto& v : used)
      scale.push_back(
          [v](const geo::Vec3& x, double& d) { return v->value(x.x(), x.y(), x.z(), d); });
    if (!scale.empty()) out.scaleBy(scale);
  }
  return out;
}

std::unique_ptr<BoundaryLayerNormals> boundaryLayerNormalsIfAny(const geo::Kernel& k,
                                                                const Mesh& mesh,
                                                                const ViewSamplers& views,
                                                                const BackgroundSize& field) {
  if (!hasBoundaryLayers(k)) return nullptr;
  return std::make_unique<BoundaryLayerNormals>(boundaryLayerNormals(k, mesh, views, field));
}

// ---- points and curves ------------------------------------------------------------

namespace {

geo::Vec3 entityNode(const MeshEntity& e, size_t i) {
  return {e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]};
}

const MeshEntity& pointEntity(const Mesh& mesh, int p) {
  const MeshEntity* e = mesh.find(0, p);
  if (!e || e->nodeTags.empty()) throw ScriptError(fmt::format("Point {} has no mesh", p));
  return *e;
}

// The mesh of boundary-layer curve c: its interior nodes by extrusion along the normals.
CurveMesh1D extrudedCurveMesh(const geo::Kernel& k, const Mesh& mesh, int c,
                              const geo::ExtrusionInfo& x, const LayerPlacement& at) {
  CurveMesh1D out;
  out.meshed = true;
  if (x.mode == geo::ExtrusionInfo::Extruded) {
    // A lateral curve: its source point at every inner layer boundary, from its begin
    // (parameters: the fraction of the way to the top, as on the straight line).
    const int src = std::abs(x.source);
    const geo::Vec3 p = entityNode(pointEntity(mesh, src), 0);
    const double length = (at.top(p) - p).norm();
    for (size_t l = 1; l + 1 < at.size(); ++l) {
      const geo::Vec3 q = at.at(p, l);
      out.params.push_back(length > 0 ? (q - p).norm() / length
                                      : at.fractions()[l] / at.fractions().back());
      out.points.push_back({q.x(), q.y(), q.z()});
    }
    if (k.curveEndPoints(c).first != src) {
      std::reverse(out.params.begin(), out.params.end());
      for (double& t : out.params) t = 1. - t;
      std::reverse(out.points.begin(), out.points.end());
    }
    return out;
  }
  // A top curve: its source's nodes moved to the top (reversed for a reversed source).
  const MeshEntity* from = mesh.find(1, std::abs(x.source));
  if (!from)
    throw ScriptError(
        fmt::format("Unknown source curve {} for boundary layer curve {}", x.source, c));
  for (size_t i = 0; i < from->nodeTags.size(); ++i) {
    const geo::Vec3 q = at.top(entityNode(*from, i));
    out.points.push_back({q.x(), q.y(), q.z()});
    out.params.push_back(from->hasParams ? from->params[i]
                                         : double(i + 1) / double(from->nodeTags.size() + 1));
  }
  if (x.source < 0) {
    const geo::ParamRange r = k.curveRange(c);
    std::reverse(out.params.begin(), out.params.end());
    for (double& t : out.params) t = r.min + r.max - t;
    std::reverse(out.points.begin(), out.points.end());
  }
  return out;
}

}  // namespace

namespace {

// Calls f(curve, its extrusion, source point, boundary-layer point) for each lateral
// boundary-layer curve (extruded from a point).
template <class F>
void forEachLateralCurve(const geo::Kernel& k, F f) {
  for (int tag : k.entityTags(1)) {
    const geo::ExtrusionInfo* x = k.extrusion(1, tag);
    if (!k.boundaryLayerEntity(1, tag) || !layered(x) || x->mode != geo::ExtrusionInfo::Extruded)
      continue;
    const auto [beg, end] = k.curveEndPoints(tag);
    const bool begIsLayer = k.boundaryLayerEntity(0, beg);
    f(tag, *x, begIsLayer ? end : beg, begIsLayer ? beg : end);
  }
}

}  // namespace

std::vector<std::pair<int, geo::Vec3>> movedBoundaryLayerPoints(const geo::Kernel& k,
                                                                const Mesh& mesh) {
  std::vector<std::pair<int, geo::Vec3>> out;
  forEachLateralCurve(k, [&](int, const geo::ExtrusionInfo&, int, int dest) {
    if (const MeshEntity* e = mesh.find(0, dest); e && e->xyz.size() >= 3)
      out.emplace_back(dest, entityNode(*e, 0));
  });
  return out;
}

void meshBoundaryLayerCurves(const geo::Kernel& k, Mesh& mesh, const BoundaryLayerNormals& normals,
                             const CurveRemesher& remesh, Tag& nextNode, Tag& nextElement,
                             Log& log) {
  // The boundary-layer points go to the top of their lateral curve's source point.
  std::set<int> moved;
  forEachLateralCurve(k, [&](int c, const geo::ExtrusionInfo& x, int src, int dest) {
    const LayerPlacement at(x, &normals, "curve", c);
    const geo::Vec3 q = at.top(entityNode(pointEntity(mesh, src), 0));
    MeshEntity& e = mesh.entity(0, dest);
    if (e.xyz.size() < 3) throw ScriptError(fmt::format("Point {} has no mesh", dest));
    e.xyz[0] = q.x(), e.xyz[1] = q.y(), e.xyz[2] = q.z();
    moved.insert(dest);
  });
  // As Gmsh, the other curves through moved points are remeshed on the moved geometry
  // (Gmsh remeshes every non-source curve; the others' meshes do not change).
  std::vector<int> through;
  for (int tag : k.entityTags(1)) {
    const auto [beg, end] = k.curveEndPoints(tag);
    if (!k.boundaryLayerEntity(1, tag) && (moved.count(beg) || moved.count(end)))
      through.push_back(tag);
  }
  if (!through.empty() && !remesh)
    throw ScriptError(
        fmt::format("Curve {} ends at a boundary layer point: remeshing it on the extruded "
                    "geometry is not implemented yet",
                    through.front()));
  if (!through.empty()) remesh(through, nextNode, nextElement);
  for (int tag : k.entityTags(1)) {
    const geo::ExtrusionInfo* x = k.extrusion(1, tag);
    if (!k.boundaryLayerEntity(1, tag) || !layered(x)) continue;
    log.infof("Meshing curve {} (boundary layer)", tag);
    const LayerPlacement at(*x, &normals, "curve", tag);
    const CurveMesh1D m = extrudedCurveMesh(k, mesh, tag, *x, at);
    const auto [beg, end] = k.curveEndPoints(tag);
    storeCurveMesh(mesh, tag, pointEntity(mesh, beg).nodeTags[0],
                   pointEntity(mesh, end).nodeTags[0], m, nextNode, nextElement);
  }
}

void meshSurfacesWithBoundaryLayers(const geo::Kernel& k, Mesh& mesh,
                                    const SurfaceSetMesher& meshSet, const CurveRemesher& remesh,
                                    Tag& nextNode, Tag& nextElement, Log& log,
                                    const ViewSamplers& views, const BackgroundSize& field) {
  meshSet(boundaryLayerSourceSurfaces(k), nullptr);
  const BoundaryLayerNormals normals = boundaryLayerNormals(k, mesh, views, field);
  meshBoundaryLayerCurves(k, mesh, normals, remesh, nextNode, nextElement, log);
  std::set<int> others, layers;
  for (int tag : k.entityTags(2)) (k.boundaryLayerEntity(2, tag) ? layers : others).insert(tag);
  meshSet(others, nullptr);
  meshSet(layers, &normals);
}

}  // namespace geovm::mesh
