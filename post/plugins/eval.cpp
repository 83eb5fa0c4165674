// Plugin(MathEval) (a new list-based view from expressions of a view's values) and
// Plugin(ModifyComponents) (a view's values changed in place by expressions), as Gmsh
// 4.8.4's: the expressions see x, y, z, the components v0..v8 of the view and w0..w8 of
// `OtherView` (the same elements, the same node; ModifyComponents also Time and
// TimeStep), in the MathEval language of the size fields (mesh/fields/field_expr.h).
// Another view on a different grid would need Gmsh's interpolation: an error for now.
#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "mesh/fields/field_expr.h"
#include "post/plugins/list_elements.h"
#include "post/plugins/plugin.h"

namespace geovm::post {

namespace {

constexpr const char* kMathEvalVars[] = {"v0", "v1", "v2", "v3", "v4", "v5", "v6", "v7", "v8",
                                         "w0", "w1", "w2", "w3", "w4", "w5", "w6", "w7", "w8"};
constexpr const char* kModifyVars[] = {"Time", "TimeStep", "v0", "v1", "v2", "v3", "v4",
                                       "v5",   "v6",       "v7", "v8", "w0", "w1", "w2",
                                       "w3",   "w4",       "w5", "w6", "w7", "w8"};

// Compiles the expressions; on an error says so as Gmsh does (the message, the
// expression) and returns false.
bool compileAll(const std::vector<std::string>& src, std::span<const char* const> vars,
                std::vector<mesh::FieldExpression>& out, PluginHost& host) {
  out.assign(src.size(), {});
  for (size_t i = 0; i < src.size(); ++i) {
    std::string err;
    if (!out[i].compile(src[i], err, vars)) {
      host.error(err);
      host.error(src[i]);
      return false;
    }
  }
  return true;
}

// The elements of a list-based view in order (to pair them with another view's).
std::vector<ConstListElement> elementsOf(const ListData& d) {
  std::vector<ConstListElement> out;
  forEachListElement(d, [&](const ConstListElement& e) { out.push_back(e); });
  return out;
}

// Copies `n` components of `from` into `to` (9 values, the rest 0).
void load9(const double* from, int n, double* to) {
  std::fill(to, to + 9, 0.);
  std::copy(from, from + std::min(n, 9), to);
}

// The view's other view for w0..w8, -1 after an error.
int otherViewOf(PluginHost& host, int other, int self) {
  if (other < 0) return self;
  if (other >= host.numViews()) {
    host.error(fmt::format("View[{}] does not exist: using self", other));
    return self;
  }
  return other;
}

// The other view's step: -1 (the same step) only when both have as many steps.
int otherStep(PluginHost& host, int step, int steps, int otherIndex) {
  const View& other = host.view(otherIndex);
  if (step < 0 && other.data->numTimeSteps != steps) {
    host.error("Number of time steps don't match: using step 0");
    return 0;
  }
  if (step > other.data->numTimeSteps - 1) {
    host.error(
        fmt::format("Invalid time step ({}) in View[{}]: using step 0 instead", step, otherIndex));
    return 0;
  }
  return step;
}

void differentGrids(PluginHost& host) {
  host.error(
      "Other view based on different grid: interpolating between grids is not implemented "
      "yet (the other view must have the same elements)");
}

}  // namespace

void runMathEval(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  int otherIndex = v.integer("OtherView");
  if (otherIndex >= 0 && otherIndex >= host.numViews()) {
    host.error(fmt::format("MathEval plugin could not find other view {}", otherIndex));
    return;
  }
  if (otherIndex < 0) otherIndex = index;
  if (v.number("ForceInterpolation") != 0) return differentGrids(host);
  if (v.number("PhysicalRegion") > 0)
    return host.error("Plugin(MathEval).PhysicalRegion is not implemented yet");
  std::shared_ptr<const ListData> d1 = host.listData(index), d2 = host.listData(otherIndex);
  int steps = d1->numTimeSteps;
  int otherTs = otherStep(host, v.integer("OtherTimeStep"), steps, otherIndex);

  std::vector<std::string> expr(9);
  for (int i = 0; i < 9; ++i) expr[size_t(i)] = v.string(fmt::format("Expression{}", i));
  int nc2 = 1;
  if (std::any_of(expr.begin() + 3, expr.end(), [](auto& s) { return !s.empty(); }))
    nc2 = 9;
  else if (!expr[1].empty() || !expr[2].empty())
    nc2 = 3;
  expr.resize(size_t(nc2));
  for (std::string& e : expr)
    if (e.empty() && nc2 > 1) e = "0";
  std::vector<mesh::FieldExpression> f;
  if (!compileAll(expr, kMathEvalVars, f, host)) return;

  int timeStep = v.integer("TimeStep");
  if (timeStep > steps - 1) {
    host.error(fmt::format("Invalid time step ({}) in View[{}]: using all steps instead", timeStep,
                           index));
    timeStep = -1;
  }
  int beg = timeStep < 0 ? 0 : timeStep, end = timeStep < 0 ? steps : timeStep + 1;
  std::vector<ConstListElement> others = elementsOf(*d2);
  if (others.size() != d1->numElements()) return differentGrids(host);

  auto out = std::make_shared<ListData>();
  int field = nc2 == 1 ? 0 : nc2 == 3 ? 1 : 2;
  size_t k = 0;
  std::vector<double> coords, vals;
  forEachListElement(*d1, [&](const ConstListElement& e) {
    const ConstListElement& o = others[k++];
    coords.clear();
    vals.clear();
    for (int n = 0; n < e.nodes; ++n) coords.insert(coords.end(), {e.x(n), e.y(n), e.z(n)});
    std::array<double, 18> vars{};
    for (int s = beg; s < end; ++s)
      for (int n = 0; n < e.nodes; ++n) {
        load9(e.value(s, n), e.numComp, vars.data());
        int s2 = otherTs < 0 ? s : otherTs;
        if (s2 < o.steps && n < o.nodes) load9(o.value(s2, n), o.numComp, vars.data() + 9);
        for (const mesh::FieldExpression& fe : f)
          vals.push_back(fe.eval(e.x(n), e.y(n), e.z(n), nullptr, vars.data()));
      }
    out->addElement(3 * e.shape + field, d1->lists[e.list].order2, coords, vals);
  });
  for (int s = beg; s < end; ++s) out->time.push_back(d1->time[size_t(s)]);
  out->name = d1->name + "_MathEval";
  out->finalize();
  host.addView(out, d1->name + "_MathEval.pos");
}

namespace {

// ModifyComponents on a list-based view: every node of every element at the steps asked.
void modifyList(ListData& d, const ListData& other, int timeStep, int otherTs,
                const std::vector<mesh::FieldExpression>& f, const std::vector<bool>& set,
                PluginHost& host) {
  std::vector<ConstListElement> others = elementsOf(other);
  if (others.size() != d.numElements()) return differentGrids(host);
  for (int s = 0; s < d.numTimeSteps; ++s) {
    if (timeStep >= 0 && s != timeStep) continue;
    size_t k = 0;
    forEachListElement(d, [&](const ListElement& e) {
      const ConstListElement& o = others[k++];
      std::array<double, 20> vars{};
      vars[0] = d.time[size_t(s)];
      vars[1] = s;
      int s2 = otherTs < 0 ? s : otherTs;
      for (int n = 0; n < e.nodes && s < e.steps; ++n) {
        double* val = e.value(s, n);
        load9(val, e.numComp, vars.data() + 2);
        if (s2 < o.steps && n < o.nodes) load9(o.value(s2, n), o.numComp, vars.data() + 11);
        double res[9];
        for (int c = 0; c < e.numComp; ++c)
          res[c] = set[size_t(c)] ? f[size_t(c)].eval(e.x(n), e.y(n), e.z(n), nullptr, vars.data())
                                  : val[c];
        std::copy(res, res + e.numComp, val);
      }
    });
  }
  d.finalize();
}

}  // namespace

// In modify_model.cpp: ModifyComponents on a mesh-based view.
void modifyModel(ModelData& d, const ModelData* other, int timeStep, int otherTs,
                 const std::vector<mesh::FieldExpression>& f, const std::vector<bool>& set,
                 PluginHost& host);

void runModifyComponents(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  View& view = host.view(index);
  int steps = view.data->numTimeSteps;
  int timeStep = v.integer("TimeStep");
  if (timeStep > steps - 1) {
    host.error(
        fmt::format("Invalid time step ({}) in View[{}]: using step 0 instead", timeStep, index));
    timeStep = 0;
  }
  int otherIndex = otherViewOf(host, v.integer("OtherView"), index);
  View& other = host.view(otherIndex);
  int otherTs = otherStep(host, v.integer("OtherTimeStep"), steps, otherIndex);
  if (v.number("ForceInterpolation") != 0) return differentGrids(host);
  std::vector<std::string> expr(9);
  std::vector<bool> set(9);
  for (int i = 0; i < 9; ++i) {
    expr[size_t(i)] = v.string(fmt::format("Expression{}", i));
    set[size_t(i)] = !expr[size_t(i)].empty();
    if (expr[size_t(i)].empty()) expr[size_t(i)] = "0.";
  }
  std::vector<mesh::FieldExpression> f;
  if (!compileAll(expr, kModifyVars, f, host)) return;
  if (ListData* d = view.list()) {
    std::shared_ptr<const ListData> o = host.listData(otherIndex);
    // The same view: its values before each node's change (read node by node).
    return modifyList(*d, *o, timeStep, otherTs, f, set, host);
  }
  const ModelData* o = other.model();
  if (otherIndex != index && (!o || o->kind != view.model()->kind)) return differentGrids(host);
  modifyModel(*view.model(), otherIndex == index ? nullptr : o, timeStep, otherTs, f, set, host);
}

}  // namespace geovm::post
