// Anisotropic surface meshing as Gmsh's BAMG path does it (Mesh.Algorithm 7 under an
// anisotropic background field: a tensor view as `Background Mesh View`, MathEvalAniso,
// ...): the 3D metric at a surface point is pulled back to the surface's scaled
// parameter plane, R = J M J^T (J the rows dP/du, dP/dv), its anisotropy bounded by
// Mesh.AnisoMax (the ratio of its largest size to its smallest), and the 2D kernel
// refines, swaps and smooths in that metric (tri2d_refine.cpp, tri2d_quality.cpp).
// As Gmsh's BAMG loop (meshGFaceBamg), the metric is known at the nodes of a background
// mesh only, interpolated linearly on its triangles, and each adapted mesh keeps the
// background's nodes not too close to others: it starts from the isotropic Delaunay mesh of the
// boundary, and adapts again from each result until the triangle count changes by less than 1% (at
// most 41 times).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <unordered_set>
#include <vector>

#include "mesh/tri2d/surface_param.h"

namespace geovm::mesh {

// Bounds the anisotropy of the 2x2 metric m = {m11, m12, m22}: its smaller eigenvalue is
// raised to at least the larger one / anisoMax^2 (sizes differ by at most anisoMax).
void boundAnisotropy(double m[3], double anisoMax) {
  if (!(anisoMax > 1) || anisoMax >= 1e30) return;
  Eigen::Matrix2d a;
  a << m[0], m[1], m[1], m[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(a);
  Eigen::Vector2d l = es.eigenvalues();
  const double floor = l[1] / (anisoMax * anisoMax);
  if (l[0] >= floor) return;
  l[0] = floor;
  const Eigen::Matrix2d r = es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose();
  m[0] = r(0, 0), m[1] = r(0, 1), m[2] = r(1, 1);
}

namespace {

// A mesh's nodal metric interpolated linearly in its triangles (located through a uniform
// grid of their boxes); outside every triangle, the metric of the nearest node found in
// the point's cell (else the first node's).
class BackgroundMetric {
 public:
  BackgroundMetric(const Tri2DMesh& mesh, const std::function<void(double, double, double[3])>& f)
      : xy_(mesh.xy), tris_(mesh.tris), m_(3 * (mesh.xy.size() / 2)) {
    const size_t nv = xy_.size() / 2, nt = tris_.size() / 3;
    for (size_t v = 0; v < nv; ++v) f(xy_[2 * v], xy_[2 * v + 1], &m_[3 * v]);
    for (size_t v = 0; v < nv; ++v)
      for (int k = 0; k < 2; ++k)
        lo_[k] = std::min(lo_[k], xy_[2 * v + k]), hi_[k] = std::max(hi_[k], xy_[2 * v + k]);
    n_ = std::clamp(int(std::sqrt(double(nt))), 1, 1024);
    for (int k = 0; k < 2; ++k) cell_[k] = std::max(hi_[k] - lo_[k], 1e-300) / n_;
    std::vector<std::vector<uint32_t>> cells(size_t(n_) * n_);
    for (size_t t = 0; t < nt; ++t) {
      int a[2] = {n_, n_}, z[2] = {-1, -1};
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 2; ++k) {
          const int c = cellOf(k, xy_[2 * size_t(tris_[3 * t + i]) + k]);
          a[k] = std::min(a[k], c), z[k] = std::max(z[k], c);
        }
      for (int i = a[0]; i <= z[0]; ++i)
        for (int j = a[1]; j <= z[1]; ++j) cells[size_t(j) * n_ + i].push_back(uint32_t(t));
    }
    start_.assign(cells.size() + 1, 0);
    for (size_t c = 0; c < cells.size(); ++c) start_[c + 1] = start_[c] + cells[c].size();
    for (const auto& c : cells) items_.insert(items_.end(), c.begin(), c.end());
  }

  void operator()(double x, double y, double r[3]) const {
    const size_t c = size_t(cellOf(1, y)) * n_ + cellOf(0, x);
    int nearest = -1;
    double best = 1e300;
    for (size_t k = start_[c]; k < start_[c + 1]; ++k) {
      const int* t = &tris_[3 * size_t(items_[k])];
      const double *a = &xy_[2 * size_t(t[0])], *b = &xy_[2 * size_t(t[1])],
                   *d = &xy_[2 * size_t(t[2])];
      const double det = (b[0] - a[0]) * (d[1] - a[1]) - (d[0] - a[0]) * (b[1] - a[1]);
      if (det == 0) continue;
      const double l1 = ((x - a[0]) * (d[1] - a[1]) - (d[0] - a[0]) * (y - a[1])) / det;
      const double l2 = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / det;
      const double l0 = 1 - l1 - l2, tol = -1e-10;
      if (l0 >= tol && l1 >= tol && l2 >= tol) {
        for (int i = 0; i < 3; ++i)
          r[i] = l0 * m_[3 * size_t(t[0]) + i] + l1 * m_[3 * size_t(t[1]) + i] +
                 l2 * m_[3 * size_t(t[2]) + i];
        return;
      }
      for (int i = 0; i < 3; ++i) {
        const double* p = &xy_[2 * size_t(t[i])];
        const double d2 = (p[0] - x) * (p[0] - x) + (p[1] - y) * (p[1] - y);
        if (d2 < best) best = d2, nearest = t[i];
      }
    }
    const double* m = &m_[3 * size_t(std::max(nearest, 0))];
    r[0] = m[0], r[1] = m[1], r[2] = m[2];
  }

 private:
  std::vector<double> xy_;
  std::vector<int> tris_;
  std::vector<double> m_;  // 3 per node
  double lo_[2] = {1e300, 1e300}, hi_[2] = {-1e300, -1e300}, cell_[2] = {1, 1};
  int n_ = 1;
  std::vector<size_t> start_;
  std::vector<uint32_t> items_;
  int cellOf(int k, double x) const {
    return std::clamp(int(std::floor((x - lo_[k]) / cell_[k])), 0, n_ - 1);
  }
};

// The points of an adapted mesh with their metrics, in a hash grid over the domain's box,
// for BAMG's test of a new point: too close when its distance to a point already there,
// in the two points' metrics (their logarithmic mean), is below sqrt(2) / 2.
class PointSet {
 public:
  PointSet(const std::vector<double>& box, int cellsPerSide) : n_(cellsPerSide) {
    for (int k = 0; k < 2; ++k)
      lo_[k] = box[k], cw_[k] = std::max(box[2 + k] - box[k], 1e-300) / n_;
    grid_.resize(size_t(n_) * n_);
  }
  std::vector<double> xy, m;  // 2 and 3 per point

  void add(const double* p, const double* mp) {
    grid_[size_t(cell(1, p[1])) * n_ + cell(0, p[0])].push_back(int(xy.size() / 2));
    xy.insert(xy.end(), {p[0], p[1]});
    m.insert(m.end(), {mp[0], mp[1], mp[2]});
  }
  bool tooClose(const double* p, const double* mp) const {
    constexpr double kTooClose = 1.414 / 2;
    // The box of p's metric ball of radius 1 (|dx| <= sqrt(m22 / det), ...).
    const double det = std::max(mp[0] * mp[2] - mp[1] * mp[1], 1e-300);
    const double hx = std::sqrt(mp[2] / det), hy = std::sqrt(mp[0] / det);
    const int a0 = cell(0, p[0] - hx), a1 = cell(0, p[0] + hx);
    const int b0 = cell(1, p[1] - hy), b1 = cell(1, p[1] + hy);
    for (int a = a0; a <= a1; ++a)
      for (int b = b0; b <= b1; ++b)
        for (int j : grid_[size_t(b) * n_ + a]) {
          const double dx = xy[2 * j] - p[0], dy = xy[2 * j + 1] - p[1];
          if (std::abs(dx) >= hx || std::abs(dy) >= hy) continue;
          const double* q = &m[3 * size_t(j)];
          const double la = std::sqrt(mp[0] * dx * dx + 2 * mp[1] * dx * dy + mp[2] * dy * dy);
          const double lb = std::sqrt(q[0] * dx * dx + 2 * q[1] * dx * dy + q[2] * dy * dy);
          const double l = std::abs(la - lb) < 1e-3 * (la + lb) ? 0.5 * (la + lb)
                                                                : (la - lb) / std::log(la / lb);
          if (l < kTooClose) return true;
        }
    return false;
  }

 private:
  int n_;
  double lo_[2], cw_[2];
  std::vector<std::vector<int>> grid_;
  int cell(int k, double x) const { return std::clamp(int((x - lo_[k]) / cw_[k]), 0, n_ - 1); }
};

// A scrambled order of 0..n-1 (a step prime with n), as BAMG inserts new points.
std::vector<size_t> scrambled(size_t n) {
  std::vector<size_t> order(n);
  size_t step = 1;
  for (size_t q : {7919u, 104729u, 1299709u})
    if (n % q) {
      step = q % n ? q % n : 1;
      break;
    }
  for (size_t i = 0, k = 0; i < n; ++i, k = (k + step) % n) order[i] = k;
  return order;
}

// Inserts the candidates (2 per point) not too close to the set's points, in a scrambled
// order; returns how many went in.
size_t insertNewPoints(PointSet& set, const std::vector<double>& cand,
                       const std::function<void(double, double, double[3])>& metric) {
  size_t added = 0;
  for (size_t k : scrambled(cand.size() / 2)) {
    const double* p = &cand[2 * k];
    double m[3];
    metric(p[0], p[1], m);
    if (set.tooClose(p, m)) continue;
    set.add(p, m);
    ++added;
  }
  return added;
}

// The metric length of segment a-b and the points dividing it into nbi = max(2,
// round(length)) pieces of equal metric length, for a segment of length 1.5 or more
// (BAMG's new points on an edge); the length is integrated on 8 pieces.
void edgePoints(const double* a, const double* b,
                const std::function<void(double, double, double[3])>& metric,
                std::vector<double>& out) {
  constexpr int kSteps = 8;
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  double len[kSteps + 1], cum[kSteps + 1] = {0};
  for (int i = 0; i <= kSteps; ++i) {
    double m[3];
    const double t = double(i) / kSteps;
    metric(a[0] + t * dx, a[1] + t * dy, m);
    len[i] = std::sqrt(std::max(m[0] * dx * dx + 2 * m[1] * dx * dy + m[2] * dy * dy, 0.0));
    if (i) cum[i] = cum[i - 1] + 0.5 * (len[i] + len[i - 1]) / kSteps;
  }
  const double s = cum[kSteps];
  if (!(s >= 1.5)) return;
  const int nbi = std::max(2, int(s + 0.5));
  int i = 1;
  for (int k = 1; k < nbi; ++k) {
    const double target = s * k / nbi;
    while (i < kSteps && cum[i] < target) ++i;
    const double f = (target - cum[i - 1]) / std::max(cum[i] - cum[i - 1], 1e-300);
    const double t = (i - 1 + f) / kSteps;
    out.insert(out.end(), {a[0] + t * dx, a[1] + t * dy});
  }
}

// BAMG's point generation (Triangles::NewPoints): the background's nodes not too close
// to the input points go in first, then, round after round, points on the free edges of
// the Delaunay triangulation of the points so far, each edge divided into pieces of
// about unit length in the metric, until no new point goes in. Returns the points after
// the input ones.
std::vector<double> adaptedPoints(const Tri2DInput& in, const Tri2DMesh& back,
                                  const std::function<void(double, double, double[3])>& metric) {
  const size_t inputPoints = in.xy.size() / 2;
  std::vector<double> box = {1e300, 1e300, -1e300, -1e300};
  for (size_t v = 0; v < inputPoints; ++v)
    for (int k = 0; k < 2; ++k)
      box[k] = std::min(box[k], in.xy[2 * v + k]),
      box[2 + k] = std::max(box[2 + k], in.xy[2 * v + k]);
  PointSet set(box, std::clamp(int(std::sqrt(double(back.xy.size() / 2))), 1, 1024));
  for (size_t v = 0; v < inputPoints; ++v) {
    double m[3];
    metric(in.xy[2 * v], in.xy[2 * v + 1], m);
    set.add(&in.xy[2 * v], m);
  }
  insertNewPoints(
      set, std::vector<double>(back.xy.begin() + std::ptrdiff_t(2 * inputPoints), back.xy.end()),
      metric);
  // The boundary and embedded segments are not divided (their nodes are the 1D mesh's).
  std::unordered_set<uint64_t> fixed;
  for (const std::vector<int>* segs : {&in.segments, &in.embeddedSegments})
    for (size_t k = 0; k + 1 < segs->size(); k += 2) {
      const int a = std::min((*segs)[k], (*segs)[k + 1]), b = std::max((*segs)[k], (*segs)[k + 1]);
      fixed.insert(uint64_t(a) << 32 | uint64_t(b));
    }
  Tri2DOptions cdt;
  cdt.refine = false;
  for (int round = 0; round < 100; ++round) {
    Tri2DInput cur = in;
    cur.xy = set.xy;
    const Tri2DMesh t = triangulate2D(cur, cdt);
    // Each free edge once: from the triangle where it runs from the smaller vertex.
    std::vector<double> cand;
    for (size_t k = 0; k < t.tris.size(); k += 3)
      for (int e = 0; e < 3; ++e) {
        const int a = t.tris[k + size_t(e)], b = t.tris[k + size_t((e + 1) % 3)];
        if (a > b || fixed.count(uint64_t(a) << 32 | uint64_t(b))) continue;
        edgePoints(&t.xy[2 * size_t(a)], &t.xy[2 * size_t(b)], metric, cand);
      }
    if (!insertNewPoints(set, cand, metric)) break;
  }
  return std::vector<double>(set.xy.begin() + std::ptrdiff_t(2 * inputPoints), set.xy.end());
}

}  // namespace

Tri2DMesh triangulateInMetric(const Tri2DInput& in, const Tri2DOptions& opt) {
  Tri2DOptions iso = opt;
  iso.metric = {};
  Tri2DMesh back = triangulate2D(in, iso);
  for (int pass = 0; pass < 41; ++pass) {
    const BackgroundMetric metric(back, opt.metric);
    Tri2DOptions o = opt;
    o.metric = [&metric](double x, double y, double m[3]) { metric(x, y, m); };
    // The metric sizes everything: no sizes from the input points' distances (the
    // callback knows the surface's input points only).
    o.sizeFromInitialMesh = false;
    o.inputDistance = {};
    // BAMG's points (the background's nodes it keeps, the new ones) are embedded points
    // of the new mesh, refined further where the kernel finds edges too long.
    Tri2DInput kept = in;
    const std::vector<double> nodes = adaptedPoints(in, back, o.metric);
    kept.xy.insert(kept.xy.end(), nodes.begin(), nodes.end());
    Tri2DMesh next = triangulate2D(kept, o);
    const double before = double(back.tris.size() / 3), now = double(next.tris.size() / 3);
    back = std::move(next);
    if (std::abs(now - before) < 0.01 * before) break;
  }
  return back;
}

bool setBackgroundMetric(Tri2DOptions& opt, const SurfaceMeshSettings& settings, int requested,
                         int tag, const geo::SurfaceShape& g, double su, double sv) {
  if (requested != 7 || !settings.metric) return false;
  const double anisoMax = settings.anisoMax;
  opt.metric = [&settings, &g, tag, su, sv, anisoMax](double x, double y, double r[3]) {
    const double u = x / su, v = y / sv;
    const geo::Vec3 p = g.point(u, v);
    geo::Vec3 a, b;
    g.tangents(u, v, a, b);
    double m[6];
    settings.metric(tag, p.x(), p.y(), p.z(), m);
    Eigen::Matrix3d M;
    M << m[0], m[3], m[4], m[3], m[1], m[5], m[4], m[5], m[2];
    const Eigen::Vector3d A(a.x(), a.y(), a.z()), B(b.x(), b.y(), b.z());
    r[0] = A.dot(M * A) / (su * su);
    r[1] = A.dot(M * B) / (su * sv);
    r[2] = B.dot(M * B) / (sv * sv);
    boundAnisotropy(r, anisoMax);
  };
  // The metric replaces the size field and the sizes the boundary extends; the
  // surface's own first fundamental form is inside it already.
  opt.firstForm = {};
  opt.algorithm = Tri2DAlgorithm::Delaunay;
  return true;
}

}  // namespace geovm::mesh
