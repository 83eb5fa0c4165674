// The view sampler (see view_sampler.h).
#include "post/views/view_sampler.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace geovm::post {

namespace {

// Simplices of one dimension (nodes per simplex: dim + 1), each node x, y, z and its
// `values` values (1 for scalars, 9 for tensors), and their grid.
struct Simplices {
  int nodes = 0;
  int values = 1;
  std::vector<double> p;    // 3 + values doubles per node
  std::vector<double> box;  // 6 per simplex (min xyz, max xyz), expanded by 5%
  double lo[3] = {0, 0, 0}, cell[3] = {1, 1, 1};
  int n[3] = {1, 1, 1};
  std::vector<uint32_t> start, items;  // cell c holds items[start[c] .. start[c + 1])

  size_t width() const { return 3 + size_t(values); }
  size_t count() const { return nodes ? p.size() / (width() * size_t(nodes)) : 0; }
  int cellOf(int k, double x) const {
    return std::clamp(int(std::floor((x - lo[k]) / cell[k])), 0, n[k] - 1);
  }
  void build();
  // The values interpolated at q (values of them) in the first simplex containing it.
  bool find(const double q[3], double tol, double* v) const;
};

void Simplices::build() {
  size_t m = count();
  if (!m) return;
  double hi[3] = {-1e300, -1e300, -1e300};
  for (int k = 0; k < 3; ++k) lo[k] = 1e300;
  box.resize(6 * m);
  for (size_t s = 0; s < m; ++s) {
    double* b = &box[6 * s];
    for (int k = 0; k < 3; ++k) b[k] = 1e300, b[3 + k] = -1e300;
    for (int i = 0; i < nodes; ++i)
      for (int k = 0; k < 3; ++k) {
        double x = p[(s * size_t(nodes) + size_t(i)) * width() + size_t(k)];
        b[k] = std::min(b[k], x);
        b[3 + k] = std::max(b[3 + k], x);
      }
    for (int k = 0; k < 3; ++k) {
      double e = 0.05 * (b[3 + k] - b[k]) + 1e-12 * (1 + std::abs(b[k]));
      b[k] -= e;
      b[3 + k] += e;
      lo[k] = std::min(lo[k], b[k]);
      hi[k] = std::max(hi[k], b[3 + k]);
    }
  }
  // About one simplex per cell, over the axes the simplices span.
  int spanned = 0;
  for (int k = 0; k < 3; ++k) spanned += hi[k] - lo[k] > 1e-9 * (1 + std::abs(lo[k]));
  double per = std::pow(double(m), 1.0 / std::max(1, spanned));
  for (int k = 0; k < 3; ++k) {
    bool span = hi[k] - lo[k] > 1e-9 * (1 + std::abs(lo[k]));
    n[k] = span ? std::clamp(int(per), 1, 512) : 1;
    cell[k] = span ? (hi[k] - lo[k]) / n[k] : 1;
  }
  size_t cells = size_t(n[0]) * size_t(n[1]) * size_t(n[2]);
  std::vector<uint32_t> counts(cells + 1, 0);
  auto each = [&](size_t s, auto&& f) {
    const double* b = &box[6 * s];
    int a[3], z[3];
    for (int k = 0; k < 3; ++k) a[k] = cellOf(k, b[k]), z[k] = cellOf(k, b[3 + k]);
    for (int i = a[0]; i <= z[0]; ++i)
      for (int j = a[1]; j <= z[1]; ++j)
        for (int l = a[2]; l <= z[2]; ++l)
          f((size_t(l) * size_t(n[1]) + size_t(j)) * size_t(n[0]) + size_t(i));
  };
  for (size_t s = 0; s < m; ++s) each(s, [&](size_t c) { ++counts[c + 1]; });
  for (size_t c = 0; c < cells; ++c) counts[c + 1] += counts[c];
  start = counts;
  items.resize(counts[cells]);
  for (size_t s = 0; s < m; ++s) each(s, [&](size_t c) { items[counts[c]++] = uint32_t(s); });
}

// Barycentric coordinates of q in simplex s (its first coordinate omitted: b[0] is
// 1 - the others); points off a triangle's plane or a line are projected onto it.
bool barycentric(const double* p, int nodes, size_t width, const double q[3], double tol,
                 double b[4]) {
  auto P = [&](int i, int k) { return p[width * size_t(i) + size_t(k)]; };
  double e[3][3], d[3];
  for (int k = 0; k < 3; ++k) {
    d[k] = q[k] - P(0, k);
    for (int i = 1; i < nodes; ++i) e[i - 1][k] = P(i, k) - P(0, k);
  }
  int n = nodes - 1;
  double g[3][3] = {}, r[3] = {};  // normal equations e e^T u = e d
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) g[i][j] = e[i][0] * e[j][0] + e[i][1] * e[j][1] + e[i][2] * e[j][2];
    r[i] = e[i][0] * d[0] + e[i][1] * d[1] + e[i][2] * d[2];
  }
  double u[3] = {0, 0, 0};
  if (n == 1) {
    if (g[0][0] == 0) return false;
    u[0] = r[0] / g[0][0];
  } else if (n == 2) {
    double det = g[0][0] * g[1][1] - g[0][1] * g[1][0];
    if (det == 0) return false;
    u[0] = (r[0] * g[1][1] - g[0][1] * r[1]) / det;
    u[1] = (g[0][0] * r[1] - r[0] * g[1][0]) / det;
  } else if (n == 3) {
    auto det3 = [](const double a[3][3]) {
      return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
             a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
             a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    double det = det3(g);
    if (det == 0) return false;
    for (int k = 0; k < 3; ++k) {
      double a[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = j == k ? r[i] : g[i][j];
      u[k] = det3(a) / det;
    }
  }
  b[0] = 1;
  for (int i = 0; i < n; ++i) {
    b[i + 1] = u[i];
    b[0] -= u[i];
  }
  for (int i = 0; i < nodes; ++i)
    if (b[i] < -tol) return false;
  return true;
}

bool Simplices::find(const double q[3], double tol, double* v) const {
  if (!count()) return false;
  size_t c = (size_t(cellOf(2, q[2])) * size_t(n[1]) + size_t(cellOf(1, q[1]))) * size_t(n[0]) +
             size_t(cellOf(0, q[0]));
  for (uint32_t k = start[c]; k < start[c + 1]; ++k) {
    size_t s = items[k];
    const double* b = &box[6 * s];
    if (q[0] < b[0] || q[0] > b[3] || q[1] < b[1] || q[1] > b[4] || q[2] < b[2] || q[2] > b[5])
      continue;
    const size_t wd = width();
    const double* p = &this->p[s * size_t(nodes) * wd];
    double w[4];
    if (!barycentric(p, nodes, wd, q, tol, w)) continue;
    for (int k = 0; k < values; ++k) {
      v[k] = 0;
      for (int i = 0; i < nodes; ++i) v[k] += w[i] * p[wd * size_t(i) + 3 + size_t(k)];
    }
    return true;
  }
  return false;
}

class ListSampler : public mesh::ViewSampler {
 public:
  explicit ListSampler(std::shared_ptr<const ListData> d) {
    for (int dim = 1; dim <= 3; ++dim) {
      scalars_[size_t(dim - 1)].nodes = tensors_[size_t(dim - 1)].nodes = dim + 1;
      vectors_[size_t(dim - 1)].nodes = dim + 1;
      tensors_[size_t(dim - 1)].values = 9;
      vectors_[size_t(dim - 1)].values = 3;
    }
    // Scalar lists (3, 6, ...), vector lists (4, 7, ...) and tensor lists (5, 8, ...);
    // points carry no size.
    for (int list = 3; list < kNumLists; ++list) {
      const ElementList& l = d->lists[size_t(list)];
      if (!l.count || l.order2) continue;
      Shape shape = listShape(list);
      const SimplexSplit& sp = kSimplexSplits[shape];
      auto& kind = list % 3 == 0 ? scalars_ : list % 3 == 1 ? vectors_ : tensors_;
      Simplices& out = kind[size_t(sp.nodes - 2)];
      const int nn = l.nodes, nv = out.values;
      for (size_t e = 0; e < l.count; ++e) {
        const double* x = l.data.data() + e * size_t(l.stride);
        for (int s = 0; s < sp.count; ++s)
          for (int i = 0; i < sp.nodes; ++i) {
            int node = sp.n[s][i];
            out.p.insert(out.p.end(), {x[node], x[nn + node], x[2 * nn + node]});
            const double* v = x + 3 * nn + nv * node;  // step 0
            out.p.insert(out.p.end(), v, v + nv);
          }
      }
    }
    bool any = false;
    for (Simplices& s : scalars_) {
      s.build();
      any = any || s.count();
    }
    for (Simplices& s : tensors_) {
      s.build();
      hasTensors_ = hasTensors_ || s.count();
    }
    for (Simplices& s : vectors_) {
      s.build();
      hasVectors_ = hasVectors_ || s.count();
    }
    // As Gmsh's scalar query, a view of tensors (a metric) or of vectors gives no value;
    // a view without any first-order element is of no use to meshing.
    if (!any && !hasTensors_ && !hasVectors_)
      throw DataError("View '" + d->name + "' has no first-order scalar elements");
    hasScalars_ = any;
    tensorOnly_ = !any;
  }

  bool value(double x, double y, double z, double& v) const override {
    return find(scalars_, x, y, z, &v);
  }
  bool tensor(double x, double y, double z, double t[9]) const override {
    return find(tensors_, x, y, z, t);
  }
  bool vector(double x, double y, double z, double v[3]) const override {
    return find(vectors_, x, y, z, v);
  }
  bool tensorOnly() const override { return tensorOnly_; }
  bool hasTensors() const override { return hasTensors_; }
  bool hasVectors() const override { return hasVectors_; }
  bool hasScalars() const override { return hasScalars_; }

 private:
  // 3D elements first, then 2D, then 1D, with a tight tolerance and then Gmsh's 5%.
  static bool find(const std::array<Simplices, 3>& s, double x, double y, double z, double* v) {
    const double q[3] = {x, y, z};
    for (double tol : {1e-6, 0.05})
      for (int dim = 3; dim >= 1; --dim)
        if (s[size_t(dim - 1)].find(q, tol, v)) return true;
    return false;
  }
  std::array<Simplices, 3> scalars_, vectors_, tensors_;
  bool tensorOnly_ = false, hasTensors_ = false, hasVectors_ = false, hasScalars_ = false;
};

}  // namespace

std::shared_ptr<const mesh::ViewSampler> makeViewSampler(std::shared_ptr<const ListData> data) {
  return std::make_shared<ListSampler>(std::move(data));
}

}  // namespace geovm::post
