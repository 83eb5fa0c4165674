// The meshers of the surfaces a kernel parametrises itself (Kernel::meshedInOwnParameters;
// surface_mesher.h), chosen by the common 2D driver: the OpenCASCADE kernel's faces, meshed in
// their own parameter space by the same 2D kernel as the built-in surfaces (delaunay2d.h), under
// the metric J^T J / h^2 the surface induces, and their transfinite grids (their recombination is
// the built-in surfaces' one, recombine.cpp). The domain
// comes from the surface's wires of signed curves: each boundary node gets its (u, v) from the
// curve's image on the surface (curveParamOnSurface), so a seam of a periodic surface gives two
// input points per node (one per image) and a degenerated curve (a pole) a segment of input points
// that are all its point's node; triangles with two corners on one node are dropped, as at a
// collapsed side. Trimmed faces and holes are their wires. Triangles are oriented along the
// surface's normal.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "common/source_loc.h"
#include "mesh/surface_curvature.h"
#include "mesh/surface_parts.h"
#include "mesh/tri2d/surface_param.h"

namespace geovm::mesh {
namespace {

constexpr int kTriangle = 2;  // MSH type: 3-node triangle

// The kernel works in (x, y) = (su u, sv v), su and sv the mean lengths of dS/du and
// dS/dv over the parameter box (only their ratio matters): roughly isometric, so its
// Euclidean Delaunay cavities agree with the metric.
struct Scale {
  double su = 1., sv = 1.;
};

Scale parameterScale(const geo::SurfaceShape& s) {
  Scale k;
  if (s.planar()) return k;
  const geo::ParamRange ru = s.rangeU(), rv = s.rangeV();
  const int n = 6;
  double lu = 0, lv = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      geo::Vec3 a, b;
      s.tangents(ru.min + (ru.max - ru.min) * (i + 0.5) / n,
                 rv.min + (rv.max - rv.min) * (j + 0.5) / n, a, b);
      lu += a.norm(), lv += b.norm();
    }
  if (lu > 0 && lv > 0 && std::isfinite(lu) && std::isfinite(lv)) {
    const double mean = std::sqrt(lu * lv);
    k.su = lu / mean, k.sv = lv / mean;
  }
  return k;
}

// A boundary node in the scaled parameter plane, and whether the wire's segment from it
// to the next one is the image of a degenerated curve (to be subdivided).
struct WireNode {
  Tag tag;
  double x, y;
  bool degenerateToNext = false;
};

// The nodes of curve |c|'s mesh from its begin to its end point with their parameters.
std::vector<std::pair<Tag, double>> curveNodes(const geo::Kernel& k, const Mesh& mesh, int c,
                                               int surface) {
  const int tag = std::abs(c);
  const auto [beg, end] = k.curveEndPoints(tag);
  const MeshEntity* ce = mesh.find(1, tag);
  const MeshEntity* pb = mesh.find(0, beg);
  const MeshEntity* pe = mesh.find(0, end);
  if (!ce || !pb || !pe || pb->nodeTags.empty() || pe->nodeTags.empty() || ce->blocks.empty() ||
      ce->numElements() == 0)
    throw ScriptError(fmt::format("Surface {}: its curve {} has no mesh", surface, tag));
  const geo::ParamRange r = k.curveRange(tag);
  std::unordered_map<Tag, double> param;
  for (size_t i = 0; i < ce->nodeTags.size() && i < ce->params.size(); ++i)
    param[ce->nodeTags[i]] = ce->params[i];
  const ElementBlock& b = ce->blocks[0];
  std::vector<Tag> nodes{b.nodes[0]};
  for (size_t i = 0; i < b.size(); ++i) nodes.push_back(b.nodes[2 * i + 1]);
  // ReverseMesh runs the elements from the end: put them back in parameter order.
  const bool backwards = nodes.size() > 3 ? param[nodes[1]] > param[nodes[nodes.size() - 2]]
                                          : nodes.front() != pb->nodeTags[0];
  if (backwards) std::reverse(nodes.begin(), nodes.end());
  std::vector<std::pair<Tag, double>> out;
  for (size_t i = 0; i < nodes.size(); ++i) {
    const double t = i == 0 ? r.min : i + 1 == nodes.size() ? r.max : param[nodes[i]];
    out.push_back({nodes[i], t});
  }
  return out;
}

// The constrained domain of one surface: input points (several per node at seams and
// poles), boundary segments, and the node of each point.
class KernelDomain {
 public:
  KernelDomain(const geo::Kernel& k, const Mesh& mesh, const NodeIndex& nodes, int surface,
               const Scale& scale)
      : k_(k), mesh_(mesh), nodes_(nodes), surface_(surface), scale_(scale) {}

