// Views as scene primitives (view_scene.h). Each list element is read as Gmsh stores
// it (x of the nodes, then y, then z, then the values step by step, node by node,
// component by component); only the corner nodes of second-order elements are drawn.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "post/render/view_scene.h"

namespace geovm::post::render {
namespace {

// The volume shapes cut into tetrahedra as Gmsh cuts them to draw them (its
// PViewVertexArrays): the hexahedron in 6 round the diagonal 1-7, the prism in 3, the
// pyramid in 2.
const int kVolTets[4][6][4] = {
    {{0, 1, 2, 3}},
    {{0, 1, 3, 7}, {0, 4, 1, 7}, {1, 4, 5, 7}, {1, 2, 3, 7}, {1, 6, 2, 7}, {1, 5, 6, 7}},
    {{0, 1, 2, 4}, {0, 4, 2, 5}, {0, 3, 4, 5}},
    {{0, 1, 3, 4}, {1, 2, 3, 4}}};
const int kVolTetCount[4] = {1, 6, 3, 2};
// A tetrahedron's faces (corner indices), as Gmsh draws them.
const int kTetFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {3, 1, 2}};

std::string formatValue(const std::string& f, double v) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f.c_str(), v);
  return buf;
}

struct Vertex {
  float p[3];
  double v;
};

class ViewBuilder {
 public:
  ViewBuilder(Scene& sc, const ViewDrawSettings& s, double lo, double hi, double pixel, double vmax)
      : sc_(sc), s_(s), lo_(lo), hi_(hi), pixel_(pixel), vmax_(vmax) {
    if (s_.colorTable.empty()) table_ = colorMap(2);
  }

  const std::vector<uint32_t>& table() const {
    return s_.colorTable.empty() ? table_ : s_.colorTable;
  }

  // Gmsh's colour of value v over the whole table, or (nb > 0) of interval i of nb.
  uint32_t colorOf(double v) const {
    const auto& t = table();
    if (t.size() == 1) return t[0];
    int i = hi_ == lo_ ? int(t.size()) / 2 : int((v - lo_) * double(t.size() - 1) / (hi_ - lo_));
    return t[size_t(std::clamp(i, 0, int(t.size()) - 1))];
  }
  uint32_t intervalColor(int i, int nb) const {
    const auto& t = table();
    int k = nb == 1 ? int(t.size()) / 2 : int(i / double(nb - 1) * double(t.size() - 1) + 0.5);
    return t[size_t(std::clamp(k, 0, int(t.size()) - 1))];
  }
  double isoValue(int i, int n) const {
    if (n == 1) return 0.5 * (lo_ + hi_);
    if (i == 0) return lo_;
    if (i == n - 1) return hi_;
    return lo_ + i * (hi_ - lo_) / (n - 1.);
  }
  bool outside(double v) const {
    return !s_.saturate &&
           (v < lo_ - 1e-12 * std::fabs(hi_ - lo_) || v > hi_ + 1e-12 * std::fabs(hi_ - lo_));
  }
  double clampV(double v) const { return s_.saturate ? std::clamp(v, lo_, hi_) : v; }

  void tri(const Vertex& a, const Vertex& b, const Vertex& c, uint32_t ca, uint32_t cb,
           uint32_t cc) {
    Tri t;
    std::copy(a.p, a.p + 3, t.p[0]), std::copy(b.p, b.p + 3, t.p[1]),
        std::copy(c.p, c.p + 3, t.p[2]);
    t.c[0] = ca, t.c[1] = cb, t.c[2] = cc;
    t.lit = s_.light;
    sc_.tris.push_back(t);
  }

  // A scalar polygon (3 or 4 corners, fanned from the first).
  void polygon(const Vertex* v, int n) {
    for (int k = 0; k + 2 < n; ++k) triangle(v[0], v[k + 1], v[k + 2]);
  }

  void triangle(const Vertex& a, const Vertex& b, const Vertex& c) {
    switch (s_.intervalsType) {
      case 1: isoLines(a, b, c); break;
      case 3: bands(a, b, c); break;
      case 4: break;  // numbers: one per element (see numeric)
      default:
        if (outside(a.v) && outside(b.v) && outside(c.v)) return;
        tri(a, b, c, colorOf(clampV(a.v)), colorOf(clampV(b.v)), colorOf(clampV(c.v)));
    }
  }

