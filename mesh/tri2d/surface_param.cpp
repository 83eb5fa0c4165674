// Unstructured meshing of a surface in its parameter space (see surface_param.h): the
// domain (boundary loops and embedded constraints in (u, v)), the kernel's options for
// the surface (algorithm, sizes, the surface's metric) and the resulting mesh entity.
#include "mesh/tri2d/surface_param.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>

#include "common/source_loc.h"
#include "mesh/boundary_layer/boundary_layer_mesh.h"
#include "mesh/tri2d/compound_surface.h"

namespace geovm::mesh {
namespace {

constexpr int kTriangle = 2;    // MSH type: 3-node triangle
constexpr int kQuadrangle = 3;  // MSH type: 4-node quadrangle

using Form = geo::SurfaceForm;

// A node of a curve's mesh and its parameter on the (signed) curve, 0 at its begin.
struct ChainNode {
  Tag tag;
  double t;
};

// The nodes of a signed curve's mesh with their parameters (from the curve's nodes).
std::vector<ChainNode> chainWithParams(const geo::Kernel& k, const Mesh& mesh, int c) {
  std::vector<Tag> chain = curveChain(k, mesh, std::abs(c));
  const MeshEntity* ce = mesh.find(1, std::abs(c));
  std::unordered_map<Tag, double> param;
  if (ce && ce->hasParams)
    for (size_t i = 0; i < ce->nodeTags.size() && i < ce->params.size(); ++i)
      param[ce->nodeTags[i]] = ce->params[i];
  std::vector<ChainNode> out(chain.size());
  for (size_t i = 0; i < chain.size(); ++i) {
    double t = i == 0 ? 0. : i + 1 == chain.size() ? 1. : 0.5;
    if (i && i + 1 < chain.size()) {
      auto it = param.find(chain[i]);
      if (it != param.end()) t = it->second;
    }
    out[i] = {chain[i], t};
  }
  if (c < 0) {
    std::reverse(out.begin(), out.end());
    for (ChainNode& n : out) n.t = 1. - n.t;
  }
  return out;
}

// The constrained domain of one surface in (u, v), built from the 1D mesh: input points
// (several per node where a side collapses to a point or a curve is a seam), boundary and
// embedded segments, and per point the sum and count of its segments' 3D lengths.
class Domain {
 public:
  Domain(const SurfaceMeshContext& ctx, int s, const geo::SurfaceShape& g, geo::SurfaceForm form)
      : ctx_(ctx), s_(s), g_(g), form_(form) {}

  Tri2DInput in;
  std::vector<Tag> tags;  // input point -> mesh node
  double outerArea2 = 0;  // twice the signed (u, v) area of the first loop

  void addBoundary();
  void addEmbedded();
  // 3D sizes of the input points (mean length of their segments; lc for embedded points).
  void setPointSizes(double factor);

 private:
  const SurfaceMeshContext& ctx_;
  const int s_;
  const geo::SurfaceShape& g_;
  const geo::SurfaceForm form_;
  std::unordered_map<Tag, int> first_;  // node -> its first input point
  std::vector<int> nextSame_;           // input point -> next one of the same node, or -1
  std::vector<double> len_, cnt_;
  std::vector<double> lc_;  // embedded points' prescribed sizes