  Tri2DInput in;
  std::vector<Tag> tags;  // input point -> mesh node
  bool hasPole = false;   // a wire has a degenerated curve

  void addWires();
  void addEmbedded(const std::vector<geo::DimTag>& embedded, const geo::SurfaceShape& shape);
  double distance(int a, int b) const { return nodeDistance(nodes_, tags[a], tags[b]); }
  std::vector<WireNode> wireNodes(const std::vector<int>& wire) const;
  void setPointSizes();

 private:
  int pointOf(const WireNode& n);
  void addLoop(std::vector<WireNode> w, double spacing);

  const geo::Kernel& k_;
  const Mesh& mesh_;
  const NodeIndex& nodes_;
  int surface_;
  Scale scale_;
  double tolerance_ = 0;
  std::unordered_map<Tag, std::vector<int>> points_;  // node -> its input points
  // Per node: the sum and count of the 3D lengths of its boundary segments.
  std::unordered_map<Tag, std::pair<double, int>> lengths_;
};

// A wire's nodes in order, each curve's from its (signed) begin; consecutive curves
// share their end node, kept once.
std::vector<WireNode> KernelDomain::wireNodes(const std::vector<int>& wire) const {
  std::vector<WireNode> out;
  auto push = [&](Tag t, const Eigen::Vector2d& uv, bool degenerate) {
    const WireNode n{t, uv[0] * scale_.su, uv[1] * scale_.sv, degenerate};
    if (!out.empty() && out.back().tag == t && !out.back().degenerateToNext) {
      out.back().degenerateToNext = degenerate;
      return;  // the previous curve's end
    }
    out.push_back(n);
  };
  for (int c : wire) {
    const int tag = std::abs(c);
    const geo::ParamRange r = k_.curveRange(tag);
    auto uvAt = [&](double tPositive) {
      const double t = c < 0 ? r.min + r.max - tPositive : tPositive;
      return k_.curveParamOnSurface(surface_, c, t, 0);
    };
    if (k_.curveForm(tag) == geo::CurveForm::Degenerate) {
      const int p = k_.curveEndPoints(c).first;
      const MeshEntity* pe = mesh_.find(0, p);
      if (!pe || pe->nodeTags.empty())
        throw ScriptError(fmt::format("Surface {}: point {} has no mesh", surface_, p));
      const double t0 = c < 0 ? r.max : r.min, t1 = c < 0 ? r.min : r.max;
      push(pe->nodeTags[0], uvAt(t0), true);
      push(pe->nodeTags[0], uvAt(t1), false);
      continue;
    }
    std::vector<std::pair<Tag, double>> nodes = curveNodes(k_, mesh_, c, surface_);
    if (c < 0) std::reverse(nodes.begin(), nodes.end());
    for (const auto& [t, param] : nodes) push(t, uvAt(param), false);
  }
  return out;
}

// The input point of a wire node: an existing one of the same node at the same place
// (within the tolerance), else a new one.
int KernelDomain::pointOf(const WireNode& n) {
  std::vector<int>& same = points_[n.tag];
  for (int p : same)
    if (std::abs(in.xy[2 * p] - n.x) + std::abs(in.xy[2 * p + 1] - n.y) <= tolerance_) return p;
  const int p = int(tags.size());
  same.push_back(p);
  in.xy.push_back(n.x);
  in.xy.push_back(n.y);
  tags.push_back(n.tag);
  return p;
}

// One closed wire as boundary segments; a degenerated curve's segment is cut into
// pieces of about `spacing` (points all on the pole's node).
void KernelDomain::addLoop(std::vector<WireNode> w, double spacing) {
  // The loop closes on its first node (the images of one node by two curves may differ
  // by their tolerance: the first is kept, as between consecutive curves).
  if (w.size() > 1 && w.front().tag == w.back().tag && !w.back().degenerateToNext) w.pop_back();
  std::vector<int> pts;
  for (size_t i = 0; i < w.size(); ++i) {
    pts.push_back(pointOf(w[i]));
    if (!w[i].degenerateToNext) continue;
    hasPole = true;
    const WireNode& a = w[i];
    const WireNode& b = w[(i + 1) % w.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int pieces = spacing > 0 ? std::clamp(int(std::ceil(len / spacing)), 1, 1000) : 1;
    for (int j = 1; j < pieces; ++j) {
      const double s = double(j) / pieces;
      pts.push_back(pointOf({a.tag, a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)}));
    }
  }
  for (size_t i = 0; i < pts.size(); ++i) {
    const int a = pts[i], b = pts[(i + 1) % pts.size()];
    if (a == b) continue;
    in.segments.push_back(a);
    in.segments.push_back(b);
    if (tags[a] == tags[b]) continue;  // along a pole
    const double l = distance(a, b);
    for (Tag t : {tags[a], tags[b]}) lengths_[t].first += l, ++lengths_[t].second;
  }
}

void KernelDomain::addWires() {
  std::vector<std::vector<WireNode>> wires;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  double sum = 0;
  size_t count = 0;
  for (const std::vector<int>& w : k_.surfaceWires(surface_)) {
    wires.push_back(wireNodes(w));
    const std::vector<WireNode>& v = wires.back();
    for (size_t i = 0; i < v.size(); ++i) {
      lo[0] = std::min(lo[0], v[i].x), hi[0] = std::max(hi[0], v[i].x);
      lo[1] = std::min(lo[1], v[i].y), hi[1] = std::max(hi[1], v[i].y);
      if (i + 1 < v.size() && !v[i].degenerateToNext)
        sum += std::hypot(v[i + 1].x - v[i].x, v[i + 1].y - v[i].y), ++count;
    }
  }
  if (wires.empty())
    throw ScriptError(fmt::format("Surface {} has no boundary: it cannot be meshed", surface_));
  tolerance_ = 1e-5 * std::max(std::hypot(hi[0] - lo[0], hi[1] - lo[1]), 1e-300);
  const double spacing = count ? sum / count : 0.;
  for (std::vector<WireNode>& w : wires) addLoop(std::move(w), spacing);
}

// Each input point gets its node's size, the mean length of its boundary and embedded
// segments: the points along a pole too.
void KernelDomain::setPointSizes() {
  in.pointSize.assign(tags.size(), 0.);
  for (size_t p = 0; p < tags.size(); ++p)
    if (auto it = lengths_.find(tags[p]); it != lengths_.end() && it->second.second > 0)
      in.pointSize[p] = it->second.first / it->second.second;
}

// Points and curves embedded in the surface, by projection onto it.
void KernelDomain::addEmbedded(const std::vector<geo::DimTag>& embedded,
                               const geo::SurfaceShape& shape) {
  auto project = [&](Tag t) {
    const double* x = nodes_.xyz(t);
    const Eigen::Vector2d uv = shape.project(geo::Vec3(x[0], x[1], x[2]));
    return pointOf({t, uv[0] * scale_.su, uv[1] * scale_.sv});
  };
  for (const geo::DimTag& e : embedded) {
    const MeshEntity* me = mesh_.find(e.dim, std::abs(e.tag));
    if (!me) continue;
    if (e.dim == 0 && !me->nodeTags.empty()) {
      project(me->nodeTags[0]);
    } else if (e.dim == 1 && !me->blocks.empty()) {
      const ElementBlock& b = me->blocks[0];
      for (size_t i = 0; i < b.size(); ++i) {
        const int a = project(b.nodes[2 * i]), c = project(b.nodes[2 * i + 1]);
        in.embeddedSegments.push_back(a);
        in.embeddedSegments.push_back(c);
        const double l = distance(a, c);
        for (Tag t : {tags[a], tags[c]}) lengths_[t].first += l, ++lengths_[t].second;
      }
    }
  }
}

// The kernel's triangles as the surface's elements: new nodes mapped onto the surface
// (keeping their (u, v)), triangles with two corners on one node dropped.
size_t storeTriangles(Mesh& mesh, int surface, const geo::SurfaceShape& shape, const Scale& k,
                      const KernelDomain& dom, const Tri2DMesh& out, bool flip, Tag& nextNode,
                      Tag& nextElement) {
  MeshEntity& e = mesh.entity(2, surface);
  e.hasParams = true;
  std::vector<Tag> node(out.xy.size() / 2);
  for (size_t i = 0; i < node.size(); ++i) {
    if (i < dom.tags.size()) {
      node[i] = dom.tags[i];
      continue;
    }
    const double uv[2] = {out.xy[2 * i] / k.su, out.xy[2 * i + 1] / k.sv};
    const geo::Vec3 p = shape.point(uv[0], uv[1]);
    e.addNode(nextNode, p.x(), p.y(), p.z(), uv);
    node[i] = nextNode++;
  }
  ElementBlock& b = e.block(kTriangle);
  for (size_t t = 0; t + 2 < out.tris.size(); t += 3) {
    const Tag n0 = node[out.tris[t]], n1 = node[out.tris[t + (flip ? 2 : 1)]],
              n2 = node[out.tris[t + (flip ? 1 : 2)]];
    if (n0 == n1 || n1 == n2 || n0 == n2) continue;
    b.tags.push_back(nextElement++);
    b.nodes.insert(b.nodes.end(), {n0, n1, n2});
  }
  return b.size();
}

// Whether the surface's normal is against du x dv (its triangles, counter-clockwise in
// (u, v), must then be flipped), from the middle of its parameter box.
bool normalAgainstParameters(const geo::SurfaceShape& s) {
  const geo::ParamRange ru = s.rangeU(), rv = s.rangeV();
  for (double f : {0.5, 0.3, 0.7}) {
    const double u = ru.min + f * (ru.max - ru.min), v = rv.min + f * (rv.max - rv.min);
    geo::Vec3 a, b;
    s.tangents(u, v, a, b);
    const double d = a.cross(b).dot(s.normal(u, v));
    if (d != 0) return d < 0;
  }
  return false;
}

// The first fundamental form at a point, kept positive definite at poles.
void firstForm(const geo::SurfaceShape& s, double u, double v, double m[3]) {
  geo::Vec3 a, b;
  s.tangents(u, v, a, b);
  m[0] = a.dot(a), m[1] = a.dot(b), m[2] = b.dot(b);
  const double tr = m[0] + m[2];
  if (m[0] * m[2] - m[1] * m[1] < 1e-8 * tr * tr) m[0] += 1e-4 * tr, m[2] += 1e-4 * tr;
}

}  // namespace