  // The part of abc where lo <= value <= hi, fanned (Sutherland-Hodgman on the value).
  void bands(const Vertex& a, const Vertex& b, const Vertex& c) {
    const int n = std::max(1, s_.nbIso);
    for (int k = 0; k < n; ++k) {
      double v0 = lo_ + k * (hi_ - lo_) / n, v1 = lo_ + (k + 1) * (hi_ - lo_) / n;
      if (s_.saturate && k == 0) v0 = -1e300;
      if (s_.saturate && k == n - 1) v1 = 1e300;
      std::vector<Vertex> poly = {a, b, c};
      poly = clip(poly, v0, true);
      poly = clip(poly, v1, false);
      if (poly.size() < 3) continue;
      uint32_t col = intervalColor(k, n);
      for (size_t i = 1; i + 1 < poly.size(); ++i)
        tri(poly[0], poly[i], poly[i + 1], col, col, col);
    }
  }

  static Vertex lerp(const Vertex& a, const Vertex& b, double iso) {
    double t = (iso - a.v) / (b.v - a.v);
    Vertex r;
    for (int i = 0; i < 3; ++i) r.p[i] = float(a.p[i] + t * (b.p[i] - a.p[i]));
    r.v = iso;
    return r;
  }

  // Keeps value >= iso (above) or <= iso.
  static std::vector<Vertex> clip(const std::vector<Vertex>& in, double iso, bool above) {
    std::vector<Vertex> out;
    auto inside = [&](const Vertex& v) { return above ? v.v >= iso : v.v <= iso; };
    for (size_t i = 0; i < in.size(); ++i) {
      const Vertex &p = in[i], &q = in[(i + 1) % in.size()];
      if (inside(p)) out.push_back(p);
      if (inside(p) != inside(q)) out.push_back(lerp(p, q, iso));
    }
    return out;
  }

  void isoLines(const Vertex& a, const Vertex& b, const Vertex& c) {
    const int n = std::max(1, s_.nbIso);
    const Vertex* v[3] = {&a, &b, &c};
    for (int k = 0; k < n; ++k) {
      double iso = isoValue(k, n);
      Vertex pts[3];
      int m = 0;
      for (int e = 0; e < 3 && m < 2; ++e) {
        const Vertex &p = *v[e], &q = *v[(e + 1) % 3];
        if ((p.v < iso) != (q.v < iso)) pts[m++] = lerp(p, q, iso);
      }
      if (m == 2) seg(pts[0].p, pts[1].p, intervalColor(k, n), s_.lineWidth);
    }
  }

  // A tetrahedron of a view: its iso-surfaces (IntervalsType 1: for each iso-value the
  // triangle or quadrangle where the linear field takes it, in the value's colour, lit),
  // else its four faces drawn as surface elements (continuous colours or filled bands).
  void tetrahedron(const Vertex& a, const Vertex& b, const Vertex& c, const Vertex& d) {
    const Vertex* v[4] = {&a, &b, &c, &d};
    if (s_.intervalsType == 4) return;
    if (s_.intervalsType != 1) {
      for (const auto& f : kTetFaces) triangle(*v[f[0]], *v[f[1]], *v[f[2]]);
      return;
    }
    const int n = std::max(1, s_.nbIso);
    for (int k = 0; k < n; ++k) {
      const int ki = lo_ == hi_ ? n / 2 : k;
      const double iso = isoValue(ki, n);
      isoPolygon(v, iso, intervalColor(ki, n));
      if (lo_ == hi_) break;
    }
  }

  // The polygon of a tetrahedron where the value is `iso`: the crossings of the edges
  // between corners below and at-or-above it, in order round the polygon.
  void isoPolygon(const Vertex* const* v, double iso, uint32_t col) {
    int below[4], above[4], nb = 0, na = 0;
    for (int i = 0; i < 4; ++i) (v[i]->v < iso ? below[nb++] : above[na++]) = i;
    if (nb == 0 || na == 0) return;
    Vertex p[4];
    int m = 0;
    if (nb == 1 || na == 1) {  // one corner apart: a triangle
      const int lone = nb == 1 ? below[0] : above[0];
      const int* others = nb == 1 ? above : below;
      for (int j = 0; j < 3; ++j) p[m++] = lerp(*v[lone], *v[others[j]], iso);
    } else {  // two and two: the quadrangle b0-a0, b0-a1, b1-a1, b1-a0
      p[m++] = lerp(*v[below[0]], *v[above[0]], iso);
      p[m++] = lerp(*v[below[0]], *v[above[1]], iso);
      p[m++] = lerp(*v[below[1]], *v[above[1]], iso);
      p[m++] = lerp(*v[below[1]], *v[above[0]], iso);
    }
    for (int j = 2; j < m; ++j) tri(p[0], p[j - 1], p[j], col, col, col);
  }

