// The harmonic parametrisation of a triangulated patch onto the unit disk (see
// compound_param.h): orientation, boundary loops, the mean-value Laplacian solved with
// Eigen's sparse LU, and point location in the parameter plane with a bucket grid.
#include "mesh/tri2d/compound_param.h"

#include <fmt/format.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace geovm::mesh {
namespace {

uint64_t edgeKey(int a, int b) {
  const uint64_t lo = uint64_t(std::min(a, b)), hi = uint64_t(std::max(a, b));
  return (lo << 32) | hi;
}

// Whether triangle (t[0], t[1], t[2]) runs from a to b along one of its edges.
bool runs(const int* t, int a, int b) {
  for (int i = 0; i < 3; ++i)
    if (t[i] == a && t[(i + 1) % 3] == b) return true;
  return false;
}

double dist2(const double* a, const double* b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

// The closest point to p on triangle abc (3D), as barycentric coordinates.
void closestOnTriangle(const double* p, const double* a, const double* b, const double* c,
                       double w[3]) {
  double ab[3], ac[3], ap[3];
  for (int k = 0; k < 3; ++k) ab[k] = b[k] - a[k], ac[k] = c[k] - a[k], ap[k] = p[k] - a[k];
  auto dot = [](const double* x, const double* y) {
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  };
  const double d00 = dot(ab, ab), d01 = dot(ab, ac), d11 = dot(ac, ac);
  const double d20 = dot(ap, ab), d21 = dot(ap, ac);
  const double den = d00 * d11 - d01 * d01;
  if (den > 0) {
    const double v = (d11 * d20 - d01 * d21) / den, w2 = (d00 * d21 - d01 * d20) / den;
    if (v >= 0 && w2 >= 0 && v + w2 <= 1) {
      w[0] = 1 - v - w2, w[1] = v, w[2] = w2;
      return;
    }
  }
  // Outside (or degenerate): the closest point of the three edges.
  const double* q[3] = {a, b, c};
  double best = 1e300;
  for (int e = 0; e < 3; ++e) {
    const double* x = q[e];
    const double* y = q[(e + 1) % 3];
    double d[3], xp[3];
    for (int k = 0; k < 3; ++k) d[k] = y[k] - x[k], xp[k] = p[k] - x[k];
    const double l2 = dot(d, d);
    const double s = l2 > 0 ? std::clamp(dot(xp, d) / l2, 0., 1.) : 0.;
    double r[3];
    for (int k = 0; k < 3; ++k) r[k] = x[k] + s * d[k];
    const double dd = dist2(r, p);
    if (dd < best) {
      best = dd;
      w[0] = w[1] = w[2] = 0;
      w[e] = 1 - s;
      w[(e + 1) % 3] = s;
    }
  }
}

}  // namespace

CompoundParam::CompoundParam(std::vector<double> xyz, std::vector<int> tris)
    : xyz_(std::move(xyz)), tris_(std::move(tris)) {
  if (tris_.empty()) throw ParamError("no triangles");
  orient();
  std::vector<std::vector<int>> loops = boundaryLoops();
  if (loops.empty()) throw ParamError("the triangulation is closed (no boundary)");
  loops_ = int(loops.size());
  // The longest loop (3D length) is the outer one.
  size_t outer = 0;
  double longest = -1;
  for (size_t l = 0; l < loops.size(); ++l) {
    double len = 0;
    for (size_t i = 0; i < loops[l].size(); ++i)
      len +=
          std::sqrt(dist2(&xyz_[3 * loops[l][i]], &xyz_[3 * loops[l][(i + 1) % loops[l].size()]]));
    if (len > longest) longest = len, outer = l;
  }
  planar_ = projectOnPlane();
  if (!planar_) solveHarmonic(loops[outer]);
  for (size_t t = 0; t < numTriangles(); ++t) {
    const int* v = &tris_[3 * t];
    const double* a = &uv_[2 * v[0]];
    const double* b = &uv_[2 * v[1]];
    const double* c = &uv_[2 * v[2]];
    const double det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (!(det > 0))
      throw ParamError(
          fmt::format("the map onto the disk folds ({} holes in the patch)", loops.size() - 1));
  }
  computeForms();
  buildGrid();
}

// Makes every triangle run opposite to its neighbours along their shared edges,
// starting from the first one (flip_ records the reversed ones).
void CompoundParam::orient() {
  const size_t m = numTriangles();
  std::unordered_map<uint64_t, std::vector<int>> edgeTris;
  for (size_t t = 0; t < m; ++t)
    for (int i = 0; i < 3; ++i)
      edgeTris[edgeKey(tris_[3 * t + i], tris_[3 * t + (i + 1) % 3])].push_back(int(t));
  for (const auto& [k, ts] : edgeTris)
    if (ts.size() > 2)
      throw ParamError(fmt::format("an edge is shared by {} triangles (non-manifold)", ts.size()));
  flip_.assign(m, 0);
  std::vector<char> seen(m, 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  size_t count = 1;
  std::vector<int> orig = tris_;
  while (!stack.empty()) {
    const int t = stack.back();
    stack.pop_back();
    const int* tv = &tris_[3 * t];
    for (int i = 0; i < 3; ++i) {
      const int a = tv[i], b = tv[(i + 1) % 3];
      for (int n : edgeTris[edgeKey(a, b)]) {
        if (n == t) continue;
        const char f = runs(&orig[3 * n], b, a) ? 0 : 1;
        if (seen[n]) {
          if (f != flip_[n]) throw ParamError("the triangulation is not orientable");
          continue;
        }
        seen[n] = 1, flip_[n] = f, ++count;
        if (f) std::swap(tris_[3 * n + 1], tris_[3 * n + 2]);
        stack.push_back(n);
      }
    }
  }
  if (count != m) throw ParamError("the triangulation has several connected pieces");
}

// The boundary loops, each following the triangles' orientation.
std::vector<std::vector<int>> CompoundParam::boundaryLoops() {
  std::unordered_map<uint64_t, int> count;
  for (size_t t = 0; t < numTriangles(); ++t)
    for (int i = 0; i < 3; ++i) count[edgeKey(tris_[3 * t + i], tris_[3 * t + (i + 1) % 3])]++;
  std::unordered_map<int, int> next;
  for (size_t t = 0; t < numTriangles(); ++t)
    for (int i = 0; i < 3; ++i) {
      const int a = tris_[3 * t + i], b = tris_[3 * t + (i + 1) % 3];
      if (count[edgeKey(a, b)] != 1) continue;
      if (!next.emplace(a, b).second)
        throw ParamError(fmt::format("the boundary touches itself at a node"));
      boundaryEdges_.push_back(a);
      boundaryEdges_.push_back(b);
    }
  std::vector<std::vector<int>> loops;
  std::unordered_map<int, char> used;
  for (size_t e = 0; e < boundaryEdges_.size(); e += 2) {
    const int start = boundaryEdges_[e];
    if (used[start]) continue;
    std::vector<int> loop;
    for (int v = start; !used[v];) {
      used[v] = 1;
      loop.push_back(v);
      auto it = next.find(v);
      if (it == next.end()) throw ParamError("a boundary loop is open");
      v = it->second;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

// As Gmsh: when every node is within Geometry.MatchMeshTolerance (1e-6) of the bounding
// box's diagonal from the mean plane, (u, v) are coordinates in that plane (oriented so
// that the triangles are counter-clockwise).
bool CompoundParam::projectOnPlane() {
  const size_t n = numNodes();
  double c[3] = {0, 0, 0}, nrm[3] = {0, 0, 0}, lo[3] = {1e300, 1e300, 1e300},
         hi[3] = {-1e300, -1e300, -1e300};
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      c[k] += xyz_[3 * i + k] / double(n);
      lo[k] = std::min(lo[k], xyz_[3 * i + k]), hi[k] = std::max(hi[k], xyz_[3 * i + k]);
    }
  for (size_t t = 0; t < numTriangles(); ++t) {
    const double* a = &xyz_[3 * tris_[3 * t]];
    const double* b = &xyz_[3 * tris_[3 * t + 1]];
    const double* d = &xyz_[3 * tris_[3 * t + 2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                 v[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    nrm[0] += u[1] * v[2] - u[2] * v[1], nrm[1] += u[2] * v[0] - u[0] * v[2],
        nrm[2] += u[0] * v[1] - u[1] * v[0];
  }
  const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
  const double diag = std::sqrt(dist2(lo, hi));
  if (!(len > 0) || !(diag > 0)) return false;
  for (double& x : nrm) x /= len;
  for (size_t i = 0; i < n; ++i) {
    const double* x = &xyz_[3 * i];
    if (std::abs((x[0] - c[0]) * nrm[0] + (x[1] - c[1]) * nrm[1] + (x[2] - c[2]) * nrm[2]) >
        1e-6 * diag)
      return false;
  }
  // e1: the axis least aligned with the normal, made orthogonal; e2 = n x e1.
  int k = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(nrm[j]) < std::abs(nrm[k])) k = j;
  double e1[3] = {0, 0, 0};
  e1[k] = 1;
  const double d = e1[k] * nrm[k];
  for (int j = 0; j < 3; ++j) e1[j] -= d * nrm[j];
  const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& x : e1) x /= l1;
  const double e2[3] = {nrm[1] * e1[2] - nrm[2] * e1[1], nrm[2] * e1[0] - nrm[0] * e1[2],
                        nrm[0] * e1[1] - nrm[1] * e1[0]};
  uv_.resize(2 * n);
  for (size_t i = 0; i < n; ++i) {
    const double q[3] = {xyz_[3 * i] - c[0], xyz_[3 * i + 1] - c[1], xyz_[3 * i + 2] - c[2]};
    uv_[2 * i] = q[0] * e1[0] + q[1] * e1[1] + q[2] * e1[2];
    uv_[2 * i + 1] = q[0] * e2[0] + q[1] * e2[1] + q[2] * e2[2];
  }
  return true;
}

// u, v harmonic (mean-value weights), the outer loop on the unit circle by arc length.
void CompoundParam::solveHarmonic(const std::vector<int>& outer) {
  const int n = int(numNodes());
  std::vector<double> bu(n, 0.), bv(n, 0.);
  std::vector<char> fixed(n, 0);
  double total = 0;
  std::vector<double> at(outer.size(), 0.);
  for (size_t i = 0; i < outer.size(); ++i) {
    at[i] = total;
    total += std::sqrt(dist2(&xyz_[3 * outer[i]], &xyz_[3 * outer[(i + 1) % outer.size()]]));
  }
  for (size_t i = 0; i < outer.size(); ++i) {
    const double a =
        total > 0 ? 2 * M_PI * at[i] / total : 2 * M_PI * double(i) / double(outer.size());
    fixed[outer[i]] = 1, bu[outer[i]] = std::cos(a), bv[outer[i]] = std::sin(a);
  }
  // Per edge, the (one or two) opposite corners.
  std::unordered_map<uint64_t, std::array<int, 2>> opp;
  for (size_t t = 0; t < numTriangles(); ++t)
    for (int i = 0; i < 3; ++i) {
      auto [it, fresh] = opp.try_emplace(edgeKey(tris_[3 * t + i], tris_[3 * t + (i + 1) % 3]),
                                         std::array<int, 2>{-1, -1});
      it->second[it->second[0] < 0 ? 0 : 1] = tris_[3 * t + (i + 2) % 3];
    }
  std::vector<Eigen::Triplet<double>> trip;
  auto halfTan = [this](int i, int j, int k) {
    if (k < 0) return 0.;
    const double* xi = &xyz_[3 * i];
    double e[3], a[3];
    for (int c = 0; c < 3; ++c) e[c] = xyz_[3 * j + c] - xi[c], a[c] = xyz_[3 * k + c] - xi[c];
    const double ne = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(ne > 0) || !(na > 0)) return 0.;
    const double c = std::clamp((e[0] * a[0] + e[1] * a[1] + e[2] * a[2]) / (ne * na), -1., 1.);
    return std::tan(0.5 * std::acos(c));
  };
  for (const auto& [key, o] : opp) {
    const int a = int(key >> 32), b = int(key & 0xffffffffu);
    for (int s = 0; s < 2; ++s) {
      const int i = s ? b : a, j = s ? a : b;
      if (fixed[i]) continue;
      const double ne = std::sqrt(dist2(&xyz_[3 * i], &xyz_[3 * j]));
      if (!(ne > 0)) throw ParamError("two nodes of the triangulation coincide");
      const double w = (halfTan(i, j, o[0]) + halfTan(i, j, o[1])) / ne;
      trip.emplace_back(i, j, -w);
      trip.emplace_back(i, i, w);
    }
  }
  for (int i = 0; i < n; ++i)
    if (fixed[i]) trip.emplace_back(i, i, 1.);
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) throw ParamError("the harmonic map's system is singular");
  Eigen::VectorXd ru = Eigen::Map<Eigen::VectorXd>(bu.data(), n),
                  rv = Eigen::Map<Eigen::VectorXd>(bv.data(), n);
  const Eigen::VectorXd u = lu.solve(ru), v = lu.solve(rv);
  uv_.resize(2 * n);
  for (int i = 0; i < n; ++i) uv_[2 * i] = u[i], uv_[2 * i + 1] = v[i];
}

void CompoundParam::computeForms() {
  form_.resize(tris_.size());
  for (size_t t = 0; t < numTriangles(); ++t) {
    const int* v = &tris_[3 * t];
    const double du1 = uv_[2 * v[1]] - uv_[2 * v[0]], dv1 = uv_[2 * v[1] + 1] - uv_[2 * v[0] + 1];
    const double du2 = uv_[2 * v[2]] - uv_[2 * v[0]], dv2 = uv_[2 * v[2] + 1] - uv_[2 * v[0] + 1];
    const double det = du1 * dv2 - du2 * dv1;
    double ju[3], jv[3];
    for (int c = 0; c < 3; ++c) {
      const double p1 = xyz_[3 * v[1] + c] - xyz_[3 * v[0] + c],
                   p2 = xyz_[3 * v[2] + c] - xyz_[3 * v[0] + c];
      ju[c] = (p1 * dv2 - p2 * dv1) / det;
      jv[c] = (p2 * du1 - p1 * du2) / det;
    }
    form_[3 * t] = ju[0] * ju[0] + ju[1] * ju[1] + ju[2] * ju[2];
    form_[3 * t + 1] = ju[0] * jv[0] + ju[1] * jv[1] + ju[2] * jv[2];
    form_[3 * t + 2] = jv[0] * jv[0] + jv[1] * jv[1] + jv[2] * jv[2];
  }
}

void CompoundParam::buildGrid() {
  double u1 = -1e300, v1 = -1e300;
  u0_ = v0_ = 1e300;
  for (size_t i = 0; i < numNodes(); ++i) {
    u0_ = std::min(u0_, uv_[2 * i]), u1 = std::max(u1, uv_[2 * i]);
    v0_ = std::min(v0_, uv_[2 * i + 1]), v1 = std::max(v1, uv_[2 * i + 1]);
  }
  const int side = std::max(1, int(std::sqrt(double(numTriangles()))));
  cell_ = std::max(u1 - u0_, v1 - v0_) / side;
  if (!(cell_ > 0)) cell_ = 1;
  nu_ = int((u1 - u0_) / cell_) + 1, nv_ = int((v1 - v0_) / cell_) + 1;
  auto range = [this](int t, int& i0, int& i1, int& j0, int& j1) {
    double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
    for (int k = 0; k < 3; ++k) {
      const int v = tris_[3 * t + k];
      a0 = std::min(a0, uv_[2 * v]), a1 = std::max(a1, uv_[2 * v]);
      b0 = std::min(b0, uv_[2 * v + 1]), b1 = std::max(b1, uv_[2 * v + 1]);
    }
    i0 = std::clamp(int((a0 - u0_) / cell_), 0, nu_ - 1),
    i1 = std::clamp(int((a1 - u0_) / cell_), 0, nu_ - 1);
    j0 = std::clamp(int((b0 - v0_) / cell_), 0, nv_ - 1),
    j1 = std::clamp(int((b1 - v0_) / cell_), 0, nv_ - 1);
  };
  cellStart_.assign(size_t(nu_) * nv_ + 1, 0);
  int i0, i1, j0, j1;
  for (size_t t = 0; t < numTriangles(); ++t) {
    range(int(t), i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) cellStart_[size_t(j) * nu_ + i + 1]++;
  }
  for (size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
  cellTris_.resize(cellStart_.back());
  std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (size_t t = 0; t < numTriangles(); ++t) {
    range(int(t), i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) cellTris_[fill[size_t(j) * nu_ + i]++] = int(t);
  }
}

// Barycentric coordinates of (u, v) in parameter triangle t; returns the smallest.
double CompoundParam::baryIn(int t, double u, double v, double b[3]) const {
  const int* tv = &tris_[3 * t];
  const double* a = &uv_[2 * tv[0]];
  const double* p = &uv_[2 * tv[1]];
  const double* c = &uv_[2 * tv[2]];
  const double det = (p[0] - a[0]) * (c[1] - a[1]) - (p[1] - a[1]) * (c[0] - a[0]);
  b[1] = ((u - a[0]) * (c[1] - a[1]) - (v - a[1]) * (c[0] - a[0])) / det;
  b[2] = ((p[0] - a[0]) * (v - a[1]) - (p[1] - a[1]) * (u - a[0])) / det;
  b[0] = 1 - b[1] - b[2];
  return std::min({b[0], b[1], b[2]});
}

CompoundParam::Location CompoundParam::locate(double u, double v) const {
  Location best;
  double bestMin = -1e300, b[3];
  auto consider = [&](int t) {
    const double m = baryIn(t, u, v, b);
    if (m > bestMin) {
      bestMin = m, best.tri = t;
      std::copy(b, b + 3, best.b);
    }
  };
  const int i = std::clamp(int((u - u0_) / cell_), 0, nu_ - 1),
            j = std::clamp(int((v - v0_) / cell_), 0, nv_ - 1);
  const size_t c = size_t(j) * nu_ + i;
  for (int k = cellStart_[c]; k < cellStart_[c + 1]; ++k) consider(cellTris_[k]);
  if (bestMin < -1e-9)  // outside the cell's triangles: the best of all
    for (size_t t = 0; t < numTriangles(); ++t) consider(int(t));
  if (bestMin < 0) {
    double s = 0;
    for (double& x : best.b) s += (x = std::max(0., x));
    for (double& x : best.b) x /= s;
  }
  return best;
}

std::array<double, 3> CompoundParam::point(const Location& l) const {
  std::array<double, 3> p{0, 0, 0};
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) p[c] += l.b[k] * xyz_[3 * tris_[3 * l.tri + k] + c];
  return p;
}

std::array<double, 2> CompoundParam::boundaryParam(const double* x) const {
  double best = 1e300;
  std::array<double, 2> uv{0, 0};
  for (size_t e = 0; e + 1 < boundaryEdges_.size(); e += 2) {
    const int a = boundaryEdges_[e], b = boundaryEdges_[e + 1];
    const double* pa = &xyz_[3 * a];
    const double* pb = &xyz_[3 * b];
    double d[3], ap[3];
    for (int c = 0; c < 3; ++c) d[c] = pb[c] - pa[c], ap[c] = x[c] - pa[c];
    const double l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double s =
        l2 > 0 ? std::clamp((ap[0] * d[0] + ap[1] * d[1] + ap[2] * d[2]) / l2, 0., 1.) : 0.;
    double q[3];
    for (int c = 0; c < 3; ++c) q[c] = pa[c] + s * d[c];
    const double dd = dist2(q, x);
    if (dd < best) {
      best = dd;
      uv = {(1 - s) * uv_[2 * a] + s * uv_[2 * b], (1 - s) * uv_[2 * a + 1] + s * uv_[2 * b + 1]};
    }
  }
  return uv;
}

std::array<double, 2> CompoundParam::projectParam(const double* x) const {
  double best = 1e300;
  std::array<double, 2> uv{0, 0};
  for (size_t t = 0; t < numTriangles(); ++t) {
    const int* v = &tris_[3 * t];
    double w[3] = {1, 0, 0};
    closestOnTriangle(x, &xyz_[3 * v[0]], &xyz_[3 * v[1]], &xyz_[3 * v[2]], w);
    double q[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) q[c] += w[k] * xyz_[3 * v[k] + c];
    const double dd = dist2(q, x);
    if (dd < best) {
      best = dd;
      uv = {0, 0};
      for (int k = 0; k < 3; ++k) uv[0] += w[k] * uv_[2 * v[k]], uv[1] += w[k] * uv_[2 * v[k] + 1];
    }
  }
  return uv;
}

}  // namespace geovm::mesh
