// The elements of a list-based view as the plugins read and change them: one element of
// one list, its node coordinates (stored x of every node, then y, then z) and its values
// by time step, node and component, visited in Gmsh's list order (SP VP TP SL ... TY),
// which is the order of Gmsh's PViewDataList elements.
#pragma once
#include <cstddef>
#include <type_traits>

#include "post/views/list_data.h"

namespace geovm::post {

// The dimension of a shape (points 0, lines 1, triangles and quadrangles 2, others 3).
constexpr int shapeDim(Shape s) {
  return s == kPoint ? 0 : s == kLine ? 1 : s <= kQuadrangle ? 2 : 3;
}

// T is double (a view the plugin changes) or const double (one it reads).
template <class T>
struct BasicListElement {
  int list = 0;
  Shape shape = kPoint;
  int nodes = 0, numComp = 1, steps = 0;
  size_t index = 0;  // in its list
  T* p = nullptr;

  T& x(int n) const { return p[n]; }
  T& y(int n) const { return p[nodes + n]; }
  T& z(int n) const { return p[2 * nodes + n]; }
  // The numComp values of node `node` at step `step`.
  T* value(int step, int node) const {
    return p + 3 * nodes + (size_t(step) * size_t(nodes) + size_t(node)) * size_t(numComp);
  }
  int dim() const { return shapeDim(shape); }
};
using ListElement = BasicListElement<double>;
using ConstListElement = BasicListElement<const double>;

// Calls f(element) for every element of `d` (a ListData or a const one), list by list.
template <class D, class F>
void forEachListElement(D& d, F f) {
  using T = std::conditional_t<std::is_const_v<D>, const double, double>;
  for (int list = 0; list < kNumLists; ++list) {
    auto& l = d.lists[list];
    if (!l.count) continue;
    BasicListElement<T> e;
    e.list = list;
    e.shape = listShape(list);
    e.nodes = l.nodes;
    e.numComp = listComponents(list);
    e.steps = (l.stride - 3 * l.nodes) / (l.nodes * e.numComp);
    for (size_t i = 0; i < l.count; ++i) {
      e.index = i;
      e.p = l.data.data() + i * size_t(l.stride);
      f(e);
    }
  }
}

}  // namespace geovm::post