  void seg(const float* a, const float* b, uint32_t c, float w) {
    Seg g;
    std::copy(a, a + 3, g.p[0]), std::copy(b, b + 3, g.p[1]);
    g.c[0] = g.c[1] = c;
    g.width = w;
    sc_.segs.push_back(g);
  }

  void line(const Vertex& a, const Vertex& b) {
    if (s_.intervalsType == 1 || s_.intervalsType == 3) {
      // Iso-values on a line: the pieces of each band (filled) or points at the values.
      const int n = std::max(1, s_.nbIso);
      for (int k = 0; k < n; ++k) {
        double v0 = lo_ + k * (hi_ - lo_) / n, v1 = lo_ + (k + 1) * (hi_ - lo_) / n;
        double t0 = (v0 - a.v) / (b.v - a.v), t1 = (v1 - a.v) / (b.v - a.v);
        if (b.v == a.v) t0 = a.v >= v0 && a.v <= v1 ? 0 : 2, t1 = 1;
        if (t0 > t1) std::swap(t0, t1);
        t0 = std::max(t0, 0.), t1 = std::min(t1, 1.);
        if (t0 >= t1) continue;
        float p[3], q[3];
        for (int i = 0; i < 3; ++i)
          p[i] = float(a.p[i] + t0 * (b.p[i] - a.p[i])),
          q[i] = float(a.p[i] + t1 * (b.p[i] - a.p[i]));
        seg(p, q, intervalColor(k, n), s_.lineWidth);
      }
      return;
    }
    if (s_.intervalsType == 4) return;
    if (outside(a.v) && outside(b.v)) return;
    Seg g;
    std::copy(a.p, a.p + 3, g.p[0]), std::copy(b.p, b.p + 3, g.p[1]);
    g.c[0] = colorOf(clampV(a.v)), g.c[1] = colorOf(clampV(b.v));
    g.width = s_.lineWidth;
    sc_.segs.push_back(g);
  }

  void point(const Vertex& a) {
    if (s_.intervalsType == 4 || outside(a.v)) return;
    Dot d;
    std::copy(a.p, a.p + 3, d.p);
    d.c = colorOf(clampV(a.v));
    d.size = s_.pointSize;
    sc_.dots.push_back(d);
  }

  void number(const Vertex* v, int n) {
    Label l;
    double m = 0;
    for (int i = 0; i < n; ++i) {
      m += v[i].v;
      for (int k = 0; k < 3; ++k) l.p[k] += v[i].p[k] / float(n);
    }
    l.world = true;
    l.text = formatValue(s_.format, m / n);
    l.color = colorOf(clampV(m / n));
    l.align = 7;
    l.size = 12;
    sc_.labels.push_back(l);
  }

  // An arrow of vector u (model units) from p, sized in pixels by its norm.
  void arrow(const float* p, const double* u, bool head) {
    double norm = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    if (norm == 0 || outside(norm)) return;
    double px = vmax_ > 0 ? s_.arrowSizeMin + (s_.arrowSizeMax - s_.arrowSizeMin) * norm / vmax_
                          : s_.arrowSizeMax;
    double len = px * pixel_;
    float q[3], h1[3], h2[3];
    double d[3] = {u[0] / norm, u[1] / norm, u[2] / norm};
    // A side direction for the head: perpendicular to d, in the plane of d and z (or x).
    double side[3] = {-d[1], d[0], 0};
    double sl = std::hypot(side[0], side[1]);
    if (sl < 1e-6) side[0] = 1, side[1] = 0, sl = 1;
    for (int i = 0; i < 3; ++i) {
      q[i] = float(p[i] + len * d[i]);
      double back = p[i] + 0.7 * len * d[i];
      h1[i] = float(back + 0.12 * len * side[i] / sl);
      h2[i] = float(back - 0.12 * len * side[i] / sl);
    }
    uint32_t c = colorOf(clampV(norm));
    seg(p, q, c, s_.lineWidth);
    if (!head) return;
    Tri t;
    std::copy(q, q + 3, t.p[0]), std::copy(h1, h1 + 3, t.p[1]), std::copy(h2, h2 + 3, t.p[2]);
    t.c[0] = t.c[1] = t.c[2] = c;
    t.lit = false;
    sc_.tris.push_back(t);
  }

