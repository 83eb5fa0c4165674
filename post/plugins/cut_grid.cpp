// Plugin(CutGrid) and Plugin(Probe), as Gmsh 4.8.4's: the view's values at the points
// of a grid (X0 + u (X1 - X0) + v (X2 - X0), NumPointsU x NumPointsV points; connected
// into quadrangles, or lines when one count is 1, or left as points) or at one point,
// in a new list-based view, one list per field the view has (scalars, vectors,
// tensors), every step; points outside every element get zeros (see probe.h).
#include <fmt/format.h>

#include <array>
#include <cmath>

#include "common/source_loc.h"
#include "post/plugins/plugin.h"
#include "post/plugins/probe.h"

namespace geovm::post {

namespace {

// The grid's points and the values there (u-major), for one field.
struct Grid {
  int nu, nv, numComp;
  std::vector<std::array<double, 3>> p;
  std::vector<std::vector<double>> v;
  const std::array<double, 3>& at(int i, int j) const { return p[size_t(i * nv + j)]; }
  const std::vector<double>& val(int i, int j) const { return v[size_t(i * nv + j)]; }
};

// Adds the element of grid nodes `ids` ((i, j) pairs) to `out`.
void addGridElement(ListData& out, const Grid& g, Shape shape,
                    std::initializer_list<std::pair<int, int>> ids, int steps) {
  std::vector<double> coords, vals;
  for (auto [i, j] : ids) coords.insert(coords.end(), g.at(i, j).begin(), g.at(i, j).end());
  for (int s = 0; s < steps; ++s)
    for (auto [i, j] : ids) {
      const double* v = g.val(i, j).data() + size_t(s) * size_t(g.numComp);
      vals.insert(vals.end(), v, v + g.numComp);
    }
  int field = g.numComp == 1 ? 0 : g.numComp == 3 ? 1 : 2;
  out.addElement(3 * shape + field, false, coords, vals);
}

void addGrid(ListData& out, const Grid& g, bool connect, int steps) {
  if (!connect || (g.nu == 1 && g.nv == 1)) {
    for (int i = 0; i < g.nu; ++i)
      for (int j = 0; j < g.nv; ++j) addGridElement(out, g, kPoint, {{i, j}}, steps);
  } else if (g.nu == 1) {
    for (int j = 0; j + 1 < g.nv; ++j) addGridElement(out, g, kLine, {{0, j}, {0, j + 1}}, steps);
  } else if (g.nv == 1) {
    for (int i = 0; i + 1 < g.nu; ++i) addGridElement(out, g, kLine, {{i, 0}, {i + 1, 0}}, steps);
  } else {
    for (int i = 0; i + 1 < g.nu; ++i)
      for (int j = 0; j + 1 < g.nv; ++j)
        addGridElement(out, g, kQuadrangle, {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}},
                       steps);
  }
}

}  // namespace

// The most points a grid may have: far beyond a picture's resolution; more is a mistake
// that would only exhaust the memory.
constexpr double kMaxGridPoints = 1e8;

void runCutGrid(const PluginValues& v, PluginHost& host) {
  const double nuv = v.number("NumPointsU"), nvv = v.number("NumPointsV");
  if (!(nuv * nvv <= kMaxGridPoints) || !(std::abs(nuv) <= kMaxGridPoints) ||
      !(std::abs(nvv) <= kMaxGridPoints))
    throw ScriptError(
        fmt::format("Plugin(CutGrid): a grid of {:g} x {:g} points (at most {:g} in all)", nuv, nvv,
                    kMaxGridPoints));
  int nu = int(nuv), nv = int(nvv);
  int index = pluginView(host, v.integer("View"));
  if (index < 0 || nu <= 0 || nv <= 0) return;
  std::shared_ptr<const ListData> d = host.listData(index);
  double X[3][3];
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) X[k][c] = v.number(fmt::format("{}{}", char('X' + c), k));
  ViewProbe probe(*d);
  auto out = std::make_shared<ListData>();
  for (int nc : {1, 3, 9}) {
    if (!probe.has(nc)) continue;
    Grid g{nu, nv, nc, {}, {}};
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        double a = nu > 1 ? double(i) / (nu - 1.) : 0., b = nv > 1 ? double(j) / (nv - 1.) : 0.;
        std::array<double, 3> p;
        for (int c = 0; c < 3; ++c)
          p[c] = X[0][c] + a * (X[1][c] - X[0][c]) + b * (X[2][c] - X[0][c]);
        g.p.push_back(p);
        g.v.emplace_back();
        probe.search(nc, p.data(), g.v.back());
      }
    addGrid(*out, g, v.number("ConnectPoints") != 0, d->numTimeSteps);
  }
  out->name = d->name + "_CutGrid";
  out->finalize();
  host.addView(out, d->name + "_CutGrid.pos");
}

void runProbe(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  std::shared_ptr<const ListData> d = host.listData(index);
  double p[3] = {v.number("X"), v.number("Y"), v.number("Z")};
  ViewProbe probe(*d);
  auto out = std::make_shared<ListData>();
  std::vector<double> vals;
  for (int nc : {1, 3, 9})
    if (probe.search(nc, p, vals))
      out->addElement(nc == 1 ? 0 : nc == 3 ? 1 : 2, false, {p, 3}, vals);
  out->time = d->time;
  out->name = d->name + "_Probe";
  out->finalize();
  host.addView(out, d->name + "_Probe.pos");
}

}  // namespace geovm::post