  const double* xyz(Tag t) const {
    if (!ctx_.boundary.has(t))
      throw ScriptError(fmt::format("Surface {}: boundary node {} has no coordinates", s_, t));
    return ctx_.boundary.xyz(t);
  }
  Eigen::Vector2d project(Tag t) const {
    const double* x = xyz(t);
    return g_.project(geo::Vec3(x[0], x[1], x[2]));
  }
  Eigen::Vector2d sideParams(int side, double t) const;
  Eigen::Vector2d boundaryParams(int side, const ChainNode& n) const;
  int pointOf(Tag t, const Eigen::Vector2d& uv);
  void addChain(const std::vector<int>& points, std::vector<int>& segs, bool closed, bool outer);
};

// (u, v) of parameter t on side `side` of Gmsh's parameter square (triangle for 3-sided
// fillings: the third side is the diagonal u = v, or v = 1 for extrusions and the old
// ruled surfaces, whose side u = 0 collapses to a point).
Eigen::Vector2d Domain::sideParams(int side, double t) const {
  switch (side) {
    case 0: return {t, 0.};
    case 1: return {1., t};
    case 2:
      if (form_ == Form::Triangle) return {1. - t, 1. - t};
      return {1. - t, 1.};
    default: return {0., 1. - t};
  }
}

// (u, v) of a boundary node: from its curve parameter on a known side (as Gmsh, even when
// the surface was moved since its parametrisation was made), else by projection.
Eigen::Vector2d Domain::boundaryParams(int side, const ChainNode& n) const {
  return side >= 0 ? sideParams(side, n.t) : project(n.tag);
}

// The input point of node t at uv: an existing one of that node at the same place, else new.
int Domain::pointOf(Tag t, const Eigen::Vector2d& uv) {
  auto [it, fresh] = first_.try_emplace(t, int(tags.size()));
  int last = -1;
  if (!fresh) {
    for (int p = it->second; p >= 0; p = nextSame_[p]) {
      const double du = in.xy[2 * p] - uv[0], dv = in.xy[2 * p + 1] - uv[1];
      if (form_ == Form::Plane || std::abs(du) + std::abs(dv) < 1e-6) return p;
      last = p;
    }
  }
  const int p = int(tags.size());
  if (last >= 0) nextSame_[last] = p;
  in.xy.push_back(uv[0]);
  in.xy.push_back(uv[1]);
  tags.push_back(t);
  nextSame_.push_back(-1);
  len_.push_back(0.);
  cnt_.push_back(0.);
  return p;
}

// Segments between consecutive distinct points of a loop (closed) or chain (open).
void Domain::addChain(const std::vector<int>& pts, std::vector<int>& segs, bool closed,
                      bool outer) {
  const size_t n = pts.size();
  for (size_t i = 0; i + (closed ? 0 : 1) < n; ++i) {
    const int a = pts[i], b = pts[(i + 1) % n];
    if (a == b) continue;
    segs.push_back(a);
    segs.push_back(b);
    if (outer) outerArea2 += in.xy[2 * a] * in.xy[2 * b + 1] - in.xy[2 * b] * in.xy[2 * a + 1];
    if (tags[a] == tags[b]) continue;  // a collapsed side: no length
    const double* x = xyz(tags[a]);
    const double* y = xyz(tags[b]);
    const double l = std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                               (x[2] - y[2]) * (x[2] - y[2]));
    len_[a] += l, len_[b] += l;
    cnt_[a] += 1, cnt_[b] += 1;
  }
}

void Domain::addBoundary() {
  const geo::Kernel& k = ctx_.kernel;
  const bool sided = form_ == Form::Ruled || form_ == Form::Triangle || form_ == Form::Extruded;
  std::vector<std::vector<int>> loops = k.surfaceWires(s_);
  int side = 0;
  for (size_t l = 0; l < loops.size(); ++l) {
    std::vector<int> pts;
    for (int c : loops[l]) {
      const int sd = sided && side < 4 ? side : -1;
      ++side;
      if (form_ == Form::Plane) {  // in the plane's frame
        for (Tag t : curveChain(k, ctx_.mesh, c)) pts.push_back(pointOf(t, project(t)));
        continue;
      }
      for (const ChainNode& n : chainWithParams(k, ctx_.mesh, c))
        pts.push_back(pointOf(n.tag, boundaryParams(sd, n)));
    }
    // Consecutive curves share their end nodes; the loop closes on its first point.
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
    addChain(pts, in.segments, true, l == 0);
  }
}

void Domain::addEmbedded() {
  // As Gmsh, a compound's members are meshed without their embedded entities: the
  // compound's mesh gets them (compound_surface.h).
  if (isCompoundMember(ctx_.kernel, ctx_.attrs, s_)) return;
  // A curve of the surface's own boundary named as embedded changes nothing (as Gmsh).
  std::vector<int> bounding;
  for (const std::vector<int>& w : ctx_.kernel.surfaceWires(s_))
    for (int c : w) bounding.push_back(std::abs(c));
  for (const geo::DimTag& e : ctx_.attrs.embeddedIn(2, s_)) {
    if (e.dim == 0) {
      const MeshEntity* pe = ctx_.mesh.find(0, std::abs(e.tag));
      if (!pe || pe->nodeTags.empty()) continue;
      const Tag t = pe->nodeTags[0];
      const int p = pointOf(t, project(t));
      if (lc_.size() <= size_t(p)) lc_.resize(p + 1, 0.);
      lc_[p] = ctx_.kernel.pointSize(std::abs(e.tag));
    } else if (e.dim == 1) {
      if (std::find(bounding.begin(), bounding.end(), std::abs(e.tag)) != bounding.end()) continue;
      std::vector<int> pts;
      for (Tag t : curveChain(ctx_.kernel, ctx_.mesh, std::abs(e.tag)))
        pts.push_back(pointOf(t, project(t)));
      addChain(pts, in.embeddedSegments, false, false);
    }
  }
}

void Domain::setPointSizes(double factor) {
  in.pointSize.assign(tags.size(), 0.);
  for (size_t p = 0; p < tags.size(); ++p) {
    if (cnt_[p] > 0)
      in.pointSize[p] = len_[p] / cnt_[p];
    else if (p < lc_.size() && lc_[p] > 0)
      in.pointSize[p] = lc_[p] * factor;
  }
}

// The kernel works in (x, y) = (su u, sv v), su and sv the mean lengths of dP/du and dP/dv
// over the domain: roughly isometric to the surface for extrusions, revolutions and
// fillings, so that its Delaunay cavities (Euclidean in (x, y)) agree with the metric.
struct ParamScale {
  double su = 1., sv = 1.;
  Eigen::Vector2d uv(double x, double y) const { return {x / su, y / sv}; }
};

ParamScale paramScale(const geo::SurfaceShape& g, bool plane, const std::vector<double>& uv) {
  ParamScale k;
  if (plane || uv.empty()) return k;
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (size_t i = 0; i + 1 < uv.size(); i += 2) {
    u0 = std::min(u0, uv[i]), u1 = std::max(u1, uv[i]);
    v0 = std::min(v0, uv[i + 1]), v1 = std::max(v1, uv[i + 1]);
  }
  const int n = 6;
  double lu = 0, lv = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = u0 + (u1 - u0) * (i + 0.5) / n, v = v0 + (v1 - v0) * (j + 0.5) / n;
      lu += g.du(u, v).norm();
      lv += g.dv(u, v).norm();
    }
  lu /= n * n, lv /= n * n;
  if (lu > 0 && lv > 0 && std::isfinite(lu) && std::isfinite(lv)) {
    // Only the ratio matters to the kernel; keep coordinates of the order of (u, v)'s.
    const double mean = std::sqrt(lu * lv);
    k.su = lu / mean, k.sv = lv / mean;
  }
  return k;
}