 private:
  Scene& sc_;
  const ViewDrawSettings& s_;
  std::vector<uint32_t> table_;
  double lo_, hi_, pixel_, vmax_;
};

// The scalar or vector of node `k` of element `e` at step `step` of list `l`.
struct ElementReader {
  const ElementList& list;
  int corners, nodes, comp, steps;
  const double* elem(size_t i) const { return &list.data[i * size_t(list.stride)]; }
  void position(const double* e, int k, float* p) const {
    for (int d = 0; d < 3; ++d) p[d] = float(e[d * nodes + k]);
  }
  const double* value(const double* e, int step, int k) const {
    return e + 3 * nodes + (size_t(step) * size_t(nodes) + size_t(k)) * size_t(comp);
  }
};

void addList(ViewBuilder& b, const ListData& data, int l, const ViewDrawSettings& s) {
  const ElementList& list = data.lists[size_t(l)];
  if (list.count == 0 || list.stride == 0) return;
  const Shape shape = listShape(l);
  const int comp = listComponents(l);
  const int nodes = list.nodes, corners = shapeNodes(shape, false);
  const int steps = (list.stride - 3 * nodes) / (nodes * comp);
  if (steps <= 0) return;
  const int step = std::clamp(s.timeStep, 0, steps - 1);
  ElementReader r{list, corners, nodes, comp, steps};
  for (size_t i = 0; i < list.count; ++i) {
    const double* e = r.elem(i);
    Vertex v[8];
    bool clipped = false;
    for (int k = 0; k < corners; ++k) {
      r.position(e, k, v[k].p);
      for (const auto& c : s.clip)
        clipped = clipped || c[0] * v[k].p[0] + c[1] * v[k].p[1] + c[2] * v[k].p[2] + c[3] < 0;
      v[k].v = scalarOf(comp, r.value(e, step, k));
      for (int d = 0; d < 3; ++d) v[k].p[d] += float(s.offset[d] + s.raise[d] * v[k].v);
    }
    if (clipped) continue;
    if (comp == 3 && s.vectorType == 5) {
      // Displacement: the element moved by DisplacementFactor times its vectors,
      // coloured by their norm.
      for (int k = 0; k < corners; ++k)
        for (int d = 0; d < 3; ++d)
          v[k].p[d] += float(s.displacementFactor * r.value(e, step, k)[d]);
    } else if (comp == 3) {
      // Arrows (a plain line for VectorType 1) at the barycentre (View.GlyphLocation 1)
      // or at each node (2).
      if (s.glyphLocation == 2) {
        for (int k = 0; k < corners; ++k) b.arrow(v[k].p, r.value(e, step, k), s.vectorType != 1);
        continue;
      }
      float c[3] = {0, 0, 0};
      double u[3] = {0, 0, 0};
      for (int k = 0; k < corners; ++k)
        for (int d = 0; d < 3; ++d)
          c[d] += v[k].p[d] / float(corners), u[d] += r.value(e, step, k)[d] / corners;
      b.arrow(c, u, s.vectorType != 1);
      continue;
    }
    if (s.intervalsType == 4 && shape != kPoint) {
      b.number(v, corners);
      continue;
    }
    switch (shape) {
      case kPoint: s.intervalsType == 4 ? b.number(v, 1) : b.point(v[0]); break;
      case kLine: b.line(v[0], v[1]); break;
      case kTriangle: b.polygon(v, 3); break;
      case kQuadrangle: b.polygon(v, 4); break;
      default: {  // volumes: cut into tetrahedra, as Gmsh draws them
        const int vol = int(shape) - int(kTetrahedron);
        for (int t = 0; t < kVolTetCount[vol]; ++t) {
          const int* q = kVolTets[vol][t];
          b.tetrahedron(v[q[0]], v[q[1]], v[q[2]], v[q[3]]);
        }
      }
    }
  }
}

