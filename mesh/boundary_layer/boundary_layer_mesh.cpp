// 2D boundary layers in a plane surface (see boundary_layer_mesh.h): columns, elements, the overlap
// filter and the remeshing of the rest of the surface.
#include "mesh/boundary_layer/boundary_layer_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <unordered_map>

#include "common/numerics/predicates.h"
#include "common/source_loc.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct V2 {
  double x = 0, y = 0;
  V2 operator+(V2 o) const { return {x + o.x, y + o.y}; }
  V2 operator-(V2 o) const { return {x - o.x, y - o.y}; }
  V2 operator*(double s) const { return {x * s, y * s}; }
  double dot(V2 o) const { return x * o.x + y * o.y; }
  double norm() const { return std::hypot(x, y); }
  V2 unit() const {
    const double n = norm();
    return n > 0 ? V2{x / n, y / n} : *this;
  }
};

using Edge = std::pair<int, int>;  // points, smaller first
Edge key(int a, int b) { return a < b ? Edge{a, b} : Edge{b, a}; }

// A column of layer nodes grown from a boundary point along a direction.
struct Column {
  int base;
  V2 dir;                  // unit
  std::vector<int> nodes;  // from the wall outwards
};

// A layer element (3 or 4 points) in its column of elements, at layer `layer`.
struct Element {
  int n;
  int v[4];
  int layer;
  int column;
};

class LayerBuilder {
 public:
  LayerBuilder(const BoundaryLayerDomain& dom, Log& log) : dom_(dom), log_(log), xy_(dom.in.xy) {
    for (size_t p = 0; p < dom.tags.size(); ++p) pointOf_[dom.tags[p]] = int(p);
    for (int t : dom.kernel.entityTags(0))
      if (const MeshEntity* e = dom.mesh.find(0, t); e && !e->nodeTags.empty())
        modelPoint_[e->nodeTags[0]] = t;
  }

  void build(const BoundaryLayerSpec& bl, const std::vector<int>& blCurves,
             const std::vector<int>& initialTris);
  void filterOverlaps();
  BoundaryLayerResult remesh(const Tri2DOptions& opt);

 private:
  const BoundaryLayerDomain& dom_;
  Log& log_;
  std::vector<double> xy_;  // the domain's points, then layer nodes
  std::unordered_map<Tag, int> pointOf_;
  std::unordered_map<Tag, int> modelPoint_;  // node -> model point tag
  std::vector<Column> columns_;
  std::vector<Element> elems_;
  std::vector<std::vector<int>> elemColumns_;  // elements of each column, layer by layer
  std::vector<bool> quadsKept_;                // per element column: Quads = 1
  std::vector<bool> kept_;

  // Per field being built.
  std::map<Edge, std::vector<V2>> normals_;
  std::map<Edge, Edge> oriented_;               // edge -> its chain direction
  std::map<int, std::vector<int>> neighbours_;  // along layer edges
  std::map<int, std::vector<int>> tangents_;    // point -> next node on a non-layer curve
  std::map<int, int> tangentCurve_;             // point -> that curve (signed: from the point)
  std::map<int, std::vector<int>> columnsAt_;

  V2 p(int i) const { return {xy_[2 * i], xy_[2 * i + 1]}; }
  int point(Tag t) const {
    auto it = pointOf_.find(t);
    if (it == pointOf_.end())
      throw ScriptError(fmt::format(
          "Surface {}: node {} of a boundary layer curve is not on the surface", dom_.surface, t));
    return it->second;
  }
  int addNode(V2 q) {
    xy_.push_back(q.x);
    xy_.push_back(q.y);
    return int(xy_.size() / 2 - 1);
  }
  int modelPointOf(int v) const {
    auto it = modelPoint_.find(dom_.tags[v]);
    return it == modelPoint_.end() ? 0 : it->second;
  }

