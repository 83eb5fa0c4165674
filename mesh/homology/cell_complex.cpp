// The cell complex of a mesh (see cell_complex.h).
#include "mesh/homology/cell_complex.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "common/source_loc.h"
#include "mesh/element_types.h"

namespace geovm::mesh::homology {
namespace {

// A cell's identity: its dimension and sorted vertices.
struct Key {
  std::array<Tag, 8> v{};
  int n = 0, dim = 0;
  bool operator==(const Key& o) const { return dim == o.dim && n == o.n && v == o.v; }
};

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::size_t h = std::size_t(k.dim) * 0x9e3779b97f4a7c15ULL;
    for (int i = 0; i < k.n; ++i) h = (h ^ k.v[i]) * 0x100000001b3ULL + (h >> 29);
    return h;
  }
};

// The faces of the 3D families, as corner indices (any orientation: 3D boundaries are
// oriented by space), closed by -1.
constexpr int kTetFaces[][5] = {{0, 2, 1, -1}, {0, 1, 3, -1}, {0, 3, 2, -1}, {1, 2, 3, -1}};
constexpr int kHexFaces[][5] = {{0, 3, 2, 1, -1}, {0, 1, 5, 4, -1}, {0, 4, 7, 3, -1},
                                {1, 2, 6, 5, -1}, {2, 3, 7, 6, -1}, {4, 5, 6, 7, -1}};
constexpr int kPrismFaces[][5] = {
    {0, 2, 1, -1}, {3, 4, 5, -1}, {0, 1, 4, 3, -1}, {0, 3, 5, 2, -1}, {1, 2, 5, 4, -1}};
constexpr int kPyramidFaces[][5] = {
    {0, 3, 2, 1, -1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}};

// The corners spanning a 3D element's orientation (its signed volume's sign).
constexpr int kTetFrame[4] = {0, 1, 2, 3};
constexpr int kHexFrame[4] = {0, 1, 3, 4};
constexpr int kPrismFrame[4] = {0, 1, 2, 3};
constexpr int kPyramidFrame[4] = {0, 1, 3, 4};