size_t meshCurveImageSurface(SurfaceMeshContext& ctx, int tag) {
  const geo::Kernel& k = ctx.kernel;
  const geo::MeshAttributes& attrs = ctx.attrs;
  Mesh& mesh = ctx.mesh;
  const NodeIndex& nodes = ctx.boundary;
  const SurfaceMeshSettings& settings = ctx.settings;
  const std::unique_ptr<geo::SurfaceShape> shape = k.surfaceShape(tag);
  const Scale scale = parameterScale(*shape);
  KernelDomain dom(k, mesh, nodes, tag, scale);
  dom.addWires();
  std::vector<geo::DimTag> embedded = k.internalEntities(2, tag);
  for (const geo::DimTag& e : attrs.embeddedIn(2, tag))
    if (std::find(embedded.begin(), embedded.end(), e) == embedded.end()) embedded.push_back(e);
  dom.addEmbedded(embedded, *shape);
  dom.setPointSizes();
  const geo::SurfaceAttributes& a = attrs.surface(tag);
  const bool plane = shape->planar();
  Tri2DOptions opt = surfaceKernelOptions(settings, requestedAlgorithm(a, settings), plane,
                                          a.meshSizeFromBoundary);
  if (a.smoothing >= 0) opt.smoothingSteps = std::max(1, a.smoothing);
  // Along a pole, the initial triangulation's edges say nothing of the size (they join
  // points of one node, or the pole to far nodes): the nodes' own sizes are used.
  if (dom.hasPole) opt.sizeFromInitialMesh = false;
  const geo::SurfaceShape& s = *shape;
  // Mesh.MeshSizeFromCurvature: 2 pi / (n kappa), kappa the largest curvature.
  const int perTurn = plane ? 0 : settings.sizeFromCurvature;
  const double hu = 1e-5 * std::max(s.rangeU().max - s.rangeU().min, 1e-12),
               hv = 1e-5 * std::max(s.rangeV().max - s.rangeV().min, 1e-12);
  // As Gmsh, Mesh.MeshSizeMin bounds the size field (here the field and the curvature),
  // not the sizes the boundary mesh gives (a transfinite curve's spacing stays).
  opt.minSize = 0.;
  if (settings.field || perTurn > 0)
    opt.size = [&, perTurn, hu, hv](double x, double y) {
      const double u = x / scale.su, v = y / scale.sv;
      double h = -1;
      if (settings.field) {
        const geo::Vec3 p = s.point(u, v);
        h = settings.field(tag, p.x(), p.y(), p.z());
      }
      if (perTurn > 0)
        if (const double k = maxSurfaceCurvature(s, u, v, hu, hv); k > 0) {
          const double c = 2 * M_PI / (perTurn * k);
          h = h > 0 ? std::min(h, c) : c;
        }
      return h > 0 ? std::max(h, settings.sizeMin) : h;
    };
  opt.inputDistance = [&dom](int i, int j) { return dom.distance(i, j); };
  if (!plane)
    opt.firstForm = [&s, &scale](double x, double y, double m[3]) {
      firstForm(s, x / scale.su, y / scale.sv, m);
      m[0] /= scale.su * scale.su, m[1] /= scale.su * scale.sv, m[2] /= scale.sv * scale.sv;
    };
  const bool aniso = setBackgroundMetric(opt, settings, requestedAlgorithm(a, settings), tag, s,
                                         scale.su, scale.sv);
  Tri2DMesh out;
  try {
    out = aniso ? triangulateInMetric(dom.in, opt) : triangulate2D(dom.in, opt);
  } catch (const Tri2DError& e) {
    throw ScriptError(fmt::format("Surface {}: {}", tag, e.what()));
  }
  const bool flip = normalAgainstParameters(s) != a.reverseMesh;
  return storeTriangles(mesh, tag, s, scale, dom, out, flip, ctx.nextNode, ctx.nextElement);
}