  void collectEdges(const BoundaryLayerSpec& bl, const std::vector<int>& blCurves);
  void collectNormals(const std::vector<int>& tris);
  std::vector<V2> directions(const BoundaryLayerSpec& bl, int v, bool& fan);
  void grow(const BoundaryLayerSpec& bl, int v, V2 dir);
  void endColumn(int v);
  int bestColumn(int v, V2 n) const;
  void addElement(std::vector<int>& col, std::initializer_list<int> vs, int layer);
  void edgeElements(int a, int b, V2 n, bool quads);
  void fanElements(int v, bool quads);
};

// The layer curves' edges (chains of points), the neighbours of each layer point, and
// the first segment of each other curve of the surface at its ends.
void LayerBuilder::collectEdges(const BoundaryLayerSpec& bl, const std::vector<int>& blCurves) {
  // As Gmsh: the embedded curves first, then the boundary's.
  std::vector<int> curves;
  for (const geo::DimTag& d : dom_.attrs.embeddedIn(2, dom_.surface))
    if (d.dim == 1) curves.push_back(std::abs(d.tag));
  for (int c : surfaceCurves(dom_.kernel, dom_.surface)) curves.push_back(std::abs(c));
  for (int c : curves) {
    std::vector<Tag> chain = curveChain(dom_.kernel, dom_.mesh, c);
    if (chain.size() < 2) continue;
    std::vector<int> pts;
    for (Tag t : chain) pts.push_back(point(t));
    if (std::find(blCurves.begin(), blCurves.end(), c) == blCurves.end()) {
      if (bl.isCurve(c)) continue;
      tangents_[pts.front()].push_back(pts[1]);
      tangentCurve_[pts.front()] = c;
      tangents_[pts.back()].push_back(pts[pts.size() - 2]);
      tangentCurve_[pts.back()] = -c;
      continue;
    }
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
      const int a = pts[i], b = pts[i + 1];
      if (a == b || oriented_.count(key(a, b))) continue;
      oriented_[key(a, b)] = {a, b};
      neighbours_[a].push_back(b);
      neighbours_[b].push_back(a);
    }
  }
}

// The interior normals of the layer edges, from the triangles beside them (two for an
// embedded curve: its left one first, along the curve).
void LayerBuilder::collectNormals(const std::vector<int>& tris) {
  for (size_t t = 0; t + 2 < tris.size(); t += 3)
    for (int i = 0; i < 3; ++i) {
      const int a = tris[t + i], b = tris[t + (i + 1) % 3], c = tris[t + (i + 2) % 3];
      auto it = oriented_.find(key(a, b));
      if (it == oriented_.end()) continue;
      const V2 d = p(a) - p(b), h = p(c) - (p(a) + p(b)) * 0.5;
      V2 n = V2{d.y, -d.x}.unit();
      if (n.dot(h) < 0) n = n * -1.;
      std::vector<V2>& ns = normals_[it->first];
      ns.push_back(n);
      if (ns.size() == 2) {
        const auto [u, w] = it->second;
        const V2 left = V2{-(p(w).y - p(u).y), p(w).x - p(u).x};
        if (ns[0].dot(left) < 0) std::swap(ns[0], ns[1]);
      }
    }
}

// Directions from the arc [amin, amax]: n + 2 of them, ends included.
void fanDirections(double amin, double amax, int n, std::vector<V2>& out) {
  for (int i = -1; i <= n; ++i) {
    const double t = double(i + 1) / (n + 1), a = t * amax + (1 - t) * amin;
    out.push_back({std::cos(a), std::sin(a)});
  }
}

