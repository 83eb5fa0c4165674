// Vector output (SVG, PDF, EPS): every face, segment and point becomes one Cairo path,
// drawn back to front. A face is one path, filled when faces are shown and stroked where
// its edges are; a quadrangle's two triangles (one group) are one path. What a z-buffer
// of the faces shows hidden is left out (Visibility, raster.cpp). The order of the
// visible faces comes from a BSP tree of their planes, so faces that cross are split
// along the crossing (the pieces keep the original edges' strokes). The tree is bounded:
// 200 levels (deeper, by mean depth) and as many splits as faces (at least 4,000; past
// that, crossing faces go whole to one side). 94,000 faces of a sphere crossing a box:
// 7,200 splits, +0.17 s and +12 MB over the mean-depth order. Segments and points follow
// by depth.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "post/render/render_internal.h"

namespace geovm::post::render {
namespace {

constexpr size_t kMinSplits = 4000;  // the least budget of splits

// A convex polygon in picture space (pixels, depth) with its style; edge[i] tells whether
// the side from v[i] to v[i + 1] is stroked.
struct Poly {
  std::vector<std::array<float, 3>> v;
  std::vector<uint8_t> edge;
  uint32_t fill = 0, stroke = 0;
  bool filled = false;
  float key() const {
    float k = 0;
    for (const auto& p : v) k += p[2];
    return k / float(v.size());
  }
};

uint32_t average(const uint32_t* c) {
  return pack((red(c[0]) + red(c[1]) + red(c[2])) / 3,
              (green(c[0]) + green(c[1]) + green(c[2])) / 3,
              (blue(c[0]) + blue(c[1]) + blue(c[2])) / 3, alpha(c[0]));
}

// Face starting at triangle i (two triangles of one group sharing their first corner
// make a quadrangle 0 1 2 3 with edges 0-1, 1-2, 2-3, 3-0).
Poly makePoly(const Scene& scene, const Camera& cam, const RenderSettings& s, size_t i, int count) {
  const Tri& t = scene.tris[i];
  Poly p;
  p.v.resize(count == 2 ? 4 : 3);
  for (int k = 0; k < 3; ++k) cam.project(t.p[k], p.v[size_t(k)].data());
  uint8_t edges = t.edges;
  if (count == 2) {
    const Tri& u = scene.tris[i + 1];
    cam.project(u.p[2], p.v[3].data());
    edges = uint8_t((t.edges & 3) | (u.edges & 6) << 1);
  }
  for (size_t k = 0; k < p.v.size(); ++k) p.edge.push_back(edges >> k & 1);
  p.filled = t.filled;
  p.stroke = t.edgeColor;
  p.fill = average(t.c);
  if (t.lit && t.filled) {
    double n[3];
    faceNormal(t, cam, n);
    p.fill = shade(p.fill, n, s.light);
  }
  return p;
}

void drawPoly(cairo_t* cr, const Poly& p, const RenderSettings& s) {
  const size_t n = p.v.size();
  bool all = true, any = false;
  for (uint8_t e : p.edge) all = all && e, any = any || e;
  cairo_move_to(cr, p.v[0][0], p.v[0][1]);
  for (size_t k = 1; k < n; ++k) cairo_line_to(cr, p.v[k][0], p.v[k][1]);
  cairo_close_path(cr);
  if (p.filled) {
    setColor(cr, p.fill);
    cairo_fill_preserve(cr);
    if (all) {
      setColor(cr, p.stroke);
      cairo_stroke(cr);
      return;
    }
    // Without outline, a hairline of the fill colour hides the seams between faces.
    cairo_set_line_width(cr, 0.5);
    cairo_stroke(cr);
    cairo_set_line_width(cr, s.edgeWidth);
  } else if (all) {
    setColor(cr, p.stroke);
    cairo_stroke(cr);
    return;
  } else {
    cairo_new_path(cr);
  }
  if (!any) return;
  setColor(cr, p.stroke);
  for (size_t k = 0; k < n; ++k)
    if (p.edge[k]) {
      cairo_move_to(cr, p.v[k][0], p.v[k][1]);
      cairo_line_to(cr, p.v[(k + 1) % n][0], p.v[(k + 1) % n][1]);
    }
  cairo_stroke(cr);
}

// ---- the BSP tree ------------------------------------------------------------------

struct Plane {
  double n[3], d;
  double dist(const std::array<float, 3>& p) const {
    return n[0] * p[0] + n[1] * p[1] + n[2] * p[2] + d;
  }
};

// The plane of a polygon (its first three corners), normalised; false when degenerate.
bool planeOf(const Poly& p, Plane& pl) {
  const auto &a = p.v[0], &b = p.v[1], &c = p.v[2];
  double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
         w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  pl.n[0] = u[1] * w[2] - u[2] * w[1];
  pl.n[1] = u[2] * w[0] - u[0] * w[2];
  pl.n[2] = u[0] * w[1] - u[1] * w[0];
  double l = std::sqrt(pl.n[0] * pl.n[0] + pl.n[1] * pl.n[1] + pl.n[2] * pl.n[2]);
  if (l < 1e-12) return false;
  for (double& x : pl.n) x /= l;
  pl.d = -(pl.n[0] * a[0] + pl.n[1] * a[1] + pl.n[2] * a[2]);
  return true;
}

// Splits p by the plane into its front (dist > 0) and back parts; the new sides along
// the plane are not stroked.
void split(const Poly& p, const Plane& pl, double eps, Poly& front, Poly& back) {
  front = back = p;
  front.v.clear(), front.edge.clear(), back.v.clear(), back.edge.clear();
  const size_t n = p.v.size();
  for (size_t i = 0; i < n; ++i) {
    const auto &a = p.v[i], &b = p.v[(i + 1) % n];
    double da = pl.dist(a), db = pl.dist(b);
    int sa = da > eps ? 1 : da < -eps ? -1 : 0, sb = db > eps ? 1 : db < -eps ? -1 : 0;
    if (sa >= 0) front.v.push_back(a), front.edge.push_back(sb >= 0 ? p.edge[i] : p.edge[i]);
    if (sa <= 0) back.v.push_back(a), back.edge.push_back(p.edge[i]);
    if (sa * sb < 0) {
      double t = da / (da - db);
      std::array<float, 3> m;
      for (int k = 0; k < 3; ++k)
        m[size_t(k)] = float(a[size_t(k)] + t * (b[size_t(k)] - a[size_t(k)]));
      // The side a-m keeps a-b's stroke; the piece then runs along the plane (unstroked)
      // and resumes with m-b's stroke on the other part.
      if (sa > 0) {
        front.v.push_back(m), front.edge.push_back(0);
        back.v.push_back(m), back.edge.push_back(p.edge[i]);
      } else {
        back.v.push_back(m), back.edge.push_back(0);
        front.v.push_back(m), front.edge.push_back(p.edge[i]);
      }
    } else if (sa == 0 && sb != 0) {
      // a on the plane: the side a-b belongs to b's part only.
      if (sb > 0)
        back.edge.back() = 0;
      else
        front.edge.back() = 0;
    }
  }
}

struct Node {
  Plane plane;
  std::vector<Poly> here;
  std::unique_ptr<Node> front, back;
};

// Builds the tree of `polys` (the first polygon's plane at each node; pieces of crossing
// polygons go to both sides).
// `splits` is what is left of the budget of splits: past it, a crossing polygon goes
// whole to the side of its centre (the tree stays bounded on meshes whose faces cross a
// lot; the order is then approximate there, as the mean-depth order).
std::unique_ptr<Node> build(std::vector<Poly> polys, double eps, int depth, size_t& splits) {
  if (polys.empty()) return nullptr;
  auto node = std::make_unique<Node>();
  size_t root = 0;
  while (root < polys.size() && !planeOf(polys[root], node->plane)) ++root;
  if (root == polys.size() || depth > 200) {  // all degenerate, or too deep: by depth
    std::stable_sort(polys.begin(), polys.end(),
                     [](const Poly& a, const Poly& b) { return a.key() < b.key(); });
    node->here = std::move(polys);
    node->plane = {{0, 0, 1}, 0};
    return node;
  }
  std::vector<Poly> front, back;
  for (size_t i = 0; i < polys.size(); ++i) {
    Poly& p = polys[i];
    if (i == root) {
      node->here.push_back(std::move(p));
      continue;
    }
    int pos = 0, neg = 0;
    for (const auto& v : p.v) {
      double d = node->plane.dist(v);
      pos += d > eps, neg += d < -eps;
    }
    if (!pos && !neg) {
      node->here.push_back(std::move(p));
    } else if (!neg) {
      front.push_back(std::move(p));
    } else if (!pos) {
      back.push_back(std::move(p));
    } else if (splits == 0) {
      std::array<float, 3> c = {0, 0, 0};
      for (const auto& v : p.v)
        for (int k = 0; k < 3; ++k) c[size_t(k)] += v[size_t(k)] / float(p.v.size());
      (node->plane.dist(c) >= 0 ? front : back).push_back(std::move(p));
    } else {
      --splits;
      Poly f, b;
      split(p, node->plane, eps, f, b);
      if (f.v.size() >= 3) front.push_back(std::move(f));
      if (b.v.size() >= 3) back.push_back(std::move(b));
    }
  }
  std::vector<Poly>().swap(polys);  // moved from: free it before going down
  node->front = build(std::move(front), eps, depth + 1, splits);
  node->back = build(std::move(back), eps, depth + 1, splits);
  return node;
}

// Back to front for a viewer at +z: the far side of the plane, the plane, the near side.
void traverse(const Node* n, std::vector<const Poly*>& out) {
  if (!n) return;
  const bool viewerInFront = n->plane.n[2] >= 0;
  traverse(viewerInFront ? n->back.get() : n->front.get(), out);
  for (const Poly& p : n->here) out.push_back(&p);
  traverse(viewerInFront ? n->front.get() : n->back.get(), out);
}

}  // namespace

void drawSorted(cairo_t* cr, const Scene& scene, const Camera& cam, const RenderSettings& s) {
  const Visibility seen(scene, cam);
  std::vector<Poly> polys;
  float zmin = 1e30f, zmax = -1e30f;
  for (size_t i = 0; i < scene.tris.size(); ++i) {
    const Tri& t = scene.tris[i];
    int count = 1;
    if (t.group >= 0 && i + 1 < scene.tris.size() && scene.tris[i + 1].group == t.group) count = 2;
    if (seen.tri(i) || (count == 2 && seen.tri(i + 1))) {
      polys.push_back(makePoly(scene, cam, s, i, count));
      for (const auto& v : polys.back().v) zmin = std::min(zmin, v[2]), zmax = std::max(zmax, v[2]);
    }
    i += size_t(count - 1);
  }
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_width(cr, s.edgeWidth);

  // Faces: BSP order (split where they cross) or mean depth.
  std::vector<const Poly*> order;
  std::unique_ptr<Node> tree;
  bool flat = zmax - zmin <= 0;
  if (!flat) {
    size_t splits = std::max(kMinSplits, polys.size());
    tree = build(std::move(polys), 1e-4 * std::max(1.f, zmax - zmin), 0, splits);
    traverse(tree.get(), order);
  } else {
    for (const Poly& p : polys) order.push_back(&p);
    std::stable_sort(order.begin(), order.end(),
                     [](const Poly* a, const Poly* b) { return a->key() < b->key(); });
  }
  for (const Poly* p : order) drawPoly(cr, *p, s);

  // Segments and points (those in front of the faces) by depth, on top.
  struct Item {
    float key;
    bool dot;
    size_t index;
  };
  std::vector<Item> items;
  for (size_t i = 0; i < scene.segs.size(); ++i) {
    if (!seen.seg(i)) continue;
    float a[3], b[3];
    cam.project(scene.segs[i].p[0], a), cam.project(scene.segs[i].p[1], b);
    items.push_back({0.5f * (a[2] + b[2]), false, i});
  }
  for (size_t i = 0; i < scene.dots.size(); ++i) {
    if (!seen.dot(i)) continue;
    float a[3];
    cam.project(scene.dots[i].p, a);
    items.push_back({a[2], true, i});
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.key < b.key; });
  for (const Item& it : items) {
    if (!it.dot) {
      const Seg& g = scene.segs[it.index];
      float a[3], b[3];
      cam.project(g.p[0], a), cam.project(g.p[1], b);
      cairo_set_line_width(cr, g.width);
      setColor(cr, g.c[0]);
      static const double kDots[2] = {1, 3};  // the stipple 0x1111
      cairo_set_dash(cr, kDots, g.dotted ? 2 : 0, 0);
      // Only its pieces in front of the faces (one path for the segment).
      for (auto [t0, t1] : seen.visibleRuns(a, b)) {
        cairo_move_to(cr, a[0] + t0 * (b[0] - a[0]), a[1] + t0 * (b[1] - a[1]));
        cairo_line_to(cr, a[0] + t1 * (b[0] - a[0]), a[1] + t1 * (b[1] - a[1]));
      }
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    } else {
      const Dot& d = scene.dots[it.index];
      float a[3];
      cam.project(d.p, a);
      setColor(cr, d.c);
      cairo_rectangle(cr, a[0] - d.size / 2, a[1] - d.size / 2, d.size, d.size);
      cairo_fill(cr);
    }
  }
}

}  // namespace geovm::post::render
