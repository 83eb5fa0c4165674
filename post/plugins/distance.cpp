// Plugin(Distance), as Gmsh 4.8.4's: distances of every mesh node to the elements of the
// entities of physical groups `PhysicalPoint` (dimension 0), `PhysicalLine` (1) and
// `PhysicalSurface` (2), or, when the three are 0, of every entity of the mesh's
// dimension minus one; a new list-based view "distance" (time 0) of scalar elements on
// the first-order nodes of the elements of the mesh's dimension. DistanceType 0: the
// Euclidean distance to their line and triangle elements (point elements, on which Gmsh
// 4.8.4 crashes, are distances to their node). DistanceType t > 0: Gmsh's PDE
// approximation [Legrand et al. 2006], u solving mu^2 lap(u) - u = -1 on the elements of
// the mesh's dimension with u = 0 on the targets' nodes (mu = t times the diagonal of
// their box), then -mu log(1 - min(u, 0.9999)); first-order simplices, exact P1
// matrices. MinScale > 0 and MaxScale > 0 map [min, max] onto [MinScale, MaxScale];
// MinScale alone is added. Without a target entity the view is empty, as Gmsh's.
#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "common/source_loc.h"
#include "mesh/element_types.h"
#include "post/plugins/numerical.h"
#include "post/views/model_data.h"

namespace geovm::post {

namespace {

struct Vec {
  double x, y, z;
};
Vec sub(const double* a, const double* b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double dist(const double* p, const double* a, Vec d, double t) {
  return std::hypot(p[0] - (a[0] + d.x * t), p[1] - (a[1] + d.y * t), p[2] - (a[2] + d.z * t));
}

// The distance from p to segment [a, b] (Gmsh's clamped projection).
double segmentDistance(const double* p, const double* a, const double* b) {
  Vec ab = sub(b, a);
  double t = dot(sub(p, a), ab) / dot(ab, ab);
  return dist(p, a, ab, std::clamp(t, 0., 1.));
}

// Distances from every point to triangle (a, b, c) as Gmsh's signedDistancesPointsTriangle
// computes them, in absolute value: the distance to the plane when the point projects
// inside, otherwise the least distance to the edges it projects onto and to the corners.
// A degenerate triangle gives 1e22 (no update), as Gmsh's.
class TriangleDistance {
 public:
  TriangleDistance(const double* a, const double* b, const double* c) : a_(a), b_(b), c_(c) {
    t1_ = sub(b, a), t2_ = sub(c, a), t3_ = sub(c, b);
    Vec n{t1_.y * t2_.z - t1_.z * t2_.y, t1_.z * t2_.x - t1_.x * t2_.z,
          t1_.x * t2_.y - t1_.y * t2_.x};
    double len = std::sqrt(dot(n, n));
    if (len > 0) n = {n.x / len, n.y / len, n.z / len};
    // columns t1, t2, -n: its inverse maps p - a to (u, v, d)
    double m[3][3] = {{t1_.x, t2_.x, -n.x}, {t1_.y, t2_.y, -n.y}, {t1_.z, t2_.z, -n.z}};
    det_ = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (det_ == 0) return;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
        inv_[i][j] = (m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]) / det_;
      }
  }
  double operator()(const double* p) const {
    if (det_ == 0) return 1e22;
    Vec q = sub(p, a_);
    double u = inv_[0][0] * q.x + inv_[0][1] * q.y + inv_[0][2] * q.z;
    double v = inv_[1][0] * q.x + inv_[1][1] * q.y + inv_[1][2] * q.z;
    double d = inv_[2][0] * q.x + inv_[2][1] * q.y + inv_[2][2] * q.z;
    if (u >= 0 && v >= 0 && 1. - u - v >= 0.0) return std::abs(d);
    double best = 1e10;
    double s12 = dot(q, t1_) / dot(t1_, t1_), s13 = dot(q, t2_) / dot(t2_, t2_);
    double s23 = dot(sub(p, b_), t3_) / dot(t3_, t3_);
    if (s12 >= 0 && s12 <= 1) best = std::min(best, dist(p, a_, t1_, s12));
    if (s13 >= 0 && s13 <= 1) best = std::min(best, dist(p, a_, t2_, s13));
    if (s23 >= 0 && s23 <= 1) best = std::min(best, dist(p, b_, t3_, s23));
    for (const double* corner : {a_, b_, c_}) best = std::min(best, dist(p, corner, {0, 0, 0}, 0));
    return best;
  }