// The triangles of the kernel's output as the surface's elements; new nodes are mapped
// onto the surface and keep their (u, v). Triangles with two corners on one node (at a
// side collapsed to a point) are dropped.
// Quadrangles (4 per element, from a boundary layer) are added after the triangles.
size_t storeTriangles(SurfaceMeshContext& ctx, int s, const geo::SurfaceShape& g,
                      const ParamScale& k, const Domain& dom, const Tri2DMesh& out, bool flip,
                      const std::vector<int>& quads = {}) {
  MeshEntity& e = ctx.mesh.entity(2, s);
  e.hasParams = true;
  std::vector<Tag> node(out.xy.size() / 2);
  const size_t fresh = node.size() > dom.tags.size() ? node.size() - dom.tags.size() : 0;
  e.nodeTags.reserve(e.nodeTags.size() + fresh);  // one allocation each, no regrowth
  e.xyz.reserve(e.xyz.size() + 3 * fresh);
  e.params.reserve(e.params.size() + 2 * fresh);
  for (size_t i = 0; i < node.size(); ++i) {
    if (i < dom.tags.size()) {
      node[i] = dom.tags[i];
      continue;
    }
    const Eigen::Vector2d q = k.uv(out.xy[2 * i], out.xy[2 * i + 1]);
    const double uv[2] = {q[0], q[1]};
    const geo::Vec3 p = g.point(uv[0], uv[1]);
    e.addNode(ctx.nextNode, p.x(), p.y(), p.z(), uv);
    node[i] = ctx.nextNode++;
  }
  ElementBlock& b = e.block(kTriangle);
  b.tags.reserve(b.tags.size() + out.tris.size() / 3);
  b.nodes.reserve(b.nodes.size() + out.tris.size());
  for (size_t t = 0; t + 2 < out.tris.size(); t += 3) {
    const Tag n0 = node[out.tris[t]], n1 = node[out.tris[t + (flip ? 2 : 1)]],
              n2 = node[out.tris[t + (flip ? 1 : 2)]];
    if (n0 == n1 || n1 == n2 || n0 == n2) continue;
    b.tags.push_back(ctx.nextElement++);
    b.nodes.push_back(n0);
    b.nodes.push_back(n1);
    b.nodes.push_back(n2);
  }
  if (quads.empty()) return b.size();
  const size_t tris = b.size();
  ElementBlock& q = e.block(kQuadrangle);
  for (size_t t = 0; t + 3 < quads.size(); t += 4) {
    q.tags.push_back(ctx.nextElement++);
    for (int i = 0; i < 4; ++i) q.nodes.push_back(node[quads[t + (flip ? (4 - i) % 4 : i)]]);
  }
  return tris + q.size();
}

