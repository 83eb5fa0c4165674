// Point queries in list-based views (see probe.h).
#include "post/plugins/probe.h"

#include <algorithm>

#include "post/plugins/list_elements.h"
#include "post/plugins/shape_functions.h"

namespace geovm::post {

namespace {

constexpr Shape kSearchOrder[] = {kTetrahedron, kHexahedron, kPrism, kPyramid,
                                  kTriangle,    kQuadrangle, kLine,  kPoint};

int fieldOf(int numComp) { return numComp == 1 ? 0 : numComp == 3 ? 1 : 2; }

}  // namespace

bool ViewProbe::has(int numComp) const {
  for (Shape s : kSearchOrder)
    if (d_.lists[3 * s + fieldOf(numComp)].count) return true;
  return false;
}

bool ViewProbe::search(int numComp, const double p[3], std::vector<double>& values) const {
  int steps = d_.numTimeSteps;
  values.assign(size_t(steps) * size_t(numComp), 0.);
  for (Shape s : kSearchOrder) {
    const ElementList& l = d_.lists[3 * s + fieldOf(numComp)];
    if (!l.count || l.nodes != shapeNodes(s, false)) continue;
    int nn = l.nodes;
    for (size_t e = 0; e < l.count; ++e) {
      const double* x = l.data.data() + e * size_t(l.stride);
      bool out = false;
      for (int k = 0; k < 3 && !out; ++k) {
        const double* c = x + k * nn;
        double lo = *std::min_element(c, c + nn), hi = *std::max_element(c, c + nn);
        double tol = 1e-6 * std::max(1., hi - lo);
        out = p[k] < lo - tol || p[k] > hi + tol;
      }
      if (out) continue;
      double uvw[3], N[8];
      if (!locate({s, x, x + nn, x + 2 * nn}, p, uvw, N)) continue;
      int es = std::min(steps, (l.stride - 3 * nn) / (nn * numComp));
      const double* v = x + 3 * nn;
      for (int st = 0; st < es; ++st)
        for (int c = 0; c < numComp; ++c) {
          double sum = 0;
          for (int n = 0; n < nn; ++n) sum += N[n] * v[(size_t(st) * nn + n) * numComp + c];
          values[size_t(st) * numComp + c] = sum;
        }
      return true;
    }
  }
  return false;
}

}  // namespace geovm::post
