// Plugin(MinMax), as Gmsh 4.8.4's: two new views, "<name>_Min" and "<name>_Max", with
// the smallest and largest scalar value of the view's nodes (vector norm, von Mises):
// per step on one point at the center of the view's box (OverTime 0), per step on a
// point at the first node reaching it (Argument 1), or over all steps with the time of
// the step (OverTime 1; with Argument too, Gmsh 4.8.4 gives the value no point: both
// views are empty). Visible leaves out hidden entities of mesh-based views. Both views'
// IntervalsType is Numeric, as in Gmsh.
#include <fmt/format.h>

#include "post/plugins/list_elements.h"
#include "post/plugins/plugin.h"

namespace geovm::post {

void runMinMax(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  bool overTime = v.number("OverTime") != 0, argument = v.number("Argument") != 0;
  const View& view = host.view(index);
  std::shared_ptr<const ListData> d = shownListData(host, index, v.number("Visible") != 0);
  auto lo = std::make_shared<ListData>(), hi = std::make_shared<ListData>();
  const BBox& b = view.data->bbox;
  std::vector<double> center = {(b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2,
                                (b.min[2] + b.max[2]) / 2};
  std::vector<double> loVals, hiVals;
  double min = 1e200, max = -1e200, timeMin = 0, timeMax = 0;
  for (int s = 0; s < d->numTimeSteps; ++s) {
    double smin = 1e200, smax = -1e200, pmin[3] = {0, 0, 0}, pmax[3] = {0, 0, 0};
    forEachListElement(*d, [&](const ConstListElement& e) {
      if (s >= e.steps) return;
      for (int n = 0; n < e.nodes; ++n) {
        double val = scalarOf(e.numComp, e.value(s, n));
        if (val < smin) smin = val, pmin[0] = e.x(n), pmin[1] = e.y(n), pmin[2] = e.z(n);
        if (val > smax) smax = val, pmax[0] = e.x(n), pmax[1] = e.y(n), pmax[2] = e.z(n);
      }
    });
    if (overTime) {
      if (smin < min) min = smin, timeMin = d->time[size_t(s)];
      if (smax > max) max = smax, timeMax = d->time[size_t(s)];
    } else if (argument) {
      lo->addElement(0, false, pmin, {&smin, 1});
      hi->addElement(0, false, pmax, {&smax, 1});
    } else {
      loVals.push_back(smin);
      hiVals.push_back(smax);
      lo->time.push_back(d->time[size_t(s)]);
      hi->time.push_back(d->time[size_t(s)]);
    }
  }
  if (overTime && argument) {  // as Gmsh: the value has no point, the views stay empty
    loVals.clear();
    hiVals.clear();
  } else if (overTime) {
    loVals = {min};
    hiVals = {max};
    lo->time = {timeMin};
    hi->time = {timeMax};
  }
  if (!argument && !loVals.empty()) {
    lo->addElement(0, false, center, loVals);
    hi->addElement(0, false, center, hiVals);
  }
  for (auto [data, suffix] : {std::pair{lo, "_Min"}, std::pair{hi, "_Max"}}) {
    data->name = d->name + suffix;
    data->finalize();
    int i = host.addView(data, d->name + suffix + ".pos");
    host.setViewOption(i, "IntervalsType", 4);  // Numeric
  }
}

}  // namespace geovm::post