// The first fundamental form of a curved surface, kept positive definite where the
// parametrisation degenerates (a side collapsed to a point, a pole).
void firstForm(const geo::SurfaceShape& g, double u, double v, double m[3]) {
  geo::Vec3 a, b;
  g.tangents(u, v, a, b);
  m[0] = a.dot(a);
  m[1] = a.dot(b);
  m[2] = b.dot(b);
  const double tr = m[0] + m[2];
  if (m[0] * m[2] - m[1] * m[1] < 1e-8 * tr * tr) {
    m[0] += 1e-4 * tr;
    m[2] += 1e-4 * tr;
  }
}

}  // namespace

double nodeDistance(const NodeIndex& nodes, Tag a, Tag b) {
  const double* x = nodes.xyz(a);
  const double* y = nodes.xyz(b);
  return std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                   (x[2] - y[2]) * (x[2] - y[2]));
}

AlgorithmChoice surfaceAlgorithm(int requested, bool plane) {
  AlgorithmChoice c;
  switch (requested) {
    case 5: c.algorithm = Tri2DAlgorithm::Delaunay; break;
    case 6: break;
    case 3: c.refine = false; break;
    case 2:  // Automatic, as Gmsh 4.8: Delaunay on plane surfaces, MeshAdapt elsewhere
      c.algorithm = plane ? Tri2DAlgorithm::Delaunay : Tri2DAlgorithm::MeshAdapt;
      break;
    case 1: c.algorithm = Tri2DAlgorithm::MeshAdapt; break;
    case 7: c.fallback = "7 (BAMG) is not implemented"; break;
    case 8: c.fallback = "8 (Frontal-Delaunay for quads) is not implemented yet"; break;
    case 9: c.fallback = "9 (Packing of parallelograms) is not implemented"; break;
    case 11: c.fallback = "11 (Quasi-structured quad) is not implemented"; break;
    default: c.fallback = fmt::format("{} is not a 2D mesh algorithm", requested);
  }
  return c;
}

Tri2DOptions surfaceKernelOptions(const SurfaceMeshSettings& settings, int requested, bool plane,
                                  int meshSizeFromBoundary) {
  const AlgorithmChoice a = surfaceAlgorithm(requested, plane);
  Tri2DOptions opt;
  opt.algorithm = a.algorithm;
  opt.refine = a.refine;
  opt.extendFromBoundary =
      meshSizeFromBoundary >= 0 ? meshSizeFromBoundary != 0 : settings.extendFromBoundary;
  // The kernel combines the sources in the manual's order: min, clamp, then the factor.
  opt.sizeFactor = settings.sizeFactor;
  opt.minSize = settings.sizeMin;
  opt.maxSize = settings.sizeMax;
  opt.smoothingSteps = std::max(1, settings.smoothing);
  opt.sizeFromInitialMesh = true;  // Gmsh's sizes at the boundary nodes
  return opt;
}

