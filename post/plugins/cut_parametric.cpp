// Plugin(CutParametric), as Gmsh 4.8.4's: the view's values at the points (X(u,v),
// Y(u,v), Z(u,v)) of the three expressions (MathEval language, variables u and v) for
// NumPointsU values of u in [MinU, MaxU] and NumPointsV values of v in [MinV, MaxV], in
// a new list-based view: points, or with ConnectPoints lines joining consecutive points
// (when one count is 1) or quadrangles (u-major grid), one list per field the view has
// (scalars, vectors, tensors), every step; points outside every element get zeros.
#include <fmt/format.h>

#include <array>

#include "mesh/fields/field_expr.h"
#include "post/plugins/plugin.h"
#include "post/plugins/probe.h"

namespace geovm::post {

namespace {

// The parameter of point i of n in [lo, hi] (lo alone when n is 1).
double parameter(double lo, double hi, int n, int i) {
  return n == 1 ? lo : lo + double(i) / double(n - 1) * (hi - lo);
}

// The curve or surface's points, u-major; false (after Gmsh's error lines) when an
// expression does not compile.
bool parametricPoints(const PluginValues& v, PluginHost& host, int nu, int nv,
                      std::vector<std::array<double, 3>>& pts) {
  constexpr const char* kVars[] = {"u", "v"};
  mesh::FieldExpression f[3];
  for (int k = 0; k < 3; ++k) {
    std::string err, src = v.string(std::string(1, char('X' + k)));
    if (!f[k].compile(src, err, kVars)) {
      host.error(err);
      host.error(src);
      return false;
    }
  }
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      double uv[2] = {parameter(v.number("MinU"), v.number("MaxU"), nu, i),
                      parameter(v.number("MinV"), v.number("MaxV"), nv, j)};
      std::array<double, 3> p;
      for (int k = 0; k < 3; ++k) p[size_t(k)] = f[k].eval(0, 0, 0, nullptr, uv);
      pts.push_back(p);
    }
  return true;
}

// Adds the element of points `ids` (indices into pts/vals) to the list `list`.
void addElement(ListData& out, int list, const std::vector<std::array<double, 3>>& pts,
                const std::vector<std::vector<double>>& vals, std::initializer_list<size_t> ids,
                int steps, int nc) {
  std::vector<double> coords, values;
  for (size_t i : ids) coords.insert(coords.end(), pts[i].begin(), pts[i].end());
  for (int s = 0; s < steps; ++s)
    for (size_t i : ids)
      values.insert(values.end(), vals[i].begin() + s * nc, vals[i].begin() + (s + 1) * nc);
  out.addElement(list, false, coords, values);
}

}  // namespace

void runCutParametric(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  int nu = v.integer("NumPointsU"), nv = v.integer("NumPointsV");
  bool connect = v.number("ConnectPoints") != 0 && (nu >= 2 || nv >= 2);
  std::vector<std::array<double, 3>> pts;
  if (nu <= 0 || nv <= 0 || !parametricPoints(v, host, nu, nv, pts)) return;
  std::shared_ptr<const ListData> d = host.listData(index);
  ViewProbe probe(*d);
  auto out = std::make_shared<ListData>();
  int steps = d->numTimeSteps;
  for (int nc : {1, 3, 9}) {
    if (!probe.has(nc)) continue;
    int field = nc == 1 ? 0 : nc == 3 ? 1 : 2;
    std::vector<std::vector<double>> vals(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) probe.search(nc, pts[i].data(), vals[i]);
    if (!connect) {
      for (size_t i = 0; i < pts.size(); ++i)
        addElement(*out, 3 * kPoint + field, pts, vals, {i}, steps, nc);
    } else if (nu == 1 || nv == 1) {
      for (size_t i = 1; i < pts.size(); ++i)
        addElement(*out, 3 * kLine + field, pts, vals, {i - 1, i}, steps, nc);
    } else {
      for (int i = 0; i + 1 < nu; ++i)
        for (int j = 0; j + 1 < nv; ++j) {
          size_t p = size_t(i * nv + j), n = size_t(nv);
          addElement(*out, 3 * kQuadrangle + field, pts, vals, {p, p + 1, p + n + 1, p + n}, steps,
                     nc);
        }
    }
  }
  out->name = d->name + "_CutParametric";
  out->finalize();
  host.addView(out, d->name + "_CutParametric.pos");
}

}  // namespace geovm::post
