// Plugins Scal2Vec and Scal2Tens, as Gmsh 4.8.4's: a new list-based view "NameNewView"
// on the elements of the first view given, whose components are the first component of
// the views ViewX, ViewY, ViewZ (Scal2Vec) or View0..View8 (Scal2Tens, the first
// NumberOfComponents of them); a component whose view is -1 is 0. Scal2Tens with a
// number of components other than 1, 3 or 9 gives an empty view, as Gmsh (it has no
// list for them). The views must have the same elements (Gmsh reads them element by
// element, in order).
#include <fmt/format.h>

#include "post/plugins/numerical.h"

namespace geovm::post {

namespace {

// Builds the view of `views.size()` components (-1: zeros) named `name`.
void combineScalars(const char* plugin, const std::vector<int>& views, const std::string& name,
                    PluginHost& host) {
  std::vector<std::shared_ptr<const ListData>> data(views.size());
  std::vector<std::vector<ConstListElement>> elements(views.size());
  int ref = -1;
  for (size_t c = 0; c < views.size(); ++c) {
    if (views[c] < 0) continue;
    if (pluginView(host, views[c]) < 0)
      return host.error(fmt::format("{} plugin could not find View '{}'", plugin, views[c]));
    data[c] = host.listData(views[c]);
    forEachListElement(*data[c], [&](const ConstListElement& e) { elements[c].push_back(e); });
    if (ref < 0) ref = int(c);
  }
  if (ref < 0) return host.error(fmt::format("{} plugin could not find any view.", plugin));
  const ListData& d = *data[size_t(ref)];
  for (size_t c = 0; c < views.size(); ++c)
    if (data[c] && elements[c].size() != d.numElements())
      return host.error(fmt::format(
          "{} plugin: View[{}] has {} elements where View[{}] has {} (the views must have the "
          "same elements)",
          plugin, views[c], elements[c].size(), views[size_t(ref)], d.numElements()));
  auto out = std::make_shared<ListData>();
  int numComp = int(views.size());
  std::vector<double> coords, vals;
  size_t k = 0;
  forEachListElement(d, [&](const ConstListElement& e) {
    size_t i = k++;
    int list = listOf(e.shape, numComp);
    if (list < 0) return;
    interleavedCoords(e, coords);
    vals.clear();
    for (int s = 0; s < e.steps; ++s)
      for (int n = 0; n < e.nodes; ++n)
        for (size_t c = 0; c < views.size(); ++c) {
          const ConstListElement* o = data[c] ? &elements[c][i] : nullptr;
          vals.push_back(o && s < o->steps && n < o->nodes ? o->value(s, n)[0] : 0.);
        }
    out->addElement(list, d.lists[e.list].order2, coords, vals);
  });
  out->time = d.time;
  addNamedView(host, out, name);
}

}  // namespace

void runScal2Vec(const PluginValues& v, PluginHost& host) {
  std::vector<int> views = {v.integer("ViewX"), v.integer("ViewY"), v.integer("ViewZ")};
  combineScalars("Scal2Vec", views, v.string("NameNewView"), host);
}

void runScal2Tens(const PluginValues& v, PluginHost& host) {
  int numComp = v.integer("NumberOfComponents");
  if (numComp < 1 || numComp > 9)
    return host.error(fmt::format(
        "Scal2Tens plugin: NumberOfComponents must be between 1 and 9 (not '{}')", numComp));
  std::vector<int> views;
  for (int c = 0; c < numComp; ++c) views.push_back(v.integer(fmt::format("View{}", c)));
  combineScalars("Scal2Tens", views, v.string("NameNewView"), host);
}

}  // namespace geovm::post
