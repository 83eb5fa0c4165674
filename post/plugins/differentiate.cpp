// Plugins Gradient, Curl and Divergence, as Gmsh 4.8.4's: a new list-based view of the
// same elements holding, at each node and time step, the derivative of the view's
// first-order interpolation at that node (shape-function derivatives through the inverse
// Jacobian, completed by normals on line and surface elements). Gradient turns scalars
// into vectors and vectors into tensors (row c: the gradient of component c); Curl
// (vectors to vectors) and Divergence (vectors to scalars) read vector views only.
// Elements of another kind are left out. The new view is "<name>_Gradient" etc.
#include <fmt/format.h>

#include "post/plugins/numerical.h"
#include "post/plugins/shape_functions.h"

namespace geovm::post {

namespace {

enum class Derivative { kGradient, kCurl, kDivergence };

// The reference derivatives of the shape functions and the inverse Jacobian at a node.
struct NodeJacobian {
  double dN[8][3], inv[3][3];
};

// The gradient of component c at a node (Gmsh's interpolateGrad, in its order).
void gradient(const ConstListElement& e, const NodeJacobian& j, int step, int c, double f[3]) {
  double dfdu[3] = {0, 0, 0};
  for (int i = 0; i < shapeNodes(e.shape, false); ++i) {
    double val = e.value(step, i)[c];
    for (int k = 0; k < 3; ++k) dfdu[k] += val * j.dN[i][k];
  }
  for (int k = 0; k < 3; ++k)
    f[k] = j.inv[k][0] * dfdu[0] + j.inv[k][1] * dfdu[1] + j.inv[k][2] * dfdu[2];
}

// The derivative of the element's values at step `step` at a node, appended to out.
void appendDerivative(Derivative kind, const ConstListElement& e, const NodeJacobian& j, int step,
                      std::vector<double>& out) {
  double g[9][3];  // g[c]: the gradient of component c
  for (int c = 0; c < e.numComp; ++c) gradient(e, j, step, c, g[c]);
  switch (kind) {
    case Derivative::kGradient:
      for (int c = 0; c < e.numComp; ++c) out.insert(out.end(), {g[c][0], g[c][1], g[c][2]});
      return;
    case Derivative::kCurl:  // written as Gmsh's (its signed zeros included)
      out.insert(out.end(), {g[2][1] - g[1][2], -(g[2][0] - g[0][2]), g[1][0] - g[0][1]});
      return;
    case Derivative::kDivergence: out.push_back(g[0][0] + g[1][1] + g[2][2]); return;
  }
}

void runDerivative(Derivative kind, const char* suffix, const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  std::shared_ptr<const ListData> d = host.listData(index);
  auto out = std::make_shared<ListData>();
  std::vector<double> coords, vals;
  int singular = 0;
  forEachListElement(*d, [&](const ConstListElement& e) {
    if (kind == Derivative::kGradient ? e.numComp == 9 : e.numComp != 3) return;
    int comps = kind == Derivative::kDivergence ? 1 : kind == Derivative::kCurl ? 3 : 3 * e.numComp;
    interleavedCoords(e, coords);
    ElementGeometry geo{e.shape, &e.x(0), &e.y(0), &e.z(0)};
    // The Jacobian at each node, then the derivatives step by step.
    std::vector<NodeJacobian> jac(size_t(e.nodes));
    for (int n = 0; n < e.nodes; ++n)
      if (!nodeJacobian(geo, n, jac[size_t(n)].dN, jac[size_t(n)].inv)) ++singular;
    vals.clear();
    for (int s = 0; s < e.steps; ++s)
      for (int n = 0; n < e.nodes; ++n) appendDerivative(kind, e, jac[size_t(n)], s, vals);
    out->addElement(listOf(e.shape, comps), d->lists[e.list].order2, coords, vals);
  });
  if (singular) host.error(fmt::format("Singular matrix 3x3 ({} nodes)", singular));
  out->time = d->time;
  addNamedView(host, out, d->name + suffix);
}

}  // namespace

void runGradient(const PluginValues& v, PluginHost& host) {
  runDerivative(Derivative::kGradient, "_Gradient", v, host);
}
void runCurl(const PluginValues& v, PluginHost& host) {
  runDerivative(Derivative::kCurl, "_Curl", v, host);
}
void runDivergence(const PluginValues& v, PluginHost& host) {
  runDerivative(Derivative::kDivergence, "_Divergence", v, host);
}

int addNamedView(PluginHost& host, const std::shared_ptr<ListData>& out, const std::string& name) {
  out->name = name;
  out->finalize();
  return host.addView(out, name + ".pos");
}

ListData* inPlaceList(PluginHost& host, int index, const char* plugin) {
  ListData* d = host.view(index).list();
  if (!d)
    host.error(
        fmt::format("Plugin({}) on a mesh-based view is not implemented yet (View[{}] "
                    "is mesh-based)",
                    plugin, index));
  return d;
}

}  // namespace geovm::post