// The string of text item `i` for time step `step` (the last one when it has fewer).
std::string textOf(const TextList& t, int stride, size_t i, int step) {
  size_t begin = size_t(t.data[i * size_t(stride) + size_t(stride) - 1]);
  size_t end = i + 1 < t.count ? size_t(t.data[(i + 1) * size_t(stride) + size_t(stride) - 1])
                               : t.chars.size();
  std::vector<std::string> strs;
  std::string cur;
  for (size_t k = begin; k < end && k < t.chars.size(); ++k) {
    if (t.chars[k] == '\0') {
      strs.push_back(cur), cur.clear();
    } else {
      cur += t.chars[k];
    }
  }
  if (strs.empty()) return "";
  return strs[size_t(std::clamp(step, 0, int(strs.size()) - 1))];
}

void addTexts(Scene& sc, const ListData& data, const ViewDrawSettings& s, int width, int height) {
  for (size_t i = 0; i < data.text2d.count; ++i) {
    const double* d = &data.text2d.data[i * 4];
    Label l;
    l.text = textOf(data.text2d, 4, i, s.timeStep);
    if (l.text.rfind("file://", 0) == 0) continue;  // images are not drawn
    // Gmsh's 2D coordinates: negative x from the right, negative y from the bottom,
    // above 99999 centred; y from the top otherwise.
    double x = d[0], y = d[1];
    x = x < 0 ? width + x : x > 99999 ? width / 2. : x;
    y = y < 0 ? height + y : y > 99999 ? height / 2. : y;
    unsigned bits = unsigned(d[2]);
    l.x = x, l.y = y;
    l.size = (bits & 0xff) ? double(bits & 0xff) : 15.;
    l.align = int(bits >> 16 & 0xff);
    l.color = s.text2dColor;
    sc.labels.push_back(l);
  }
  for (size_t i = 0; i < data.text3d.count; ++i) {
    const double* d = &data.text3d.data[i * 5];
    Label l;
    l.text = textOf(data.text3d, 5, i, s.timeStep);
    if (l.text.rfind("file://", 0) == 0) continue;
    l.world = true;
    for (int k = 0; k < 3; ++k) l.p[k] = float(d[k]);
    unsigned bits = unsigned(d[3]);
    l.size = (bits & 0xff) ? double(bits & 0xff) : 15.;
    l.align = int(bits >> 16 & 0xff);
    l.color = s.text3dColor;
    sc.labels.push_back(l);
  }
}

// The title of the scale: the name and the time step as View.ShowTime asks.
std::string scaleTitle(const ListData& data, const std::string& name, const ViewDrawSettings& s) {
  const int n = std::max(1, data.numTimeSteps);
  const double t = size_t(s.timeStep) < data.time.size() ? data.time[size_t(s.timeStep)] : 0;
  const std::string time = formatValue(s.format, t);
  const char* part = s.timeStep % 2 ? "imaginary" : "real";
  int choice = s.showTime;
  if (choice == 3) choice = n == 1 ? 0 : n == 2 ? 2 : 5;
  switch (choice) {
    case 1: return name + " - time " + time;
    case 2:
      return n <= 2 ? name + " - " + part + " part"
                    : name + " - harmonic " + time + " (" + part + " part)";
    case 4: return name + " - step " + std::to_string(s.timeStep);
    case 5:
      return name + " - step " + std::to_string(s.timeStep) + " in [0," + std::to_string(n - 1) +
             "]";
    case 6: return name + " - eigenvalue " + time;
    case 7: return name + " - eigenvalue " + time + " (" + part + " part)";
    default: return name;
  }
}

