// Layered extrusions of another kernel's entities, meshed after its unstructured 1D and
// 2D meshers (see kernel_layers.h), by Gmsh's rules for extruded meshes.
#include "mesh/kernel_layers.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "common/source_loc.h"
#include "mesh/mesher1d.h"
#include "mesh/structured/extrude_common.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {
namespace {

const geo::ExtrusionInfo* layered(const geo::Kernel& k, int dim, int tag) {
  const geo::ExtrusionInfo* x = k.extrusion(dim, tag);
  return x && x->layers.enabled ? x : nullptr;
}

geo::Vec3 nodeAt(const MeshEntity& e, size_t i) {
  return {e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]};
}

Tag pointNode(const Mesh& mesh, int point) {
  const MeshEntity* e = mesh.find(0, point);
  if (!e || e->nodeTags.empty()) throw ScriptError(fmt::format("Point {} has no mesh node", point));
  return e->nodeTags[0];
}

// A lateral curve swept from point x.source: its interior nodes at the layer boundaries,
// from its begin point (the source, or the top when the curve runs backwards).
CurveMesh1D lateralCurve(const geo::Kernel& k, int tag, const geo::ExtrusionInfo& x) {
  CurveMesh1D m;
  m.meshed = true;
  const std::vector<double> f = layerFractions(x.layers);
  const geo::ParamRange r = k.curveRange(tag);
  const bool forward = k.curveEndPoints(tag).first == x.source;
  const geo::Vec3 from = k.pointPosition(x.source);
  for (size_t i = 1; i + 1 < f.size(); ++i) {
    const double t = forward ? f[i] : 1. - f[f.size() - 1 - i];
    m.params.push_back(r.min + t * (r.max - r.min));
    const geo::Vec3 p = x.transform.apply(from, forward ? f[i] : f[f.size() - 1 - i]);
    m.points.push_back({p.x(), p.y(), p.z()});
  }
  return m;
}

// A top curve copying the mesh of curve x.source moved by the whole extrusion (in the
// other order when the top runs against its source's image).
CurveMesh1D topCurve(const geo::Kernel& k, const Mesh& mesh, int tag, const geo::ExtrusionInfo& x) {
  const MeshEntity* from = mesh.find(1, x.source);
  if (!from) throw ScriptError(fmt::format("Unknown source curve {} for extrusion", x.source));
  CurveMesh1D m;
  m.meshed = true;
  const geo::ParamRange r = k.curveRange(tag);
  for (size_t i = 0; i < from->nodeTags.size(); ++i) {
    const geo::Vec3 p = x.transform.apply(nodeAt(*from, i), 1.);
    m.points.push_back({p.x(), p.y(), p.z()});
    m.params.push_back(i < from->params.size() ? from->params[i] : r.min);
  }
  const geo::Vec3 begin = k.pointPosition(k.curveEndPoints(tag).first);
  const geo::Vec3 image = x.transform.apply(k.pointPosition(k.curveEndPoints(x.source).first), 1.);
  const geo::Vec3 other = x.transform.apply(k.pointPosition(k.curveEndPoints(x.source).second), 1.);
  if ((begin - image).norm() > (begin - other).norm()) {
    std::reverse(m.points.begin(), m.points.end());
    std::reverse(m.params.begin(), m.params.end());
    for (double& t : m.params) t = r.min + r.max - t;
  }
  return m;
}

}  // namespace

bool hasLayeredExtrusions(const geo::Kernel& k) {
  for (int dim = 1; dim <= 3; ++dim)
    for (int tag : k.entityTags(dim))
      if (layered(k, dim, tag)) return true;
  return false;
}

void meshKernelLayeredCurves(const geo::Kernel& k, Mesh& mesh) {
  std::set<int> pending;
  for (int tag : k.entityTags(1))
    if (layered(k, 1, tag) && k.curveForm(tag) != geo::CurveForm::Degenerate) pending.insert(tag);
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  // As Gmsh, a top waits for its source when that is a layered curve too.
  for (bool progress = true; progress && !pending.empty();) {
    progress = false;
    for (auto it = pending.begin(); it != pending.end();) {
      const int tag = *it;
      const geo::ExtrusionInfo& x = *layered(k, 1, tag);
      const bool copy = x.mode == geo::ExtrusionInfo::Copied;
      if (copy && pending.count(x.source)) {
        ++it;
        continue;
      }
      const CurveMesh1D m = copy ? topCurve(k, mesh, tag, x) : lateralCurve(k, tag, x);
      const auto [beg, end] = k.curveEndPoints(tag);
      storeCurveMesh(mesh, tag, pointNode(mesh, beg), pointNode(mesh, end), m, nextNode,
                     nextElement);
      it = pending.erase(it);
      progress = true;
    }
  }
}

void meshKernelLayeredSurfaces(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                               const SurfaceMeshSettings& settings, Log& log) {
  std::set<int> pending, meshed;
  for (int tag : k.entityTags(2)) {
    if (!layered(k, 2, tag)) {
      meshed.insert(tag);
      continue;
    }
    pending.insert(tag);
    mesh.entity(2, tag).clearMesh();
  }
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  for (bool progress = true; progress && !pending.empty();) {
    progress = false;
    const NodeIndex boundary(mesh);
    SurfaceMeshContext ctx{k, attrs, mesh, boundary, settings, log, nextNode, nextElement};
    for (auto it = pending.begin(); it != pending.end();) {
      if (!extrudedSurfaceReady(k, *it, meshed)) {
        ++it;
        continue;
      }
      meshExtrudedSurface(ctx, *it);
      meshed.insert(*it);
      it = pending.erase(it);
      progress = true;
    }
  }
  if (!pending.empty())
    throw ScriptError(fmt::format("Surface {}: its extrusion source {} cannot be meshed",
                                  *pending.begin(), k.extrusion(2, *pending.begin())->source));
}

}  // namespace geovm::mesh