// The directions of the columns at layer point v (Gmsh's rules: bisectors scaled by
// 1 / cos(theta / 2) between two edges, a fan at a fan point, two columns at a point
// where three layer edges meet, both sides' normals at the free end of an embedded curve).
std::vector<V2> LayerBuilder::directions(const BoundaryLayerSpec& bl, int v, bool& fan) {
  std::vector<V2> dirs;
  const std::vector<int>& nb = neighbours_[v];
  const int mp = modelPointOf(v);
  fan = mp && bl.isFanPoint(mp);
  const int fanSize = fan ? bl.fanSize(mp) : 0;
  auto normalsOf = [&](int w) { return normals_[key(v, w)]; };
  if (nb.size() == 2) {
    const std::vector<V2> n1 = normalsOf(nb[0]), n2 = normalsOf(nb[1]);
    if (n1.size() != n2.size()) return dirs;
    for (size_t s = 0; s < n1.size(); ++s) {
      if (!fan) {
        const double theta = std::acos(std::min(1.0, std::abs(n1[s].dot(n2[s]))));
        dirs.push_back((n1[s] * 1.01 + n2[s]).unit() * std::abs(1 / std::cos(theta / 2)));
        continue;
      }
      const double a1 = std::atan2(n1[s].y, n1[s].x), a2 = std::atan2(n2[s].y, n2[s].x);
      double amax = std::max(a1, a2), amin = std::min(a1, a2);
      if (amax - amin >= kPi) std::tie(amin, amax) = std::pair{amax, amin + 2 * kPi};
      fanDirections(amin, amax, int(std::abs(amax - amin) / kPi * fanSize + 0.5), dirs);
    }
  } else if (nb.size() == 3) {
    std::vector<V2> n[3] = {normalsOf(nb[0]), normalsOf(nb[1]), normalsOf(nb[2])};
    int two = -1;
    for (int i = 0; i < 3; ++i)
      if (n[i].size() == 2 && two < 0) two = i;
    if (two < 0) {
      log_.error("Impossible boundary layer configuration");
      return dirs;
    }
    const std::vector<V2>& a = n[two];
    const std::vector<V2>& b = n[(two + 1) % 3];
    const std::vector<V2>& c = n[(two + 2) % 3];
    if (b.empty() || c.empty()) return dirs;
    const bool straight = a[0].dot(b[0]) > a[0].dot(c[0]);
    dirs.push_back((a[straight ? 0 : 1] * 1.01 + b[0]).unit());
    dirs.push_back((a[straight ? 1 : 0] * 1.01 + c[0]).unit());
  } else if (nb.size() == 1) {
    const std::vector<V2> n1 = normalsOf(nb[0]);
    if (n1.size() == 1) {
      endColumn(v);
    } else if (n1.size() == 2) {
      const V2 out = p(v) - p(nb[0]);
      const double a1 = std::atan2(n1[0].y, n1[0].x), a2 = std::atan2(n1[1].y, n1[1].x),
                   a3 = std::atan2(out.y, out.x);
      double amax = std::max(a1, a2), amin = std::min(a1, a2);
      if (a3 > amax) std::tie(amin, amax) = std::pair{amax, amin + 2 * kPi};
      if (a3 < amin) std::tie(amin, amax) = std::pair{amax - 2 * kPi, amin};
      const int n = int(std::abs(amax - amin) / kPi * fanSize + 0.5);
      fanDirections(amin, amax, fan ? n : 0, dirs);
    }
  }
  return dirs;
}

// The end of an open layer: the nodes of the other curve there make its column.
void LayerBuilder::endColumn(int v) {
  auto it = tangents_.find(v);
  if (it == tangents_.end() || it->second.size() != 1) {
    log_.errorf("Impossible BL Configuration -- One Edge -- Tscp.size() = {}",
                it == tangents_.end() ? 0 : it->second.size());
    return;
  }
  const int c = tangentCurve_[v];
  std::vector<Tag> chain = curveChain(dom_.kernel, dom_.mesh, c);
  Column col{v, (p(point(chain.back())) - p(v)).unit(), {}};
  for (size_t i = 1; i + 1 < chain.size(); ++i) col.nodes.push_back(point(chain[i]));
  columnsAt_[v].push_back(int(columns_.size()));
  columns_.push_back(std::move(col));
}