size_t meshParametricSurface(SurfaceMeshContext& ctx, int s) {
  const SurfaceMeshSettings& settings = ctx.settings;
  const std::unique_ptr<geo::SurfaceShape> shape = ctx.kernel.surfaceShape(s);
  const geo::SurfaceShape& g = *shape;
  const geo::SurfaceForm form = ctx.kernel.surfaceForm(s);
  const bool plane = form == Form::Plane;
  Domain dom(ctx, s, g, form);
  dom.addBoundary();
  dom.addEmbedded();
  // Sizes are 3D lengths: the boundary's already carry Mesh.MeshSizeFactor, the
  // prescribed ones get it here (the kernel divides it out before clamping).
  dom.setPointSizes(settings.sizeFactor);

  const ParamScale k = paramScale(g, plane, dom.in.xy);
  for (size_t i = 0; i + 1 < dom.in.xy.size(); i += 2)
    dom.in.xy[i] *= k.su, dom.in.xy[i + 1] *= k.sv;

  const geo::SurfaceAttributes& attrs = ctx.attrs.surface(s);
  Tri2DOptions opt = surfaceKernelOptions(settings, requestedAlgorithm(attrs, settings), plane,
                                          attrs.meshSizeFromBoundary);
  // Members of a compound surface are meshed finer (Mesh.CompoundMeshSizeFactor): the
  // compound's parametrisation is made from their mesh.
  const bool member = isCompoundMember(ctx.kernel, ctx.attrs, s);
  const double scale = member ? settings.compoundSizeFactor : 1.0;
  if (member) {
    for (double& h : dom.in.pointSize) h *= scale;
    opt.sizeFactor *= scale;
  }
  if (settings.field)
    opt.size = [&](double x, double y) {
      const Eigen::Vector2d uv = k.uv(x, y);
      const geo::Vec3 p = g.point(uv[0], uv[1]);
      return settings.field(s, p.x(), p.y(), p.z());
    };
  // Sizes from 3D lengths between the input points' nodes (the parameter plane is not
  // isometric to a curved surface), scaled for a compound's member.
  if (!plane || member)
    opt.inputDistance = [&dom, &ctx, scale](int a, int b) {
      return scale * nodeDistance(ctx.boundary, dom.tags[a], dom.tags[b]);
    };
  if (!plane)
    opt.firstForm = [&g, &k](double x, double y, double m[3]) {
      const Eigen::Vector2d uv = k.uv(x, y);
      firstForm(g, uv[0], uv[1], m);
      m[0] /= k.su * k.su, m[1] /= k.su * k.sv, m[2] /= k.sv * k.sv;
    };
  // Gmsh orients a surface's triangles along its normal: a plane surface's is that of its
  // outer curve loop, a curved one's du x dv (counter-clockwise in (u, v)).
  const bool flip = ((plane && dom.outerArea2 < 0)) != attrs.reverseMesh;
  if (!settings.boundaryLayers.empty() &&
      !surfaceLayerCurves(ctx.kernel, ctx.attrs, settings.boundaryLayers, s, ctx.log).empty()) {
    if (!plane)
      throw ScriptError(
          fmt::format("Surface {}: 2D boundary layers (BoundaryLayer Field) on a curved surface "
                      "are not implemented yet",
                      s));
    if ((attrs.recombine || settings.recombineAll) && settings.recombinationAlgorithm >= 2)
      throw ScriptError(
          fmt::format("Surface {}: 2D boundary layers (BoundaryLayer Field) with full-quad "
                      "recombination (Mesh.RecombinationAlgorithm {}) are not implemented yet",
                      s, settings.recombinationAlgorithm));
    try {
      const BoundaryLayerResult r =
          meshWithBoundaryLayers({ctx.kernel, ctx.attrs, ctx.mesh, s, dom.in, dom.tags},
                                 settings.boundaryLayers, opt, ctx.log);
      return storeTriangles(ctx, s, g, k, dom, r.mesh, flip, r.quads);
    } catch (const Tri2DError& e) {
      throw ScriptError(fmt::format("Surface {} (with a boundary layer): {}", s, e.what()));
    }
  }
  const bool aniso =
      setBackgroundMetric(opt, settings, requestedAlgorithm(attrs, settings), s, g, k.su, k.sv);
  Tri2DMesh out;
  try {
    out = aniso ? triangulateInMetric(dom.in, opt) : triangulate2D(dom.in, opt);
  } catch (const Tri2DError& e) {
    throw ScriptError(fmt::format("Surface {}: {}", s, e.what()));
  }
  return storeTriangles(ctx, s, g, k, dom, out, flip);
}

}  // namespace geovm::mesh
