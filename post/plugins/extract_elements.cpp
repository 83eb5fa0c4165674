// Plugin(ExtractElements), as Gmsh 4.8.4's: a new list-based view with the elements of a
// view whose scalar values at step `TimeStep`, averaged over the element's nodes, lie in
// [MinVal, MaxVal) (every element when MinVal == MaxVal), of dimension `Dimension` (all
// when it is not positive), leaving out hidden entities of mesh-based views with
// `Visible`. The new view holds the values of step `TimeStep` only, or of every step
// when it is negative.
#include <fmt/format.h>

#include "post/plugins/list_elements.h"
#include "post/plugins/plugin.h"

namespace geovm::post {

void runExtractElements(const PluginValues& v, PluginHost& host) {
  double minVal = v.number("MinVal"), maxVal = v.number("MaxVal");
  int thisStep = v.integer("TimeStep"), dimension = v.integer("Dimension");
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  std::shared_ptr<const ListData> d = shownListData(host, index, v.number("Visible") != 0);
  if (thisStep > d->numTimeSteps - 1) {
    host.error(fmt::format("Invalid time step ({}) in View[{}]: using first step instead", thisStep,
                           index));
    thisStep = 0;
  }
  int step = thisStep < 0 ? 0 : thisStep;
  bool checkMinMax = minVal != maxVal;
  auto out = std::make_shared<ListData>();
  std::vector<double> coords, values;
  forEachListElement(*d, [&](const ConstListElement& e) {
    if (dimension > 0 && e.dim() != dimension) return;
    if (checkMinMax) {
      double mean = 0;
      for (int n = 0; n < e.nodes; ++n) mean += scalarOf(e.numComp, e.value(step, n));
      mean /= double(e.nodes);
      if (mean < minVal || mean >= maxVal) return;  // '>=': no element in two segments
    }
    coords.clear();
    values.clear();
    for (int n = 0; n < e.nodes; ++n) coords.insert(coords.end(), {e.x(n), e.y(n), e.z(n)});
    for (int s = 0; s < e.steps; ++s)
      if (thisStep < 0 || s == thisStep)
        values.insert(values.end(), e.value(s, 0), e.value(s, 0) + e.nodes * e.numComp);
    out->addElement(e.list, d->lists[size_t(e.list)].order2, coords, values);
  });
  if (thisStep >= 0)
    out->time = {d->time[size_t(thisStep)]};
  else
    out->time = d->time;
  out->name = d->name + "_ExtractElements";
  out->finalize();
  host.addView(out, d->name + "_ExtractElements.pos");
}

}  // namespace geovm::post