// A column from v along dir: heights h, h (1 + r), h (1 + r + r^2), ... up to Thickness
// (or the beta law's NbLayers heights).
void LayerBuilder::grow(const BoundaryLayerSpec& bl, int v, V2 dir) {
  Column col{v, dir.unit(), {}};
  // Gmsh 4.8 starts every column at Size (SizesList does not change them).
  const double h = bl.size;
  const V2 base = p(v);
  // More layers than this is a mistake in the field's numbers, not a boundary layer (the
  // overlap filter below is quadratic in the elements): Gmsh 4.8.4 runs on for ever.
  constexpr int kMaxLayers = 10000;
  if (bl.betaLaw && bl.nbLayers > kMaxLayers)
    throw ScriptError(fmt::format("BoundaryLayer field {}: NbLayers = {} (at most {})", bl.tag,
                                  bl.nbLayers, kMaxLayers));
  if (bl.betaLaw) {
    const double zlog = std::log((1 + bl.beta) / (bl.beta - 1));
    std::vector<double> t(std::max(0, bl.nbLayers));
    for (int i = 0; i < bl.nbLayers; ++i) {
      const double power = std::exp(zlog * (1. - double(i + 1) / bl.nbLayers));
      t[i] = 1 + bl.beta * (1 - power) / (1 + power);
    }
    // Gmsh 4.8 prints the law's heights for each column, on standard output.
    std::string line = "T = ";
    for (double x : t) line += fmt::format("{:12.5E} ", x);
    log_.direct(line);
    for (int i = 0; i < bl.nbLayers; ++i)
      col.nodes.push_back(addNode(base + dir * (h * t[i] / t[0])));
  } else if (h > 0) {
    for (double L = h; L <= bl.thickness;) {
      if (col.nodes.size() == size_t(kMaxLayers))
        throw ScriptError(fmt::format(
            "BoundaryLayer field {}: Thickness {:g} from Size {:g} with Ratio {:g} needs more "
            "than {} layers",
            bl.tag, bl.thickness, h, bl.ratio, kMaxLayers));
      col.nodes.push_back(addNode(base + dir * L));
      L += h * std::pow(bl.ratio, double(col.nodes.size()));
    }
  }
  columnsAt_[v].push_back(int(columns_.size()));
  columns_.push_back(std::move(col));
}

// The column at v facing direction n best (-1: none).
int LayerBuilder::bestColumn(int v, V2 n) const {
  auto it = columnsAt_.find(v);
  if (it == columnsAt_.end()) return -1;
  int best = -1;
  double d = -2;
  for (int c : it->second)
    if (const double x = columns_[c].dir.dot(n); x > d) d = x, best = c;
  return best;
}

void LayerBuilder::addElement(std::vector<int>& col, std::initializer_list<int> vs, int layer) {
  Element e{int(vs.size()), {-1, -1, -1, -1}, layer, int(elemColumns_.size())};
  std::copy(vs.begin(), vs.end(), e.v);
  // Counter-clockwise in (u, v).
  double a2 = 0;
  for (int i = 0; i < e.n; ++i) {
    const V2 q = p(e.v[i]), r = p(e.v[(i + 1) % e.n]);
    a2 += q.x * r.y - r.x * q.y;
  }
  if (a2 < 0) std::reverse(e.v, e.v + e.n);
  col.push_back(int(elems_.size()));
  elems_.push_back(e);
}

// The quadrangles over layer edge (a, b) on its side of normal n, up to the shorter of the
// two columns, and a triangle to the longer one's next node.
void LayerBuilder::edgeElements(int a, int b, V2 n, bool quads) {
  const int ca = bestColumn(a, n), cb = bestColumn(b, n);
  if (ca < 0 || cb < 0) return;
  const std::vector<int>& c1 = columns_[ca].nodes;
  const std::vector<int>& c2 = columns_[cb].nodes;
  const size_t N = std::min(c1.size(), c2.size());
  if (!N) return;
  std::vector<int> col;
  for (size_t l = 0; l < N; ++l)
    addElement(col, {l ? c1[l - 1] : a, c1[l], c2[l], l ? c2[l - 1] : b}, int(l));
  if (c1.size() != c2.size())
    addElement(col, {c1[N - 1], c2[N - 1], c1.size() > N ? c1[N] : c2[N]}, int(N));
  elemColumns_.push_back(std::move(col));
  quadsKept_.push_back(quads);
}