double tripleProduct(const double* o, const double* a, const double* b, const double* c) {
  const double u[3] = {a[0] - o[0], a[1] - o[1], a[2] - o[2]};
  const double v[3] = {b[0] - o[0], b[1] - o[1], b[2] - o[2]};
  const double w[3] = {c[0] - o[0], c[1] - o[1], c[2] - o[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
         u[2] * (v[0] * w[1] - v[1] * w[0]);
}

class Builder {
 public:
  explicit Builder(const Mesh& mesh) : nodes_(mesh) {}

  void addElement(const ComplexElement& e, bool sub) {
    const ElementType& t = elementType(e.type);
    if (t.dim == 3) {
      addVolume(t, e.nodes, sub);
    } else {
      cell(t.dim, e.nodes, t.numCorners, sub);
    }
  }

  CellComplex finish() {
    for (std::size_t c = 0; c < bd_.size(); ++c) {
      for (const auto& [f, s] : bd_[c]) cx_.bdCell.push_back(f), cx_.bdCoef.push_back(s);
      cx_.bdOffset.push_back(std::uint32_t(cx_.bdCell.size()));
    }
    return std::move(cx_);
  }

 private:
  // The cell with these vertices (created with its boundary when new) and the sign of
  // `v`'s orientation relative to the cell's.
  std::pair<int, int> cell(int dim, const Tag* v, int n, bool sub) {
    Key k;
    k.n = n, k.dim = dim;
    std::copy(v, v + n, k.v.begin());
    std::sort(k.v.begin(), k.v.begin() + n);
    auto [it, added] = index_.emplace(k, cx_.size());
    if (!added) return {it->second, relativeOrientation(it->second, v, n)};
    const int c = cx_.size();
    cx_.dim.push_back(std::int8_t(dim));
    cx_.verts.insert(cx_.verts.end(), v, v + n);
    cx_.vertOffset.push_back(std::uint32_t(cx_.verts.size()));
    cx_.subdomain.push_back(sub);
    cx_.orient3.push_back(1);
    cx_.measure.push_back(measureOf(dim, v, n));
    bd_.emplace_back();
    std::vector<std::pair<int, int>> b;
    if (dim == 1) {
      b.push_back({cell(0, v, 1, sub).first, -1});
      b.push_back({cell(0, v + 1, 1, sub).first, 1});
    } else if (dim == 2) {
      for (int i = 0; i < n; ++i) {
        const Tag e[2] = {v[i], v[(i + 1) % n]};
        auto [f, s] = cell(1, e, 2, sub);
        b.push_back({f, s});
      }
    }
    bd_[c] = std::move(b);
    return {c, 1};
  }

  // A vertex counts 1, an edge its length, a face its area (a quadrangle's as two
  // triangles).
  double measureOf(int dim, const Tag* v, int n) const {
    if (dim == 0) return 1;
    for (int i = 0; i < n; ++i)
      if (!nodes_.has(v[i])) return 1;
    const double* a = nodes_.xyz(v[0]);
    const double* b = nodes_.xyz(v[1]);
    if (dim == 1) return std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    double m = 0;
    for (int i = 1; i + 1 < n; ++i) {
      const double* p = nodes_.xyz(v[i]);
      const double* q = nodes_.xyz(v[i + 1]);
      const double u[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
      const double w[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
      m += 0.5 * std::hypot(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                            u[0] * w[1] - u[1] * w[0]);
    }
    return m;
  }

  // +1 when `v` lists cell c's vertices in an order of the same orientation.
  int relativeOrientation(int c, const Tag* v, int n) const {
    const Tag* w = cx_.vertsOf(c);
    const int d = cx_.dim[c];
    if (d == 0 || d == 3) return 1;
    if (d == 1) return v[0] == w[0] ? 1 : -1;
    const int p = int(std::find(v, v + n, w[0]) - v);
    return v[(p + 1) % n] == w[1] ? 1 : -1;
  }

  // A 3D element: its faces, oriented outwards.
  void addVolume(const ElementType& t, const Tag* v, bool sub) {
    const int(*faces)[5] = nullptr;
    int nf = 0;
    const int* frame = nullptr;
    switch (t.family) {
      case Family::Tetrahedron: faces = kTetFaces, nf = 4, frame = kTetFrame; break;
      case Family::Hexahedron: faces = kHexFaces, nf = 6, frame = kHexFrame; break;
      case Family::Prism: faces = kPrismFaces, nf = 5, frame = kPrismFrame; break;
      case Family::Pyramid: faces = kPyramidFaces, nf = 5, frame = kPyramidFrame; break;
      default:
        throw ScriptError(
            fmt::format("Mesh element type {} not implemented in homology solver", t.id));
    }
    const int n = t.numCorners;
    Key k;
    k.n = n, k.dim = 3;
    std::copy(v, v + n, k.v.begin());
    std::sort(k.v.begin(), k.v.begin() + n);
    auto [it, added] = index_.emplace(k, cx_.size());
    if (!added) return;
    const int c = cx_.size();
    std::array<const double*, 8> x{};
    double centre[3] = {0, 0, 0};
    for (int i = 0; i < n; ++i) {
      if (!nodes_.has(v[i]))
        throw ScriptError(
            fmt::format("homology: node {} of a volume element has no coordinates", v[i]));
      x[i] = nodes_.xyz(v[i]);
      for (int j = 0; j < 3; ++j) centre[j] += x[i][j] / n;
    }
    cx_.dim.push_back(3);
    cx_.verts.insert(cx_.verts.end(), v, v + n);
    cx_.vertOffset.push_back(std::uint32_t(cx_.verts.size()));
    cx_.subdomain.push_back(sub);
    cx_.orient3.push_back(
        tripleProduct(x[frame[0]], x[frame[1]], x[frame[2]], x[frame[3]]) < 0 ? -1 : 1);
    cx_.measure.push_back(
        std::abs(tripleProduct(x[frame[0]], x[frame[1]], x[frame[2]], x[frame[3]])));
    bd_.emplace_back();
    std::vector<std::pair<int, int>> b;
    for (int i = 0; i < nf; ++i) {
      Tag fv[4];
      int m = 0;
      for (; faces[i][m] >= 0; ++m) fv[m] = v[faces[i][m]];
      const int* fi = faces[i];
      const int out = tripleProduct(x[fi[0]], x[fi[1]], x[fi[2]], centre) < 0 ? 1 : -1;
      auto [f, s] = cell(2, fv, m, sub);
      b.push_back({f, s * out});
    }
    bd_[c] = std::move(b);
  }

  NodeIndex nodes_;
  CellComplex cx_;
  std::vector<std::vector<std::pair<int, int>>> bd_;
  std::unordered_map<Key, int, KeyHash> index_;
};

}  // namespace

int CellComplex::count(int d) const {
  return int(std::count(dim.begin(), dim.end(), std::int8_t(d)));
}

CellComplex buildCellComplex(const Mesh& mesh, const std::vector<ComplexElement>& domain,
                             const std::vector<ComplexElement>& subdomain) {
  Builder b(mesh);
  for (const ComplexElement& e : subdomain) b.addElement(e, true);
  for (const ComplexElement& e : domain) b.addElement(e, false);
  return b.finish();
}

}  // namespace geovm::mesh::homology
