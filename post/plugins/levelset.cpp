// The level-set cutter of CutPlane, CutSphere and Isosurface (Gmsh's Levelset plugin):
// every element of a list-based view is split into simplices (quadrangles into 2
// triangles, hexahedra into 6 tetrahedra, prisms into 3, pyramids into 2), each simplex
// edge whose ends have level values of opposite signs (or a zero) gives a point at the
// interpolated zero, and the points of a simplex form the new element: a point, a line,
// a triangle or a quadrangle (3D elements give only triangles and quadrangles, 2D ones
// only lines), oriented as Gmsh does, with the values of the field view interpolated at
// the points. With ExtractVolume (1: keep the side where the level is positive, -1 the
// negative one) each simplex gives instead the part of it on that side, with Gmsh's
// rules (extractSimplex).
#include <fmt/format.h>

#include <cmath>
#include <functional>

#include "common/source_loc.h"
#include "post/plugins/plugin.h"

namespace geovm::post {

namespace {

// Edges of a simplex of 1 to 4 nodes (a point has none).
constexpr int kSimplexEdges[5][6][2] = {
    {}, {}, {{0, 1}}, {{0, 1}, {0, 2}, {1, 2}}, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};
constexpr int kNumSimplexEdges[5] = {0, 0, 1, 3, 6};
// Edges of each shape (what tells a 3D element from a 2D one).
constexpr int kShapeEdges[kNumShapes] = {0, 1, 3, 4, 6, 12, 9, 8};

enum class Orientation { None, Plane, Sphere, Map };

struct Cutter {
  std::function<double(double, double, double, double)> level;  // (x, y, z, value)
  Orientation orientation = Orientation::None;
  double ref[3] = {0, 0, 0};
  bool valueIndependent = true;  // the level does not depend on the values (one view)
  double extract = 0;            // ExtractVolume: 0 cut, 1 or -1 the side kept
};

// A cut point: its position, where its values come from (v[a] + c (v[b] - v[a])) and
// what it is (Gmsh's "ep"): 1 + the simplex edge it cuts, or -(1 + the node) it copies.
struct CutPoint {
  double x[3];
  int a, b;
  double c;
  int ep = 0;
};

// Appends q to p unless a point of p is at the same place (1e-12 in each coordinate).
void addUnique(std::vector<CutPoint>& p, const CutPoint& q) {
  for (const CutPoint& o : p)
    if (std::abs(o.x[0] - q.x[0]) < 1e-12 && std::abs(o.x[1] - q.x[1]) < 1e-12 &&
        std::abs(o.x[2] - q.x[2]) < 1e-12)
      return;
  p.push_back(q);
}

// The points where the simplex's edges cross the zero level, deduplicated.
std::vector<CutPoint> cutPoints(const int* n, int nsn, const double* X, const double* Y,
                                const double* Z, const double* levels) {
  std::vector<CutPoint> p;
  for (int e = 0; e < kNumSimplexEdges[nsn]; ++e) {
    int a = n[kSimplexEdges[nsn][e][0]], b = n[kSimplexEdges[nsn][e][1]];
    if (levels[a] * levels[b] > 0.) continue;
    CutPoint q{{X[a], Y[a], Z[a]}, a, b, 0., e + 1};
    if (levels[a] != levels[b]) {
      q.c = -levels[a] / (levels[b] - levels[a]);
      q.x[0] = X[a] + q.c * (X[b] - X[a]);
      q.x[1] = Y[a] + q.c * (Y[b] - Y[a]);
      q.x[2] = Z[a] + q.c * (Z[b] - Z[a]);
    }
    addUnique(p, q);  // a cut through a node gives the same point on several edges
  }
  return p;
}

// The gradient of the linear function taking values v at the element's first 4 nodes
// (0 when they are coplanar, as on a hexahedron's first face), which orients
// isosurfaces as Gmsh does; elements of fewer nodes are not oriented.
void gradient(const double* X, const double* Y, const double* Z, const double* v, double g[3]) {
  double m[3][3] = {{X[1] - X[0], Y[1] - Y[0], Z[1] - Z[0]},
                    {X[2] - X[0], Y[2] - Y[0], Z[2] - Z[0]},
                    {X[3] - X[0], Y[3] - Y[0], Z[3] - Z[0]}};
  double b[3] = {v[1] - v[0], v[2] - v[0], v[3] - v[0]};
  auto det3 = [](const double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  double d = det3(m);
  for (int k = 0; k < 3; ++k) {
    if (d == 0) {
      g[k] = 0;
      continue;
    }
    double mk[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) mk[i][j] = j == k ? b[i] : m[i][j];
    g[k] = det3(mk) / d;
  }
}

// The cut points of one simplex, deduplicated, ordered and oriented; empty when the
// simplex gives nothing (see the file comment).
std::vector<CutPoint> cutSimplex(const Cutter& cut, const int* n, int nsn, int elementEdges,
                                 int nodes, const double* X, const double* Y, const double* Z,
                                 const double* levels, const double* scalars) {
  std::vector<CutPoint> p = cutPoints(n, nsn, X, Y, Z, levels);
  size_t np = p.size();
  if ((elementEdges > 4 && np < 3) || (elementEdges > 1 && np < 2) || np < 1 || np > 4) return {};
  if (np == 4) std::swap(p[2], p[3]);  // no "butterfly" quadrangle
  if (np == 3 || np == 4) {
    double u[3], v[3], normal[3], dir[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) u[k] = p[2].x[k] - p[0].x[k], v[k] = p[1].x[k] - p[0].x[k];
    normal[0] = u[1] * v[2] - u[2] * v[1];
    normal[1] = u[2] * v[0] - u[0] * v[2];
    normal[2] = u[0] * v[1] - u[1] * v[0];
    if (cut.orientation == Orientation::Plane)
      for (int k = 0; k < 3; ++k) dir[k] = cut.ref[k];
    else if (cut.orientation == Orientation::Sphere)
      for (int k = 0; k < 3; ++k) dir[k] = p[0].x[k] - cut.ref[k];
    else if (cut.orientation == Orientation::Map && nodes >= 4)
      gradient(X, Y, Z, scalars, dir);
    if (normal[0] * dir[0] + normal[1] * dir[1] + normal[2] * dir[2] > 0.)
      std::reverse(p.begin(), p.end());
  }
  return p;
}

// Gmsh's prism edges, which its Levelset plugin consults (in place of the tetrahedron's)
// to order the prisms cut from tetrahedra: kept for the same node order.
constexpr int kPrismEdges[9][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 4},
                                   {2, 5}, {3, 4}, {3, 5}, {4, 5}};
bool onPrismEdge(int edge, int node) {
  return kPrismEdges[edge][0] == node || kPrismEdges[edge][1] == node;
}

// Orders a prism of `nbCut` cut points then 6 - nbCut nodes as Gmsh's reorderPrism.
void reorderPrism(std::vector<CutPoint>& p, int nbCut) {
  if (nbCut == 3) {  // each node after the cut point of its edge
    CutPoint nodes[3] = {p[3], p[4], p[5]};
    for (int i = 0; i < 3; ++i)
      for (const CutPoint& q : nodes)
        if (onPrismEdge(p[size_t(i)].ep - 1, -q.ep - 1)) p[size_t(3 + i)] = q;
  } else if (nbCut == 4) {
    int p0 = -p[4].ep - 1;
    bool first = onPrismEdge(p[0].ep - 1, p0), second = onPrismEdge(p[1].ep - 1, p0);
    std::vector<CutPoint> q = {p[0], first ? p[4] : p[5]};
    for (int i : {second ? 1 : 3, second ? 3 : 1, first ? 5 : 4, 2}) q.push_back(p[size_t(i)]);
    p = q;
  }
}

// ExtractVolume's piece of one simplex (side `side`: 1 keeps positive levels, -1
// negative ones), as Gmsh's Levelset: a simplex the level does not cut is kept whole
// when no node is on the other side; otherwise its cut points (the invalid cases of
// cutSimplex dropped) followed by its nodes strictly on the kept side, deduplicated and
// ordered as Gmsh's (quadrangles without butterflies, prisms by reorderPrism). `shape`
// gets the piece's shape: by its number of points, 4 being a tetrahedron from 3D
// elements; false for none (7 or more than 8 points).
bool extractSimplex(double side, const int* n, int nsn, int elementEdges, const double* X,
                    const double* Y, const double* Z, const double* levels,
                    std::vector<CutPoint>& p, Shape& shape) {
  p = cutPoints(n, nsn, X, Y, Z, levels);
  auto kept = [&](int i, bool strict) {
    double l = levels[n[i]];
    return side < 0 ? (strict ? l < 0 : l <= 0) : (strict ? l > 0 : l >= 0);
  };
  int edges = elementEdges;
  if (p.size() <= 1) {
    for (int i = 0; i < nsn; ++i)
      if (!kept(i, false)) return false;
    p.clear();
    for (int i = 0; i < nsn; ++i)
      p.push_back({{X[n[i]], Y[n[i]], Z[n[i]]}, n[i], n[i], 0., -(i + 1)});
    edges = kNumSimplexEdges[nsn];
  } else {
    size_t np = p.size();
    if ((elementEdges > 4 && np < 3) || (elementEdges > 1 && np < 2) || np > 4) return false;
    if (np == 4) std::swap(p[2], p[3]);
    int nbCut = int(np);
    for (int i = 0; i < nsn; ++i)
      if (kept(i, true)) addUnique(p, {{X[n[i]], Y[n[i]], Z[n[i]]}, n[i], n[i], 0., -(i + 1)});
    if (p.size() == 4 && elementEdges <= 4) std::swap(p[2], p[3]);
    if (p.size() == 6) reorderPrism(p, nbCut);
  }
  static constexpr int kShape[9] = {-1,       kPoint, kLine, kTriangle,  -1,
                                    kPyramid, kPrism, -1,    kHexahedron};
  if (p.size() > 8) return false;
  int s = p.size() == 4 ? (edges <= 4 ? kQuadrangle : kTetrahedron) : kShape[p.size()];
  if (s < 0) return false;
  shape = Shape(s);
  return true;
}

// The value of component `comp` of node `node` at step `step` of element `e` of `l`.
double valueAt(const ElementList& l, int nc, size_t e, int step, int node, int comp) {
  const double* d = l.data.data() + e * size_t(l.stride) + 3 * l.nodes;
  return d[(size_t(step) * size_t(l.nodes) + size_t(node)) * size_t(nc) + size_t(comp)];
}

// Cuts every element of `in` (levels from the geometry, or from the scalar values of
// step `levelStep` when the cutter depends on them) and adds the pieces with the values
// of `field` at `steps` to `out`.
void cutView(const Cutter& cut, const ListData& in, const ListData& field, int levelStep,
             const std::vector<int>& steps, ListData& out) {
  for (int list = 0; list < kNumLists; ++list) {
    const ElementList& l = in.lists[size_t(list)];
    const ElementList& w = field.lists[size_t(list)];
    if (!l.count) continue;
    if (l.order2)
      throw ScriptError(fmt::format(
          "Plugin: cutting second-order {} elements is not implemented yet", listName(list)));
    int nn = l.nodes, nc = listComponents(list);
    Shape shape = listShape(list);
    const SimplexSplit& dec = kSimplexSplits[shape];
    double levels[8], scalars[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    std::vector<double> coords, values;
    for (size_t e = 0; e < l.count; ++e) {
      const double* X = l.data.data() + e * size_t(l.stride);
      const double* Y = X + nn;
      const double* Z = Y + nn;
      for (int i = 0; i < nn; ++i) {
        if (!cut.valueIndependent) {
          double v[9];
          for (int c = 0; c < nc; ++c) v[c] = valueAt(l, nc, e, levelStep, i, c);
          scalars[i] = scalarOf(nc, v);
        }
        levels[i] = cut.level(X[i], Y[i], Z[i], scalars[i]);
      }
      for (int s = 0; s < dec.count; ++s) {
        std::vector<CutPoint> p;
        static constexpr Shape kOut[5] = {kPoint, kPoint, kLine, kTriangle, kQuadrangle};
        Shape piece = kPoint;
        if (cut.extract == 0) {
          p = cutSimplex(cut, dec.n[s], dec.nodes, kShapeEdges[shape], nn, X, Y, Z, levels,
                         scalars);
          piece = kOut[p.size()];
        } else if (!extractSimplex(cut.extract, dec.n[s], dec.nodes, kShapeEdges[shape], X, Y, Z,
                                   levels, p, piece)) {
          continue;
        }
        if (p.empty()) continue;
        coords.clear();
        values.clear();
        for (const CutPoint& q : p) coords.insert(coords.end(), q.x, q.x + 3);
        for (int step : steps)
          for (const CutPoint& q : p)
            for (int c = 0; c < nc; ++c) {
              double va = valueAt(w, nc, e, step, q.a, c), vb = valueAt(w, nc, e, step, q.b, c);
              values.push_back(va + q.c * (vb - va));
            }
        out.addElement(3 * piece + list % 3, false, coords, values);
      }
    }
  }
}

// Gmsh's Levelset plugin run on view `index` with field view `fieldIndex` (-1: the same)
// and field step `fieldStep` (-1: the same as the level's).
void runLevelset(const Cutter& cut, PluginHost& host, int index, int fieldIndex, int fieldStep) {
  index = pluginView(host, index);
  if (index < 0) return;
  std::shared_ptr<const ListData> in = host.listData(index), field = in;
  if (fieldIndex >= host.numViews()) {
    host.error(fmt::format("View[{}] does not exist: reverting to View[{}]", fieldIndex, index));
  } else if (fieldIndex >= 0) {
    field = host.listData(fieldIndex);
  }
  for (int list = 0; list < kNumLists; ++list)
    if (in->lists[size_t(list)].count != field->lists[size_t(list)].count) {
      host.error("Incompatible views");
      return;
    }
  if (fieldStep >= field->numTimeSteps) {
    host.error(fmt::format("Wrong time step {} in view", fieldStep));
    return;
  }
  const View& v = host.view(index);
  if (cut.valueIndependent) {  // one view with every step
    auto out = std::make_shared<ListData>();
    std::vector<int> steps;
    for (int s = 0; s < in->numTimeSteps; ++s)
      if (s < field->numTimeSteps) steps.push_back(s);
    cutView(cut, *in, *field, -1, steps, *out);
    for (int s : steps) out->time.push_back(in->time[size_t(s)]);
    out->name = v.name() + "_Levelset";
    out->finalize();
    host.addView(out, v.fileName + "_Levelset.pos");
    return;
  }
  for (int s = 0; s < in->numTimeSteps; ++s) {  // one view per step
    auto out = std::make_shared<ListData>();
    cutView(cut, *in, *field, s, {fieldStep < 0 ? s : fieldStep}, *out);
    std::string suffix = fmt::format("_Levelset_{}", s);
    out->name = v.name() + suffix;
    out->finalize();
    host.addView(out, v.fileName + suffix + ".pos");
  }
}

}  // namespace

void runCutPlane(const PluginValues& v, PluginHost& host) {
  Cutter cut;
  cut.extract = v.number("ExtractVolume");
  double a = v.number("A"), b = v.number("B"), c = v.number("C"), d = v.number("D");
  cut.level = [=](double x, double y, double z, double) { return a * x + b * y + c * z + d; };
  cut.orientation = Orientation::Plane;
  cut.ref[0] = a, cut.ref[1] = b, cut.ref[2] = c;
  runLevelset(cut, host, v.integer("View"), -1, -1);
}

void runCutSphere(const PluginValues& v, PluginHost& host) {
  Cutter cut;
  cut.extract = v.number("ExtractVolume");
  double xc = v.number("Xc"), yc = v.number("Yc"), zc = v.number("Zc"), r = v.number("R");
  cut.level = [=](double x, double y, double z, double) {
    return (x - xc) * (x - xc) + (y - yc) * (y - yc) + (z - zc) * (z - zc) - r * r;
  };
  cut.orientation = Orientation::Sphere;
  cut.ref[0] = xc, cut.ref[1] = yc, cut.ref[2] = zc;
  runLevelset(cut, host, v.integer("View"), -1, -1);
}

void runIsosurface(const PluginValues& v, PluginHost& host) {
  Cutter cut;
  cut.extract = v.number("ExtractVolume");
  double value = v.number("Value");
  cut.level = [=](double, double, double, double val) { return val - value; };
  cut.orientation = Orientation::Map;
  cut.valueIndependent = false;
  runLevelset(cut, host, v.integer("View"), v.integer("OtherView"), v.integer("OtherTimeStep"));
}

}  // namespace geovm::post