// The fan at v: between consecutive columns, a triangle at the wall then quadrangles.
void LayerBuilder::fanElements(int v, bool quads) {
  const std::vector<int>& cs = columnsAt_[v];
  for (size_t i = 0; i + 1 < cs.size(); ++i) {
    const std::vector<int>& c1 = columns_[cs[i]].nodes;
    const std::vector<int>& c2 = columns_[cs[i + 1]].nodes;
    const size_t N = std::min(c1.size(), c2.size());
    if (!N) continue;
    std::vector<int> col;
    addElement(col, {v, c2[0], c1[0]}, 0);
    for (size_t l = 1; l < N; ++l) addElement(col, {c1[l - 1], c2[l - 1], c2[l], c1[l]}, int(l));
    elemColumns_.push_back(std::move(col));
    quadsKept_.push_back(quads);
  }
}

void LayerBuilder::build(const BoundaryLayerSpec& bl, const std::vector<int>& blCurves,
                         const std::vector<int>& initialTris) {
  normals_.clear(), oriented_.clear(), neighbours_.clear(), tangents_.clear(),
      tangentCurve_.clear();
  columnsAt_.clear();
  collectEdges(bl, blCurves);
  collectNormals(initialTris);
  std::vector<int> fans;
  for (const auto& [v, nb] : neighbours_) {
    bool fan = false;
    for (V2 d : directions(bl, v, fan)) grow(bl, v, d);
    if (fan) fans.push_back(v);
  }
  for (const auto& [e, ab] : oriented_)
    for (V2 n : normals_[e]) edgeElements(ab.first, ab.second, n, bl.quads);
  for (int v : fans) fanElements(v, bl.quads);
}

// Segments [a, b] and [c, d] cross (sharing no end point). As Gmsh, a point on a line
// counts on its positive side: collinear segments never cross.
bool crosses(const double* a, const double* b, const double* c, const double* d) {
  auto sign = [](double x) { return x >= 0 ? 1 : -1; };
  return sign(numerics::orient2d(a, b, c)) * sign(numerics::orient2d(a, b, d)) <= 0 &&
         sign(numerics::orient2d(c, d, a)) * sign(numerics::orient2d(c, d, b)) <= 0;
}