 private:
  const double *a_, *b_, *c_;
  Vec t1_{}, t2_{}, t3_{};
  double det_ = 0, inv_[3][3] = {};
};

// Whether the plugin measures the distance to entity e.
bool target(const mesh::MeshEntity& e, int maxDim, const int ids[3]) {
  if (!ids[0] && !ids[1] && !ids[2]) return e.dim == maxDim - 1;
  if (e.dim > 2) return false;
  return std::any_of(e.physicals.begin(), e.physicals.end(),
                     [&](int p) { return p == ids[e.dim]; });
}

// The least distance of every node (by its index in `pts`) to the target elements;
// false when there is no target entity.
bool distances(const mesh::Mesh& m, const mesh::NodeIndex& nodes, const std::vector<mesh::Tag>& pts,
               int maxDim, const int ids[3], std::vector<double>& d) {
  bool any = false;
  d.assign(pts.size(), 1e22);
  for (const mesh::MeshEntity& e : m.entities()) {
    if (!target(e, maxDim, ids)) continue;
    any = true;
    for (const mesh::ElementBlock& b : e.blocks) {
      const mesh::ElementType& t = mesh::elementType(b.type);
      for (size_t k = 0; k < b.size(); ++k) {
        const mesh::Tag* n = &b.nodes[k * size_t(t.numNodes)];
        const double* a = nodes.xyz(n[0]);
        auto update = [&](auto f) {
          for (size_t i = 0; i < pts.size(); ++i) d[i] = std::min(d[i], f(nodes.xyz(pts[i])));
        };
        if (t.family == mesh::Family::Line)
          update([&](const double* p) { return segmentDistance(p, a, nodes.xyz(n[1])); });
        else if (t.family == mesh::Family::Triangle)
          update(TriangleDistance(a, nodes.xyz(n[1]), nodes.xyz(n[2])));
        else if (t.family == mesh::Family::Point)
          update([&](const double* p) { return dist(p, a, {0, 0, 0}, 0); });
      }
    }
  }
  return any;
}

// The exact P1 matrices of simplex `n` (d + 1 nodes, d = 1, 2, 3, possibly embedded in a
// higher dimension): a * stiffness + mass, added to `trip` at the nodes' dofs (-1:
// fixed, dropped), and its load (the integral of each shape function) into `rhs`.
void addSimplex(const mesh::NodeIndex& nodes, const mesh::Tag* n, int d, double a,
                const std::vector<int>& dof, std::vector<Eigen::Triplet<double>>& trip,
                std::vector<double>& rhs) {
  Vec e[3];
  for (int i = 0; i < d; ++i) e[i] = sub(nodes.xyz(n[i + 1]), nodes.xyz(n[0]));
  double g[3][3] = {}, ginv[3][3] = {}, det = 0;
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < d; ++j) g[i][j] = dot(e[i], e[j]);
  if (d == 1) det = g[0][0], ginv[0][0] = 1 / det;
  if (d == 2) {
    det = g[0][0] * g[1][1] - g[0][1] * g[1][0];
    ginv[0][0] = g[1][1] / det, ginv[1][1] = g[0][0] / det;
    ginv[0][1] = ginv[1][0] = -g[0][1] / det;
  }
  if (d == 3) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
        ginv[i][j] = g[r0][c0] * g[r1][c1] - g[r0][c1] * g[r1][c0];
      }
    det = g[0][0] * ginv[0][0] + g[0][1] * ginv[1][0] + g[0][2] * ginv[2][0];
    for (auto& row : ginv)
      for (double& x : row) x /= det;
  }
  if (!(det > 0)) throw ScriptError("Plugin(Distance): a degenerate element");
  double vol = std::sqrt(det) / (d == 1 ? 1 : d == 2 ? 2 : 6);
  // grad(l_i) . grad(l_j): ginv for i, j >= 1; l_0 = 1 - sum of the others
  double gg[4][4] = {};
  for (int i = 1; i <= d; ++i)
    for (int j = 1; j <= d; ++j) {
      gg[i][j] = ginv[i - 1][j - 1];
      gg[0][j] -= gg[i][j];
    }
  for (int i = 0; i <= d; ++i)
    for (int j = 1; j <= d; ++j) gg[i][0] -= gg[i][j];
  for (int i = 0; i <= d; ++i) {
    if (dof[n[i]] < 0) continue;
    rhs[size_t(dof[n[i]])] += vol / (d + 1);
    for (int j = 0; j <= d; ++j) {
      if (dof[n[j]] < 0) continue;
      double mass = vol * (i == j ? 2 : 1) / ((d + 1) * (d + 2));
      trip.emplace_back(dof[n[i]], dof[n[j]], a * vol * gg[i][j] + mass);
    }
  }
}