namespace {

// The grid of a transfinite surface: (L + 1) x (H + 1) nodes, side 0 (corner 0 to 1) along
// i, side 1 (corner 1 to 2) along j.
struct TransfiniteGrid {
  int L = 0, H = 0;
  std::vector<Tag> node;  // (i, j) at i * (H + 1) + j
  Tag at(int i, int j) const { return node[size_t(i) * (H + 1) + j]; }
};

// The boundary loop of a transfinite surface from its first corner, in the wire's
// direction or against it so that the corners come in the order given; the indices of
// the corners in it.
std::vector<WireNode> transfiniteLoop(const geo::Kernel& k, const Mesh& mesh,
                                      const KernelDomain& dom, int tag,
                                      const std::vector<int>& givenCorners, int corner[4]) {
  const std::vector<std::vector<int>> wires = k.surfaceWires(tag);
  if (wires.size() != 1)
    throw ScriptError(fmt::format(
        "Surface {}: a transfinite surface needs one curve loop ({} found)", tag, wires.size()));
  std::vector<WireNode> w = dom.wireNodes(wires[0]);
  if (w.size() > 1 && w.front().tag == w.back().tag) w.pop_back();
  for (const WireNode& n : w)
    if (n.degenerateToNext)
      throw ScriptError(fmt::format(
          "Surface {}: transfinite surfaces with a degenerated curve (3 corners) of the {} "
          "kernel are not implemented yet",
          tag, k.kernelName()));
  std::vector<int> points = givenCorners;
  if (points.empty()) {
    if (wires[0].size() != 4)
      throw ScriptError(fmt::format(
          "Surface {}: a transfinite surface of {} curves needs its 4 corners given (3-sided "
          "ones are not implemented yet for the {} kernel)",
          tag, wires[0].size(), k.kernelName()));
    for (int c : wires[0]) points.push_back(k.curveEndPoints(c).first);
  }
  if (points.size() != 4)
    throw ScriptError(fmt::format(
        "Surface {}: transfinite surfaces with {} corners of the {} kernel are not implemented "
        "yet (4 are)",
        tag, points.size(), k.kernelName()));
  std::vector<Tag> cornerNode;
  for (int p : points) {
    const MeshEntity* e = mesh.find(0, p);
    if (!e || e->nodeTags.empty())
      throw ScriptError(fmt::format("Surface {}: transfinite corner {} has no mesh", tag, p));
    cornerNode.push_back(e->nodeTags[0]);
  }
  auto isCorner = [&](Tag t) {
    return std::find(cornerNode.begin(), cornerNode.end(), t) != cornerNode.end();
  };
  // As Gmsh: the loop from the first corner, reversed when the next corner met is not
  // the second one; the corners are then numbered in the order they are met.
  const auto first =
      std::find_if(w.begin(), w.end(), [&](const WireNode& m) { return m.tag == cornerNode[0]; });
  if (first == w.end())
    throw ScriptError(
        fmt::format("Surface {}: transfinite corner {} is not on its boundary", tag, points[0]));
  std::rotate(w.begin(), first, w.end());
  for (size_t i = 1; i < w.size(); ++i)
    if (isCorner(w[i].tag)) {
      if (w[i].tag != cornerNode[1]) std::reverse(w.begin() + 1, w.end());
      break;
    }
  int found = 0;
  for (size_t i = 0; i < w.size(); ++i)
    if (isCorner(w[i].tag)) {
      if (found == 4)
        throw ScriptError(
            fmt::format("Surface {}: its transfinite corners are met more than once", tag));
      corner[found++] = int(i);
    }
  if (found != 4)
    throw ScriptError(
        fmt::format("Surface {}: {} of its transfinite corners are on its boundary", tag, found));
  return w;
}

}  // namespace