struct Box {
  double x0, y0, x1, y1;
  bool meets(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
};

// Removes the layer elements that overlap the curves or the elements kept before them
// (layer by layer), then in each column what lies above its first removed element (the
// first element stays, as Gmsh).
void LayerBuilder::filterOverlaps() {
  std::vector<std::array<int, 2>> lines;
  for (size_t i = 0; i + 1 < dom_.in.segments.size(); i += 2)
    lines.push_back({dom_.in.segments[i], dom_.in.segments[i + 1]});
  for (size_t i = 0; i + 1 < dom_.in.embeddedSegments.size(); i += 2)
    lines.push_back({dom_.in.embeddedSegments[i], dom_.in.embeddedSegments[i + 1]});
  auto boxOf = [&](const int* v, int n) {
    Box b{1e300, 1e300, -1e300, -1e300};
    for (int i = 0; i < n; ++i) {
      const V2 q = p(v[i]);
      b = {std::min(b.x0, q.x), std::min(b.y0, q.y), std::max(b.x1, q.x), std::max(b.y1, q.y)};
    }
    return b;
  };
  // What the elements are tested against: the lines (column -1) and the kept elements.
  struct Item {
    Box box;
    int n;
    const int* v;
    int column;
  };
  std::vector<Item> items;
  for (const auto& l : lines) items.push_back({boxOf(l.data(), 2), 2, l.data(), -1});
  std::vector<int> order(elems_.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return elems_[a].layer < elems_[b].layer; });
  std::vector<bool> free(elems_.size(), false);
  for (int i : order) {
    const Element& e = elems_[i];
    const Box b = boxOf(e.v, e.n);
    bool overlap = false;
    for (size_t k = 0; k < items.size() && !overlap; ++k) {
      const Item& it = items[k];
      if (it.column == e.column || !b.meets(it.box)) continue;
      for (int x = 0; x < e.n && !overlap; ++x)
        for (int y = 0; y < (it.n == 2 ? 1 : it.n) && !overlap; ++y) {
          const int a0 = e.v[x], a1 = e.v[(x + 1) % e.n], b0 = it.v[y], b1 = it.v[(y + 1) % it.n];
          if (a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1) continue;
          overlap = crosses(&xy_[2 * a0], &xy_[2 * a1], &xy_[2 * b0], &xy_[2 * b1]);
        }
    }
    if (!overlap) {
      free[i] = true;
      items.push_back({b, e.n, e.v, e.column});
    }
  }
  kept_.assign(elems_.size(), false);
  for (const std::vector<int>& col : elemColumns_) {
    size_t keep = 0;
    while (keep < col.size() && free[col[keep]]) ++keep;
    for (size_t i = 0; i < std::max<size_t>(keep, 1) && i < col.size(); ++i) kept_[col[i]] = true;
  }
}

// The rest of the surface: the kernel meshes the region bounded by the edges used once by
// the curves' segments and the layer elements (the layer's front and the curves it does
// not cover); the result gathers the layer's elements and the kernel's triangles.
BoundaryLayerResult LayerBuilder::remesh(const Tri2DOptions& opt) {
  std::map<Edge, int> uses;
  std::set<Edge> embeddedLines;
  const std::vector<int>& segs = dom_.in.segments;
  const std::vector<int>& emb = dom_.in.embeddedSegments;
  for (size_t i = 0; i + 1 < segs.size(); i += 2) ++uses[key(segs[i], segs[i + 1])];
  for (size_t i = 0; i + 1 < emb.size(); i += 2) {
    ++uses[key(emb[i], emb[i + 1])];
    embeddedLines.insert(key(emb[i], emb[i + 1]));
  }
  for (size_t i = 0; i < elems_.size(); ++i)
    if (kept_[i])
      for (int k = 0; k < elems_[i].n; ++k)
        ++uses[key(elems_[i].v[k], elems_[i].v[(k + 1) % elems_[i].n])];
  const int n0 = int(dom_.tags.size());
  std::vector<bool> onSegment(n0, false);
  for (int v : segs) onSegment[v] = true;
  for (int v : emb) onSegment[v] = true;
  // The kernel's input: the points of the remaining edges and the embedded points.
  Tri2DInput in;
  std::vector<int> global, local(xy_.size() / 2, -1);
  auto use = [&](int v) {
    if (local[v] < 0) {
      local[v] = int(global.size());
      global.push_back(v);
      in.xy.push_back(xy_[2 * v]);
      in.xy.push_back(xy_[2 * v + 1]);
      in.pointSize.push_back(v < n0 && v < int(dom_.in.pointSize.size()) ? dom_.in.pointSize[v]
                                                                         : 0.);
    }
    return local[v];
  };
  for (const auto& [e, n] : uses) {
    if (n != 1) continue;
    std::vector<int>& out = embeddedLines.count(e) ? in.embeddedSegments : in.segments;
    out.push_back(use(e.first));
    out.push_back(use(e.second));
  }
  for (int v = 0; v < n0; ++v)
    if (!onSegment[v]) use(v);
  const Tri2DMesh rest = triangulate2D(in, opt);

  // Layer nodes of no kept element are dropped.
  const int nl0 = int(xy_.size() / 2);
  std::vector<int> renum(nl0, -1);
  for (int v = 0; v < n0; ++v) renum[v] = v;
  BoundaryLayerResult r;
  r.mesh.xy.assign(xy_.begin(), xy_.begin() + 2 * n0);
  auto keepNode = [&](int v) {
    if (renum[v] < 0) {
      renum[v] = int(r.mesh.xy.size() / 2);
      r.mesh.xy.push_back(xy_[2 * v]);
      r.mesh.xy.push_back(xy_[2 * v + 1]);
    }
  };
  for (size_t i = 0; i < elems_.size(); ++i)
    if (kept_[i])
      for (int k = 0; k < elems_[i].n; ++k) keepNode(elems_[i].v[k]);
  for (int v : global) keepNode(v);
  for (int& v : global) v = renum[v];
  for (Element& e : elems_)
    for (int k = 0; k < e.n; ++k) e.v[k] = std::max(-1, renum[e.v[k]]);
  const int nk = int(global.size()), nl = int(r.mesh.xy.size() / 2);
  r.mesh.xy.insert(r.mesh.xy.end(), rest.xy.begin() + 2 * nk, rest.xy.end());
  r.mesh.hitPointLimit = rest.hitPointLimit;
  r.mesh.rejectedPoints = rest.rejectedPoints;
  for (int k = 0; k < 3; ++k) r.mesh.seconds[k] = rest.seconds[k];
  for (size_t i = 0; i < elems_.size(); ++i) {
    if (!kept_[i]) continue;
    const Element& e = elems_[i];
    if (e.n == 3) {
      r.mesh.tris.insert(r.mesh.tris.end(), {e.v[0], e.v[1], e.v[2]});
    } else if (quadsKept_[e.column]) {
      r.quads.insert(r.quads.end(), e.v, e.v + 4);
    } else {
      r.mesh.tris.insert(r.mesh.tris.end(), {e.v[0], e.v[1], e.v[2], e.v[0], e.v[2], e.v[3]});
    }
  }
  for (int t : rest.tris) r.mesh.tris.push_back(t < nk ? global[t] : nl + (t - nk));
  r.columns = columns_.size();
  r.layerNodes = size_t(nl - n0);
  return r;
}

}  // namespace

