// Plugins Warp and Transform (at the end), as Gmsh 4.8.4's. Warp: the nodes of a list-based view
// move by `Factor` times the vectors of step `TimeStep` of `OtherView` (the same elements, node by
// node), or, when both View and OtherView are < 0, by the surface normals of the view's triangles
// and quadrangles (averaged at shared points within `SmoothingAngle` degrees) times the
// view's scalar value at step 0. Points never move; list-based views have one set of
// coordinates for every step. Normals are kept as Gmsh keeps them, quantized to signed
// bytes (127 per unit), so the displacements agree with its to the same precision.
// Mesh-based views would move the mesh's nodes: an error for now.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>

#include "post/plugins/list_elements.h"
#include "post/plugins/plugin.h"

namespace geovm::post {

namespace {

signed char toByte(double f) {
  float c = float(f) * 127.f;
  return c > 127.f ? 127 : c < -127.f ? -127 : static_cast<signed char>(int(c));
}
double fromByte(signed char c) { return float(c) / 127.f; }

void normal3(const double* x, const double* y, const double* z, double n[3]) {
  double t1[3] = {x[1] - x[0], y[1] - y[0], z[1] - z[0]};
  double t2[3] = {x[2] - x[0], y[2] - y[0], z[2] - z[0]};
  n[0] = t1[1] * t2[2] - t1[2] * t2[1];
  n[1] = t1[2] * t2[0] - t1[0] * t2[2];
  n[2] = t1[0] * t2[1] - t1[1] * t2[0];
  double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (l > 0)
    for (int k = 0; k < 3; ++k) n[k] /= l;
}

// Normals averaged by point, in clusters of normals within `tol` degrees of each other
// (Gmsh's smooth_normals: points equal within 1e-6, at most 100 clusters per point and
// 100 normals per cluster, the running average stored as bytes).
class SmoothNormals {
 public:
  explicit SmoothNormals(double tol) : tol_(float(tol)) {}
  void add(const double p[3], const double n[3]) {
    std::vector<Cluster>& cs = points_[key(p)];
    Byte3 b = {toByte(n[0]), toByte(n[1]), toByte(n[2])};
    if (cs.size() > 100) return;
    for (Cluster& c : cs)
      if (tol_ >= 180.f || std::fabs(angle(c.n, b)) < tol_) {
        if (c.nb < 100) {
          float c1 = float(c.nb) / float(c.nb + 1), c2 = 1.f / float(c.nb + 1);
          for (int k = 0; k < 3; ++k)
            c.n[k] = static_cast<signed char>(int(c1 * float(c.n[k]) + c2 * float(b[k])));
          ++c.nb;
        }
        return;
      }
    cs.push_back({b, 0});
  }
  // The smoothed normal at p of the cluster within tol of n (n unchanged if none).
  void get(const double p[3], double n[3]) const {
    auto it = points_.find(key(p));
    if (it == points_.end()) return;
    Byte3 b = {toByte(n[0]), toByte(n[1]), toByte(n[2])};
    for (const Cluster& c : it->second)
      if (std::fabs(angle(c.n, b)) < tol_) {
        for (int k = 0; k < 3; ++k) n[k] = fromByte(c.n[k]);
        return;
      }
  }

