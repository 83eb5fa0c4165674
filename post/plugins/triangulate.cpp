// Plugin(Triangulate), as Gmsh 4.8.4's: the point elements of a view (SP, VP, TP) are
// projected on their least-squares mean plane and triangulated (Delaunay, the convex
// hull of the projections); the triangles, at the points' own coordinates, carry the
// points' values at every step in a new list-based view (ST, or VT / TT when the three
// points are vectors / tensors). Both of Gmsh's algorithms give the Delaunay
// triangulation; `Algorithm` is accepted and does not change it.
#include <fmt/format.h>

#include <cmath>

#include "mesh/tri2d/delaunay2d.h"
#include "mesh/tri2d/tri2d_core.h"
#include "post/plugins/list_elements.h"
#include "post/plugins/plugin.h"

namespace geovm::post {

namespace {

struct PointValues {
  double x[3];
  int numComp;
  std::vector<double> v;  // steps x numComp
};

// The unit normal of the least-squares plane through the points: the eigenvector of the
// smallest eigenvalue of their covariance (Jacobi rotations on the symmetric 3x3 matrix).
void meanPlaneNormal(const std::vector<PointValues>& pts, double n[3]) {
  double c[3] = {0, 0, 0}, a[3][3] = {}, v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const PointValues& p : pts)
    for (int k = 0; k < 3; ++k) c[k] += p.x[k] / double(pts.size());
  for (const PointValues& p : pts)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a[i][j] += (p.x[i] - c[i]) * (p.x[j] - c[j]);
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = std::fabs(a[0][1]) + std::fabs(a[0][2]) + std::fabs(a[1][2]);
    if (off < 1e-300) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0) continue;
        double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        double t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        double cs = 1 / std::sqrt(t * t + 1), sn = t * cs;
        for (int k = 0; k < 3; ++k) {  // A = J^T A J
          double akp = a[k][p], akq = a[k][q];
          a[k][p] = cs * akp - sn * akq, a[k][q] = sn * akp + cs * akq;
        }
        for (int k = 0; k < 3; ++k) {
          double apk = a[p][k], aqk = a[q][k];
          a[p][k] = cs * apk - sn * aqk, a[q][k] = sn * apk + cs * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = cs * vkp - sn * vkq, v[k][q] = sn * vkp + cs * vkq;
        }
      }
  }
  int m = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(a[k][k]) < std::fabs(a[m][m])) m = k;
  for (int k = 0; k < 3; ++k) n[k] = v[k][m];
}

}  // namespace

void runTriangulate(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  std::shared_ptr<const ListData> d = host.listData(index);
  std::vector<PointValues> pts;
  forEachListElement(*d, [&](const ConstListElement& e) {
    if (e.nodes != 1) return;
    PointValues p{{e.x(0), e.y(0), e.z(0)}, e.numComp, {}};
    for (int s = 0; s < e.steps; ++s)
      p.v.insert(p.v.end(), e.value(s, 0), e.value(s, 0) + e.numComp);
    pts.push_back(std::move(p));
  });
  if (pts.size() < 3) return host.error("Need at least 3 points to triangulate");
  double n[3], ex[3], ey[3];
  meanPlaneNormal(pts, n);
  int k = std::fabs(n[0]) < std::fabs(n[1]) ? (std::fabs(n[0]) < std::fabs(n[2]) ? 0 : 2)
                                            : (std::fabs(n[1]) < std::fabs(n[2]) ? 1 : 2);
  double axis[3] = {0, 0, 0};
  axis[k] = 1;
  ex[0] = axis[1] * n[2] - axis[2] * n[1];  // ex = axis x n, ey = n x ex
  ex[1] = axis[2] * n[0] - axis[0] * n[2];
  ex[2] = axis[0] * n[1] - axis[1] * n[0];
  double len = std::sqrt(ex[0] * ex[0] + ex[1] * ex[1] + ex[2] * ex[2]);
  for (double& c : ex) c /= len;
  ey[0] = n[1] * ex[2] - n[2] * ex[1];
  ey[1] = n[2] * ex[0] - n[0] * ex[2];
  ey[2] = n[0] * ex[1] - n[1] * ex[0];
  std::vector<double> uv;
  for (const PointValues& p : pts) {
    uv.push_back(p.x[0] * ex[0] + p.x[1] * ex[1] + p.x[2] * ex[2]);
    uv.push_back(p.x[0] * ey[0] + p.x[1] * ey[1] + p.x[2] * ey[2]);
  }
  if (v.number("Algorithm") != 0) host.info("Using new triangulation code");
  mesh::Tri2DMesh tri;
  try {
    tri = mesh::delaunay2D(uv);
  } catch (const mesh::Tri2DError& e) {
    return host.error(fmt::format("Plugin(Triangulate): {}", e.what()));
  }
  auto out = std::make_shared<ListData>();
  std::vector<double> coords, vals;
  for (size_t t = 0; t + 2 < tri.tris.size(); t += 3) {
    const PointValues* p[3];
    for (int j = 0; j < 3; ++j) {
      p[j] = &pts[size_t(tri.tris[t + size_t(j)])];
    }
    int nc = p[0]->numComp == p[1]->numComp && p[1]->numComp == p[2]->numComp ? p[0]->numComp : 1;
    coords.clear();
    vals.clear();
    for (const PointValues* q : p) coords.insert(coords.end(), q->x, q->x + 3);
    for (int s = 0; s < d->numTimeSteps; ++s)
      for (const PointValues* q : p)
        for (int c = 0; c < nc; ++c) vals.push_back(q->v[size_t(nc * s + c)]);
    out->addElement(3 * kTriangle + (nc == 1 ? 0 : nc == 3 ? 1 : 2), false, coords, vals);
  }
  out->time = d->time;
  out->name = d->name + "_Triangulate";
  out->finalize();
  host.addView(out, d->name + "_Triangulate.pos");
}

}  // namespace geovm::post
