// Plugin(Integrate), as Gmsh 4.8.4's: with OverTime < 0, one scalar point at the
// center of the view's bounding box holding, per time step, the integral of the view
// over its first-order elements of dimension `Dimension` (all when < 0): scalars
// integrated, vectors give the circulation along lines and the flux through surface
// elements, point values are summed (then the log says "sum" with every component);
// `Visible` leaves out the hidden entities of a mesh-based view. With OverTime >= 0,
// a view of the same elements holding the trapezoidal time integral of each node's
// scalar from step OverTime on.
#include <fmt/format.h>

#include "post/plugins/list_elements.h"
#include "post/plugins/plugin.h"
#include "post/plugins/shape_functions.h"

namespace geovm::post {

namespace {

// The integral of step `step` over the elements of `d`; `sum` tells point values were
// summed (their components in sumv).
double integrateStep(const ListData& d, int step, int dimension, bool& sum, double sumv[9]) {
  double res = 0;
  forEachListElement(d, [&](const ConstListElement& e) {
    if (step >= e.steps || (dimension > 0 && e.dim() != dimension)) return;
    if (e.nodes == 1) {
      sum = true;
      res += e.value(step, 0)[0];
      for (int c = 0; c < e.numComp; ++c) sumv[c] += e.value(step, 0)[c];
      return;
    }
    if (e.nodes != shapeNodes(e.shape, false)) return;  // Gmsh integrates first order only
    ElementGeometry g{e.shape, &e.x(0), &e.y(0), &e.z(0)};
    if (e.numComp == 1)
      res += integrateScalar(g, e.value(step, 0));
    else if (e.numComp == 3)
      res += integrateVector(g, e.value(step, 0));
  });
  return res;
}

// OverTime >= 0: the time integral of every node's value.
std::shared_ptr<ListData> integrateOverTime(const ListData& d, int from, int dimension,
                                            PluginHost& host) {
  auto out = std::make_shared<ListData>();
  std::vector<double> coords, vals;
  bool warned = false;
  forEachListElement(d, [&](const ConstListElement& e) {
    if (dimension > 0 && e.dim() != dimension) return;
    if (e.numComp != 1) {
      if (!warned) host.error("Can only integrate scalar views over time");
      warned = true;
      return;
    }
    coords.clear();
    for (int n = 0; n < e.nodes; ++n) coords.insert(coords.end(), {e.x(n), e.y(n), e.z(n)});
    vals.assign(size_t(e.nodes) * size_t(e.numComp), 0.);
    // As Gmsh: steps `from` to the one before the last.
    for (int s = from; s + 1 < d.numTimeSteps - 1 && s + 1 < e.steps; ++s) {
      double dt = d.time[size_t(s) + 1] - d.time[size_t(s)];
      for (int n = 0; n < e.nodes; ++n)
        vals[size_t(n)] += 0.5 * (e.value(s, n)[0] + e.value(s + 1, n)[0]) * dt;
    }
    out->addElement(e.list, d.lists[e.list].order2, coords, vals);
  });
  return out;
}

}  // namespace

void runIntegrate(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  int overTime = v.integer("OverTime"), dimension = v.integer("Dimension");
  bool visible = v.number("Visible") != 0;
  const View& view = host.view(index);
  std::shared_ptr<const ListData> d = shownListData(host, index, visible);
  std::shared_ptr<ListData> out;
  if (overTime < 0) {
    out = std::make_shared<ListData>();
    const BBox& b = view.data->bbox;
    std::vector<double> center = {(b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2,
                                  (b.min[2] + b.max[2]) / 2};
    std::vector<double> vals;
    for (int s = 0; s < view.data->numTimeSteps; ++s) {
      bool sum = false;
      double sumv[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
      double r = integrateStep(*d, s, dimension, sum, sumv);
      if (sum)
        host.info(fmt::format("Step {}: sum = {:g} {:g} {:g} {:g} {:g} {:g} {:g} {:g} {:g}", s,
                              sumv[0], sumv[1], sumv[2], sumv[3], sumv[4], sumv[5], sumv[6],
                              sumv[7], sumv[8]));
      else
        host.info(fmt::format("Step {}: integral = {:.16g}", s, r));
      vals.push_back(r);
    }
    if (!vals.empty()) out->addElement(0, false, center, vals);
    out->time = view.data->time;
  } else {
    out = integrateOverTime(*d, overTime, dimension, host);
  }
  out->name = view.name() + "_Integrate";
  out->finalize();
  int i = host.addView(out, view.name() + "_Integrate.pos");
  if (overTime < 0) host.setViewOption(i, "IntervalsType", 4);  // Numeric
}

}  // namespace geovm::post