 private:
  using Byte3 = std::array<signed char, 3>;
  struct Cluster {
    Byte3 n;
    int nb;
  };
  struct Key {
    float x[3];
  };
  struct Less {
    bool operator()(const Key& a, const Key& b) const {
      for (int k = 0; k < 3; ++k) {
        if (b.x[k] - a.x[k] > 1e-6f) return true;
        if (b.x[k] - a.x[k] < -1e-6f) return false;
      }
      return false;
    }
  };
  static Key key(const double p[3]) { return {{float(p[0]), float(p[1]), float(p[2])}}; }
  // The angle in degrees between two byte normals.
  static float angle(const Byte3& a, const Byte3& b) {
    double u[3], v[3], c[3];
    for (int k = 0; k < 3; ++k) u[k] = fromByte(a[k]), v[k] = fromByte(b[k]);
    auto unit = [](double* w) {
      double l = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      if (l > 0)
        for (int k = 0; k < 3; ++k) w[k] /= l;
    };
    unit(u);
    unit(v);
    c[0] = u[1] * v[2] - u[2] * v[1];
    c[1] = u[2] * v[0] - u[0] * v[2];
    c[2] = u[0] * v[1] - u[1] * v[0];
    double cs = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    double sn = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    return float(std::atan2(sn, cs) * 180. / M_PI);
  }
  float tol_;
  std::map<Key, std::vector<Cluster>, Less> points_;
};

}  // namespace

void runWarp(const PluginValues& v, PluginHost& host) {
  double factor = v.number("Factor");
  int timeStep = int(v.number("TimeStep"));
  int iView = int(v.number("View")), otherView = int(v.number("OtherView"));
  int i1 = pluginView(host, iView);
  if (i1 < 0) return;
  if (otherView < 0) otherView = iView;
  int i2 = pluginView(host, otherView);
  if (i2 < 0) return;
  ListData* d1 = host.view(i1).list();
  if (!d1)
    return host.error(
        "Plugin(Warp) on a mesh-based view (moving the mesh's nodes) is not implemented yet");
  std::shared_ptr<const ListData> d2 = host.listData(i2);
  if (d1->numElements() != d2->numElements()) return host.error("Incompatible views");
  if (timeStep < 0 || timeStep > d2->numTimeSteps - 1)
    return host.error(fmt::format("Invalid TimeStep ({}) in View[{}]", timeStep, i2));
  std::unique_ptr<SmoothNormals> normals;
  if (otherView < 0) {
    normals = std::make_unique<SmoothNormals>(v.number("SmoothingAngle"));
    forEachListElement(*d1, [&](const ListElement& e) {
      if (e.shape != kTriangle && e.shape != kQuadrangle) return;
      double n[3];
      normal3(&e.x(0), &e.y(0), &e.z(0), n);
      for (int k = 0; k < (e.shape == kTriangle ? 3 : 4); ++k) {
        double p[3] = {e.x(k), e.y(k), e.z(k)};
        normals->add(p, n);
      }
    });
  }
  std::vector<ConstListElement> others;
  forEachListElement(*d2, [&](const ConstListElement& e) { others.push_back(e); });
  size_t k = 0;
  forEachListElement(*d1, [&](const ListElement& e) {
    const ConstListElement& o = others[k++];
    if (e.nodes < 2) return;
    double n[3] = {0, 0, 0};
    bool surface = e.dim() == 2;
    if (normals && surface) normal3(&e.x(0), &e.y(0), &e.z(0), n);
    for (int i = 0; i < e.nodes; ++i) {
      double mult = 1, val[3] = {n[0], n[1], n[2]};
      if (normals) {
        if (surface) {
          double p[3] = {e.x(i), e.y(i), e.z(i)};
          normals->get(p, val);
          mult = e.steps > 0 ? scalarOf(e.numComp, e.value(0, i)) : 0;
        }
      } else if (o.numComp == 3 && o.nodes == e.nodes && timeStep < o.steps) {
        for (int c = 0; c < 3; ++c) val[c] = o.value(timeStep, i)[c];
      }
      e.x(i) += factor * mult * val[0];
      e.y(i) += factor * mult * val[1];
      e.z(i) += factor * mult * val[2];
    }
  });
  d1->finalize();
}

// Plugin(Transform): x' = A x + T on every node of a list-based view (SwapOrientation
// only reorients mesh-based views in Gmsh, so a list-based view keeps its node order).
void runTransform(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, int(v.number("View")));
  if (index < 0) return;
  ListData* d = host.view(index).list();
  if (!d)
    return host.error(
        "Plugin(Transform) on a mesh-based view (moving the mesh's nodes) is not implemented yet");
  double A[3][3], T[3] = {v.number("Tx"), v.number("Ty"), v.number("Tz")};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A[i][j] = v.number(fmt::format("A{}{}", i + 1, j + 1));
  forEachListElement(*d, [&](const ListElement& e) {
    for (int n = 0; n < e.nodes; ++n) {
      double x[3] = {e.x(n), e.y(n), e.z(n)};
      e.x(n) = A[0][0] * x[0] + A[0][1] * x[1] + A[0][2] * x[2] + T[0];
      e.y(n) = A[1][0] * x[0] + A[1][1] * x[1] + A[1][2] * x[2] + T[1];
      e.z(n) = A[2][0] * x[0] + A[2][1] * x[1] + A[2][2] * x[2] + T[2];
    }
  });
  d->finalize();
}

}  // namespace geovm::post