std::vector<int> surfaceLayerCurves(const geo::Kernel& k, const geo::MeshAttributes& attrs,
                                    const std::vector<BoundaryLayerSpec>& layers, int surface,
                                    Log& log) {
  std::vector<int> out;
  for (const BoundaryLayerSpec& bl : layers) {
    std::vector<int> twoSided;
    for (int c : boundaryLayerCurves(k, attrs, bl, surface, &twoSided)) out.push_back(c);
    for (int c : twoSided)
      log.errorf("Only 2D Boundary Layers are supported (curve {} is adjacent to several surfaces)",
                 c);
  }
  return out;
}

BoundaryLayerResult meshWithBoundaryLayers(const BoundaryLayerDomain& dom,
                                           const std::vector<BoundaryLayerSpec>& layers,
                                           const Tri2DOptions& opt, Log& log) {
  Tri2DOptions initial = opt;
  initial.refine = false;
  const Tri2DMesh first = triangulate2D(dom.in, initial);
  LayerBuilder b(dom, log);
  for (const BoundaryLayerSpec& bl : layers) {
    std::vector<int> twoSided;
    const std::vector<int> curves =
        boundaryLayerCurves(dom.kernel, dom.attrs, bl, dom.surface, &twoSided);
    if (!curves.empty()) b.build(bl, curves, first.tris);
  }
  b.filterOverlaps();
  // As Gmsh 4.8, MeshAdapt (which refines before the layer is built) leaves the rest of
  // the surface as the constrained triangulation of the layer's front.
  Tri2DOptions rest = opt;
  if (opt.algorithm == Tri2DAlgorithm::MeshAdapt) rest.refine = false;
  return b.remesh(rest);
}

}  // namespace geovm::mesh