// Transfinite Surface on a surface of kernel k with 4 corners, as Gmsh: the interior
// nodes by transfinite interpolation of the boundary nodes' (u, v), the parameters along
// sides 0 and 1 by 3D length; quadrangles when recombined, else two triangles per cell
// along the arrangement's diagonal. Opposite sides must have as many nodes.
size_t meshCurveImageTransfinite(SurfaceMeshContext& ctx, int tag) {
  const geo::Kernel& k = ctx.kernel;
  Mesh& mesh = ctx.mesh;
  const NodeIndex& nodes = ctx.boundary;
  const SurfaceMeshSettings& settings = ctx.settings;
  Tag &nextNode = ctx.nextNode, &nextElement = ctx.nextElement;
  const geo::MeshAttributes& attrs = ctx.attrs;
  const geo::SurfaceAttributes& a = attrs.surface(tag);
  const std::unique_ptr<geo::SurfaceShape> shape = k.surfaceShape(tag);
  const KernelDomain dom(k, mesh, nodes, tag, Scale{});
  int c[4];
  const std::vector<WireNode> w = transfiniteLoop(k, mesh, dom, tag, a.transfinite->corners, c);
  const int n = int(w.size()), L = c[1], H = c[2] - c[1];
  if (c[3] - c[2] != L || n - c[3] != H)
    throw ScriptError(fmt::format(
        "Surface {} is transfinite but its opposite sides have {} and {}, {} and {} nodes", tag,
        L + 1, c[3] - c[2] + 1, H + 1, n - c[3] + 1));
  auto dist = [&](int i, int j) { return nodeDistance(nodes, w[i % n].tag, w[j % n].tag); };
  std::vector<double> li{0.}, lj{0.};
  for (int i = 0; i < L; ++i) li.push_back(li.back() + dist(i, i + 1));
  for (int j = 0; j < H; ++j) lj.push_back(lj.back() + dist(L + j, L + j + 1));
  MeshEntity& e = mesh.entity(2, tag);
  e.hasParams = true;
  TransfiniteGrid g{L, H, std::vector<Tag>(size_t(L + 1) * (H + 1))};
  auto side = [&](int s, int t) -> const WireNode& {  // node t of side s from its start
    const int idx[4] = {t, L + t, 2 * L + H - t, (2 * L + 2 * H - t) % n};
    return w[idx[s]];
  };
  for (int i = 0; i <= L; ++i)
    for (int j = 0; j <= H; ++j) {
      Tag& t = g.node[size_t(i) * (H + 1) + j];
      if (j == 0 || i == L || j == H || i == 0) {
        t = j == 0   ? side(0, i).tag
            : i == L ? side(1, j).tag
            : j == H ? side(2, i).tag
                     : side(3, j).tag;
        continue;
      }
      const double u = li[i] / li[L], v = lj[j] / lj[H];
      double uv[2];
      for (int d = 0; d < 2; ++d) {
        auto q = [d](const WireNode& m) { return d ? m.y : m.x; };
        uv[d] = (1 - u) * q(side(3, j)) + u * q(side(1, j)) + (1 - v) * q(side(0, i)) +
                v * q(side(2, i)) -
                ((1 - u) * (1 - v) * q(w[c[0]]) + u * (1 - v) * q(w[c[1]]) + u * v * q(w[c[2]]) +
                 (1 - u) * v * q(w[c[3]]));
      }
      const geo::Vec3 p = shape->point(uv[0], uv[1]);
      e.addNode(nextNode, p.x(), p.y(), p.z(), uv);
      t = nextNode++;
    }
  // The cells' orientation in (u, v) (side 0 then side 1), against the surface's normal.
  double area2 = 0;
  for (int i = 0; i < 4; ++i) {
    const WireNode &p = w[c[i]], &q = w[c[(i + 1) % 4]];
    area2 += p.x * q.y - q.x * p.y;
  }
  const bool flip = ((area2 < 0) != normalAgainstParameters(*shape)) != a.reverseMesh;
  const bool quads = a.recombine || settings.recombineAll;
  const std::string& arr = a.transfinite->arrangement;
  const int arrangement = arr == "Right"                                  ? 1
                          : arr == "Alternate" || arr == "AlternateRight" ? 2
                          : arr == "AlternateLeft"                        ? -2
                                                                          : -1;
  size_t made = 0;
  auto add = [&](int type, std::vector<Tag> v) {
    if (flip) std::reverse(v.begin() + 1, v.end());
    ElementBlock& b = e.block(type);
    b.tags.push_back(nextElement++);
    b.nodes.insert(b.nodes.end(), v.begin(), v.end());
    ++made;
  };
  for (int i = 0; i < L; ++i)
    for (int j = 0; j < H; ++j) {
      const Tag v1 = g.at(i, j), v2 = g.at(i + 1, j), v3 = g.at(i + 1, j + 1), v4 = g.at(i, j + 1);
      const bool odd = (i + j) % 2 == 1;
      if (quads) {
        add(3, {v1, v2, v3, v4});
      } else if (arrangement == 1 || (arrangement == 2 && odd) || (arrangement == -2 && !odd)) {
        add(kTriangle, {v1, v2, v3});
        add(kTriangle, {v3, v4, v1});
      } else {
        add(kTriangle, {v1, v2, v4});
        add(kTriangle, {v4, v2, v3});
      }
    }
  return made;
}

}  // namespace geovm::mesh