// Gmsh's PDE distance at every node of `pts` (see the top); false when there is no
// target entity.
bool pdeDistances(const mesh::Mesh& m, const mesh::NodeIndex& nodes,
                  const std::vector<mesh::Tag>& pts, int maxDim, const int ids[3], double type,
                  std::vector<double>& d) {
  std::vector<int> dof(m.maxNodeTag() + 1, -2);  // -2: unknown, -1: fixed
  mesh::BBox box;
  bool any = false;
  for (const mesh::MeshEntity& e : m.entities()) {
    if (!target(e, maxDim, ids)) continue;
    any = true;
    for (const mesh::ElementBlock& b : e.blocks)
      for (mesh::Tag n : b.nodes) dof[n] = -1, box.add(nodes.xyz(n));
  }
  if (!any) return false;
  int count = 0;
  for (const mesh::MeshEntity& e : m.entities())
    if (e.dim == maxDim)
      for (const mesh::ElementBlock& b : e.blocks) {
        const mesh::ElementType& t = mesh::elementType(b.type);
        bool simplex = t.family == mesh::Family::Line || t.family == mesh::Family::Triangle ||
                       t.family == mesh::Family::Tetrahedron;
        if (!simplex || t.order > 1)
          throw ScriptError(fmt::format(
              "Plugin(Distance) with DistanceType > 0 on {} elements is not implemented yet",
              t.name));
        for (mesh::Tag n : b.nodes)
          if (dof[n] == -2) dof[n] = count++;
      }
  double dx = box.max[0] - box.min[0], dy = box.max[1] - box.min[1], dz = box.max[2] - box.min[2];
  double mu = type * std::sqrt(dx * dx + dy * dy + dz * dz);
  std::vector<Eigen::Triplet<double>> trip;
  std::vector<double> rhs(size_t(count), 0.);
  for (const mesh::MeshEntity& e : m.entities())
    if (e.dim == maxDim)
      for (const mesh::ElementBlock& b : e.blocks) {
        int per = b.nodesPerElement();
        for (size_t k = 0; k < b.size(); ++k)
          addSimplex(nodes, &b.nodes[k * size_t(per)], maxDim, mu * mu, dof, trip, rhs);
      }
  Eigen::VectorXd u = Eigen::VectorXd::Zero(count);
  if (count) {
    Eigen::SparseMatrix<double> A(count, count);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    if (ldlt.info() != Eigen::Success) throw ScriptError("Plugin(Distance): singular system");
    u = ldlt.solve(Eigen::Map<Eigen::VectorXd>(rhs.data(), count));
  }
  d.resize(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    int k = dof[pts[i]];
    double value = k >= 0 ? std::min(0.9999, u[k]) : 0.;
    d[i] = -mu * std::log(1. - value);
  }
  return true;
}

}  // namespace

void runDistance(const PluginValues& v, PluginHost& host) {
  int ids[3] = {v.integer("PhysicalPoint"), v.integer("PhysicalLine"),
                v.integer("PhysicalSurface")};
  double minScale = v.number("MinScale"), maxScale = v.number("MaxScale");
  const mesh::Mesh& m = host.mesh();
  if (!m.numNodes()) return host.error("Plugin(Distance) needs a mesh");
  int maxDim = m.meshDim();
  mesh::NodeIndex nodes(m);
  std::vector<mesh::Tag> pts;
  for (const mesh::MeshEntity& e : m.entities())
    pts.insert(pts.end(), e.nodeTags.begin(), e.nodeTags.end());
  std::vector<double> d;
  auto out = std::make_shared<ListData>();
  out->time = {0};
  double type = v.number("DistanceType");
  bool any = type > 0 ? pdeDistances(m, nodes, pts, maxDim, ids, type, d)
                      : distances(m, nodes, pts, maxDim, ids, d);
  if (!any) {  // an empty view, as Gmsh's
    const char* what[3] = {"Point", "Line", "Surface"};
    for (int k = 0; k < 3; ++k)
      if (ids[k]) host.warning(fmt::format("Physical {} {} does not exist", what[k], ids[k]));
    addNamedView(host, out, "distance");
    return;
  }
  std::vector<double> byTag(m.maxNodeTag() + 1, 0.);
  double lo = 1e22, hi = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    byTag[pts[i]] = d[i];
    lo = std::min(lo, d[i]), hi = std::max(hi, d[i]);
  }
  std::vector<double> coords, vals;
  for (const mesh::MeshEntity& e : m.entities()) {
    if (e.dim != maxDim) continue;
    for (mesh::Family f : mesh::kGmshFamilyOrder)
      for (const mesh::ElementBlock& b : e.blocks) {
        const mesh::ElementType& t = mesh::elementType(b.type);
        if (t.family != f) continue;
        for (size_t k = 0; k < b.size(); ++k) {
          coords.clear(), vals.clear();
          for (int c = 0; c < t.numCorners; ++c) {
            mesh::Tag n = b.nodes[k * size_t(t.numNodes) + size_t(c)];
            const double* p = nodes.xyz(n);
            coords.insert(coords.end(), {p[0], p[1], p[2]});
            double x = byTag[n];
            if (minScale > 0 && maxScale > 0 && hi != lo)
              x = minScale + (x - lo) / (hi - lo) * (maxScale - minScale);
            else if (minScale > 0)
              x = minScale + x;
            vals.push_back(x);
          }
          out->addElement(3 * shapeOf(f), false, coords, vals);
        }
      }
  }
  addNamedView(host, out, "distance");
}

}  // namespace geovm::post