void addScaleBar(Scene& sc, const ViewBuilder& b, const ListData& data, const std::string& name,
                 const ViewDrawSettings& s, double lo, double hi, int index, int count, int width,
                 int height) {
  // Gmsh's automatic horizontal scales: one centred at the bottom, half the width; two
  // per row otherwise, rows going up.
  ColorBar bar;
  const double barH = 16, ysep = 20, tic = 10, fontH = 18;
  if (count == 1) {
    bar.w = width / 2., bar.x = width / 2. - bar.w / 2., bar.y = height - ysep - barH;
  } else {
    double xsep = width / 10. + 10;
    bar.w = std::max(20., (width - 4 * xsep) / 2.);
    bar.x = width / 2. - (index % 2 ? -xsep / 1.5 : bar.w + xsep / 1.5);
    bar.y = height - ysep - barH - (index / 2) * (barH + tic + 2 * fontH + ysep);
  }
  bar.h = barH;
  bar.textColor = s.textColor;
  const int n = std::max(1, s.nbIso);
  if (s.intervalsType == 2) {
    bar.colors = b.table();
  } else {
    for (int i = 0; i < n; ++i) bar.colors.push_back(b.intervalColor(i, n));
    bar.discrete = true;
  }
  // The values: nbIso + 1 at the band limits (continuous, filled, numeric), nbIso at
  // the band middles (iso-lines), fewer when the bar is too narrow.
  int nbv = n;
  const double maxw = 9 * 7.5;  // the width of "-0.000314" at 15 pixels
  if (bar.w < nbv * maxw) nbv = bar.w < 2 * maxw ? 1 : 2;
  if (s.intervalsType != 1) {
    for (int i = 0; i <= nbv; ++i) {
      double v = i == 0 ? lo : i == nbv ? hi : lo + i * (hi - lo) / nbv;
      bar.ticks.push_back({double(i) / nbv, formatValue(s.format, v)});
    }
  } else {
    for (int i = 0; i < nbv; ++i) {
      double v = nbv == 1 ? 0.5 * (lo + hi) : lo + i * (hi - lo) / (nbv - 1);
      bar.ticks.push_back({(i + 0.5) / nbv, formatValue(s.format, v)});
    }
  }
  bar.title = scaleTitle(data, name, s);
  sc.bars.push_back(bar);
}

}  // namespace

void addPlot(Scene& scene, const ListData& data, const std::string& name, const ViewDrawSettings& s,
             int type, double x, double y, double w, double h) {
  const ElementList& sp = data.lists[3 * kPoint];
  if (sp.count == 0 || sp.stride < 4) return;
  const int steps = sp.stride - 3;
  Plot2d p;
  p.x = x, p.y = y, p.w = w, p.h = h;
  p.format = s.format, p.xformat = s.axesFormatX;
  p.textColor = s.textColor;
  p.title = name;
  if (type == 3) {
    for (int k = 0; k < steps; ++k) {
      p.xs.push_back(size_t(k) < data.time.size() ? data.time[size_t(k)] : k);
      p.ys.push_back(sp.data[size_t(3 + k)]);
    }
  } else {
    const int step = std::clamp(s.timeStep, 0, steps - 1);
    double dist = 0;
    for (size_t i = 0; i < sp.count; ++i) {
      const double* e = &sp.data[i * size_t(sp.stride)];
      if (i > 0) {
        const double* f = e - sp.stride;
        dist += std::sqrt((e[0] - f[0]) * (e[0] - f[0]) + (e[1] - f[1]) * (e[1] - f[1]) +
                          (e[2] - f[2]) * (e[2] - f[2]));
      }
      p.xs.push_back(dist);
      p.ys.push_back(e[3 + step]);
    }
  }
  p.xmin = *std::min_element(p.xs.begin(), p.xs.end());
  p.xmax = *std::max_element(p.xs.begin(), p.xs.end());
  p.ymin = s.rangeType == 2 ? s.customMin : data.min;
  p.ymax = s.rangeType == 2 ? s.customMax : data.max;
  ViewBuilder b(scene, s, p.ymin, p.ymax, 1, 1);
  for (double v : p.ys) p.colors.push_back(b.colorOf(std::clamp(v, p.ymin, p.ymax)));
  scene.plots.push_back(std::move(p));
}

void extendByView(Scene& scene, const ListData& data) {
  if (data.bbox.empty()) return;
  scene.extend(data.bbox.min), scene.extend(data.bbox.max);
}

void addView(Scene& scene, const ListData& data, const std::string& name, const ViewDrawSettings& s,
             double pixel, int barIndex, int bars, int width, int height) {
  double lo = data.min, hi = data.max;
  if (s.rangeType == 2) {
    lo = s.customMin, hi = s.customMax;
  } else if (s.rangeType == 3 && size_t(s.timeStep) < data.stepMin.size()) {
    lo = data.stepMin[size_t(s.timeStep)], hi = data.stepMax[size_t(s.timeStep)];
  }
  ViewBuilder b(scene, s, lo, hi, pixel, std::max(std::fabs(data.min), std::fabs(data.max)));
  for (int l = 0; l < kNumLists; ++l) addList(b, data, l, s);
  if (s.drawStrings) addTexts(scene, data, s, width, height);
  if (s.showScale && data.numElements() > 0)
    addScaleBar(scene, b, data, name, s, lo, hi, barIndex, bars, width, height);
}

}  // namespace geovm::post::render
