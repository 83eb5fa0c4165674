// Plugin(CutBox), as Gmsh 4.8.4's: the view's values at the points of a box grid
// (X0 + u (X1 - X0) + v (X2 - X0) + w (X3 - X0), NumPointsU x NumPointsV x NumPointsW
// points) in a new list-based view, one list per field the view has, every step. With
// Boundary, only the box's boundary: its 6 faces as quadrangles with outward normals
// (or the edges and end points of a flat or linear box); otherwise the whole box as
// hexahedra (quadrangles, lines). Without ConnectPoints (or a single point), points.
// Elements come in Gmsh's order (faces two by two: bottom and top, front and back,
// left and right). Points outside every element get zeros.
#include <fmt/format.h>

#include <array>

#include "post/plugins/plugin.h"
#include "post/plugins/probe.h"

namespace geovm::post {

namespace {

using Node = std::array<int, 3>;  // (i, j, k) grid indices

// The grid's points and the values of one field there.
struct BoxGrid {
  int n[3];
  int numComp = 1, steps = 0;
  std::vector<std::array<double, 3>> p;
  std::vector<std::vector<double>> v;
  size_t at(const Node& q) const { return size_t((q[0] * n[1] + q[1]) * n[2] + q[2]); }
};

// Adds the element of grid nodes `ids` to `out` (shape from the node count).
void addBoxElement(ListData& out, const BoxGrid& g, std::initializer_list<Node> ids) {
  std::vector<double> coords, vals;
  for (const Node& q : ids) coords.insert(coords.end(), g.p[g.at(q)].begin(), g.p[g.at(q)].end());
  for (int s = 0; s < g.steps; ++s)
    for (const Node& q : ids) {
      const double* v = g.v[g.at(q)].data() + size_t(s) * size_t(g.numComp);
      vals.insert(vals.end(), v, v + g.numComp);
    }
  Shape shape = ids.size() == 1   ? kPoint
                : ids.size() == 2 ? kLine
                : ids.size() == 4 ? kQuadrangle
                                  : kHexahedron;
  int field = g.numComp == 1 ? 0 : g.numComp == 3 ? 1 : 2;
  out.addElement(3 * shape + field, false, coords, vals);
}

// The grid node with index a on axis `ax`, b on axis `bx` and c on the third axis.
Node node(int ax, int a, int bx, int b, int c) {
  Node q{c, c, c};
  q[size_t(ax)] = a;
  q[size_t(bx)] = b;
  return q;
}

// Points: every grid point, or with `boundary` those of the faces, two by two.
void addPoints(ListData& out, const BoxGrid& g, bool boundary) {
  const int U = g.n[0], V = g.n[1], W = g.n[2];
  if (!boundary) {
    for (int i = 0; i < U; ++i)
      for (int j = 0; j < V; ++j)
        for (int m = 0; m < W; ++m) addBoxElement(out, g, {{i, j, m}});
    return;
  }
  for (int i = 0; i < U; ++i)
    for (int j = 0; j < V; ++j)
      addBoxElement(out, g, {{i, j, 0}}), addBoxElement(out, g, {{i, j, W - 1}});
  for (int i = 0; i < U; ++i)
    for (int j = 0; j < W; ++j)
      addBoxElement(out, g, {{i, 0, j}}), addBoxElement(out, g, {{i, V - 1, j}});
  for (int i = 0; i < V; ++i)
    for (int j = 0; j < W; ++j)
      addBoxElement(out, g, {{0, i, j}}), addBoxElement(out, g, {{U - 1, i, j}});
}

// A box with one axis `ax` of more than one point: lines along it, or its two ends.
void addLinear(ListData& out, const BoxGrid& g, bool boundary, int ax) {
  int last = g.n[ax] - 1;
  auto at = [&](int t) {
    Node q{0, 0, 0};
    q[size_t(ax)] = t;
    return q;
  };
  if (boundary) {
    addBoxElement(out, g, {at(0)});
    addBoxElement(out, g, {at(last)});
    return;
  }
  for (int t = 0; t < last; ++t) addBoxElement(out, g, {at(t), at(t + 1)});
}

// A flat box (axis `flat` of one point, axes a < b of more): quadrangles, or its 4 edges
// (the two along a, then the two along b).
void addFlat(ListData& out, const BoxGrid& g, bool boundary, int a, int b) {
  int na = g.n[a], nb = g.n[b];
  if (!boundary) {
    for (int i = 0; i + 1 < na; ++i)
      for (int j = 0; j + 1 < nb; ++j)
        addBoxElement(out, g,
                      {node(a, i, b, j, 0), node(a, i + 1, b, j, 0), node(a, i + 1, b, j + 1, 0),
                       node(a, i, b, j + 1, 0)});
    return;
  }
  for (int i = 0; i + 1 < na; ++i) {
    addBoxElement(out, g, {node(a, i, b, 0, 0), node(a, i + 1, b, 0, 0)});
    addBoxElement(out, g, {node(a, i, b, nb - 1, 0), node(a, i + 1, b, nb - 1, 0)});
  }
  for (int j = 0; j + 1 < nb; ++j) {
    addBoxElement(out, g, {node(a, 0, b, j, 0), node(a, 0, b, j + 1, 0)});
    addBoxElement(out, g, {node(a, na - 1, b, j, 0), node(a, na - 1, b, j + 1, 0)});
  }
}

// A full box: hexahedra, or the quadrangles of its 6 faces with outward normals.
void addSolid(ListData& out, const BoxGrid& g, bool boundary) {
  const int U = g.n[0], V = g.n[1], W = g.n[2];
  if (!boundary) {
    for (int i = 0; i + 1 < U; ++i)
      for (int j = 0; j + 1 < V; ++j)
        for (int m = 0; m + 1 < W; ++m)
          addBoxElement(out, g,
                        {{i, j, m},
                         {i + 1, j, m},
                         {i + 1, j + 1, m},
                         {i, j + 1, m},
                         {i, j, m + 1},
                         {i + 1, j, m + 1},
                         {i + 1, j + 1, m + 1},
                         {i, j + 1, m + 1}});
    return;
  }
  for (int i = 0; i + 1 < U; ++i)
    for (int j = 0; j + 1 < V; ++j) {
      addBoxElement(out, g, {{i, j, 0}, {i, j + 1, 0}, {i + 1, j + 1, 0}, {i + 1, j, 0}});
      int w = W - 1;
      addBoxElement(out, g, {{i, j, w}, {i + 1, j, w}, {i + 1, j + 1, w}, {i, j + 1, w}});
    }
  for (int i = 0; i + 1 < U; ++i)
    for (int j = 0; j + 1 < W; ++j) {
      addBoxElement(out, g, {{i, 0, j}, {i + 1, 0, j}, {i + 1, 0, j + 1}, {i, 0, j + 1}});
      int v = V - 1;
      addBoxElement(out, g, {{i, v, j}, {i, v, j + 1}, {i + 1, v, j + 1}, {i + 1, v, j}});
    }
  for (int i = 0; i + 1 < V; ++i)
    for (int j = 0; j + 1 < W; ++j) {
      addBoxElement(out, g, {{0, i, j}, {0, i, j + 1}, {0, i + 1, j + 1}, {0, i + 1, j}});
      int u = U - 1;
      addBoxElement(out, g, {{u, i, j}, {u, i + 1, j}, {u, i + 1, j + 1}, {u, i, j + 1}});
    }
}

void addBox(ListData& out, const BoxGrid& g, bool connect, bool boundary) {
  const int U = g.n[0], V = g.n[1], W = g.n[2];
  if (!connect || (U == 1 && V == 1 && W == 1)) return addPoints(out, g, boundary);
  if (U == 1 && V == 1) return addLinear(out, g, boundary, 2);
  if (U == 1 && W == 1) return addLinear(out, g, boundary, 1);
  if (V == 1 && W == 1) return addLinear(out, g, boundary, 0);
  if (U == 1) return addFlat(out, g, boundary, 1, 2);
  if (V == 1) return addFlat(out, g, boundary, 0, 2);
  if (W == 1) return addFlat(out, g, boundary, 0, 1);
  addSolid(out, g, boundary);
}

}  // namespace

void runCutBox(const PluginValues& v, PluginHost& host) {
  int n[3] = {v.integer("NumPointsU"), v.integer("NumPointsV"), v.integer("NumPointsW")};
  int index = pluginView(host, v.integer("View"));
  if (index < 0 || n[0] <= 0 || n[1] <= 0 || n[2] <= 0) return;
  std::shared_ptr<const ListData> d = host.listData(index);
  double X[4][3];
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < 3; ++c) X[k][c] = v.number(fmt::format("{}{}", char('X' + c), k));
  BoxGrid g{{n[0], n[1], n[2]}, 1, d->numTimeSteps, {}, {}};
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int m = 0; m < n[2]; ++m) {
        double t[3] = {n[0] > 1 ? double(i) / (n[0] - 1.) : 0.,
                       n[1] > 1 ? double(j) / (n[1] - 1.) : 0.,
                       n[2] > 1 ? double(m) / (n[2] - 1.) : 0.};
        std::array<double, 3> p;
        for (int c = 0; c < 3; ++c)
          p[size_t(c)] = X[0][c] + t[0] * (X[1][c] - X[0][c]) + t[1] * (X[2][c] - X[0][c]) +
                         t[2] * (X[3][c] - X[0][c]);
        g.p.push_back(p);
      }
  ViewProbe probe(*d);
  auto out = std::make_shared<ListData>();
  bool connect = v.number("ConnectPoints") != 0, boundary = v.number("Boundary") != 0;
  for (int nc : {1, 3, 9}) {
    if (!probe.has(nc)) continue;
    g.numComp = nc;
    g.v.assign(g.p.size(), {});
    for (size_t i = 0; i < g.p.size(); ++i) probe.search(nc, g.p[i].data(), g.v[i]);
    addBox(*out, g, connect, boundary);
  }
  out->name = d->name + "_CutBox";
  out->finalize();
  host.addView(out, d->name + "_CutBox.pos");
}

}  // namespace geovm::post
