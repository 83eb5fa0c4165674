// Plugin(Tetrahedralize), as Gmsh 4.8.4's: the points of a list-based view (SP, VP, TP,
// in that order) become the tetrahedra of their 3D Delaunay triangulation in a new view
// "<name>_Tetrahedralize" (scalar, vector or tensor tetrahedra by the points' values,
// every time step; a tetrahedron whose points hold different kinds of values is skipped
// with gmsh's warning). As Gmsh's delaunayMeshIn3D, each point is first moved by
// d * Mesh.RandomFactor3D * rand() / RAND_MAX along x, y and z (d the norm of the largest
// absolute coordinates; rand() glibc's sequence, PluginState::rand), which breaks the ties
// of cospherical points (grids) as Gmsh does and is kept in the output coordinates; the
// points are inserted in the 1.3-times enlarged box of the moved points, and the
// tetrahedra touching the box's corners are dropped. Bowyer-Watson insertion by
// mesh/delaunay3d's kernel with exact predicates: the same tetrahedra as Gmsh's, in
// another order.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numeric>

#include "common/numerics/predicates.h"
#include "common/source_loc.h"
#include "mesh/delaunay3d/refine3d.h"
#include "mesh/delaunay3d/tet_kernel.h"
#include "post/plugins/list_elements.h"
#include "post/plugins/numerical.h"

namespace geovm::post {

namespace {

constexpr double kRandMax = 2147483647.;  // glibc's RAND_MAX

// A point of the view: coordinates (moved) and its values (numComp per step).
struct ViewPoint {
  double xyz[3];
  std::vector<double> val;
};

std::vector<ViewPoint> viewPoints(const ListData& d) {
  std::vector<ViewPoint> pts;
  forEachListElement(d, [&](const ConstListElement& e) {
    if (e.nodes != 1) return;
    ViewPoint p{{e.x(0), e.y(0), e.z(0)}, {}};
    for (int s = 0; s < e.steps; ++s)
      p.val.insert(p.val.end(), e.value(s, 0), e.value(s, 0) + e.numComp);
    pts.push_back(std::move(p));
  });
  return pts;
}

// Gmsh's shift of every point by the session's rand() sequence.
void shiftPoints(std::vector<ViewPoint>& pts, double randFactor, PluginHost& host) {
  double mx = 0, my = 0, mz = 0;
  for (const ViewPoint& p : pts) {
    mx = std::max(mx, std::abs(p.xyz[0]));
    my = std::max(my, std::abs(p.xyz[1]));
    mz = std::max(mz, std::abs(p.xyz[2]));
  }
  double d = std::sqrt(mx * mx + my * my + mz * mz);
  for (ViewPoint& p : pts)
    for (double& c : p.xyz) c += d * randFactor * double(host.rand()) / kRandMax;
}

// The Delaunay tetrahedra (4 indices into pts each) of the points in Gmsh's enclosing box.
std::vector<int> delaunay(const std::vector<ViewPoint>& pts) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const ViewPoint& p : pts)
    for (int k = 0; k < 3; ++k)
      lo[k] = std::min(lo[k], p.xyz[k]), hi[k] = std::max(hi[k], p.xyz[k]);
  double blo[3], bhi[3];
  for (int k = 0; k < 3; ++k) {
    double c = (lo[k] + hi[k]) / 2;
    blo[k] = c + (lo[k] - c) * 1.3, bhi[k] = c + (hi[k] - c) * 1.3;
  }
  std::vector<double> xyz;
  for (int i = 0; i < 8; ++i) {  // Gmsh's corner order
    bool x = i == 1 || i == 2 || i == 5 || i == 6, y = i == 2 || i == 3 || i == 6 || i == 7;
    xyz.insert(xyz.end(), {x ? bhi[0] : blo[0], y ? bhi[1] : blo[1], i >= 4 ? bhi[2] : blo[2]});
  }
  std::vector<int> tets = {7, 2, 3, 1, 7, 0, 1, 3, 1, 6, 7, 2, 1, 0, 7, 4, 4, 1, 5, 7, 7, 1, 5, 6};
  for (size_t t = 0; t < tets.size(); t += 4) {
    const double* c[4];
    for (int k = 0; k < 4; ++k) c[k] = &xyz[3 * size_t(tets[t + size_t(k)])];
    double o = numerics::orient3d(c[0], c[1], c[2], c[3]);
    if (o == 0) throw ScriptError("Plugin(Tetrahedralize): the points are coplanar");
    if (o > 0) std::swap(tets[t], tets[t + 1]);
  }
  mesh::d3::TetMesh m = mesh::d3::buildTetMesh(xyz, std::vector<double>(8, 1.),
                                               std::vector<double>(8, 1.), tets, {}, {});
  std::vector<size_t> order(pts.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::vector<uint64_t> key(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) key[i] = mesh::d3::hilbertIndex(pts[i].xyz, blo, bhi);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key[a] < key[b]; });
  std::vector<int> index(pts.size() + 8, -1);  // kernel point -> view point
  mesh::d3::InsertWork w;
  int start = 0;
  for (size_t i : order) {
    int t = mesh::d3::locate(m, start, pts[i].xyz, w);
    auto r = t < 0 ? mesh::d3::Insert::Lost : mesh::d3::insertPoint(m, t, pts[i].xyz, 1, 1, 0, w);
    if (r != mesh::d3::Insert::Ok)
      throw ScriptError(
          fmt::format("Plugin(Tetrahedralize): could not insert point ({:g}, {:g}, {:g})",
                      pts[i].xyz[0], pts[i].xyz[1], pts[i].xyz[2]));
    index[m.numPoints() - 1] = int(i);
    start = w.created.front();
  }
  std::vector<int> out;
  std::vector<int> live = mesh::d3::liveTets(m);
  for (size_t t = 0; t < live.size(); t += 4) {
    if (std::any_of(&live[t], &live[t] + 4, [&](int v) { return index[size_t(v)] < 0; })) continue;
    for (int k = 0; k < 4; ++k) out.push_back(index[size_t(live[t + size_t(k)])]);
  }
  return out;
}

}  // namespace

void runTetrahedralize(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  auto d = host.listData(index);
  std::vector<ViewPoint> pts = viewPoints(*d);
  if (pts.size() < 4) return host.error("Need at least 4 points to tetrahedralize");
  int steps = d->numTimeSteps;
  host.info(fmt::format("Tetrahedrizing {} nodes...", pts.size()));
  auto wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  shiftPoints(pts, host.optionNumber("Mesh.RandomFactor3D"), host);
  host.rand();  // Gmsh's insertion starts its walk from a random tetrahedron
  std::vector<int> tets = delaunay(pts);
  host.info(
      fmt::format("Done tetrahedrizing {} nodes (Wall {:g}s, CPU {:g}s)", pts.size(),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count(),
                  double(std::clock() - cpu) / CLOCKS_PER_SEC));
  auto out = std::make_shared<ListData>();
  std::vector<double> coords, vals;
  for (size_t t = 0; t < tets.size(); t += 4) {
    const ViewPoint* p[4];
    for (int k = 0; k < 4; ++k) p[k] = &pts[size_t(tets[t + size_t(k)])];
    int numComp = 0;
    for (int c : {9, 3, 1})
      if (std::all_of(p, p + 4,
                      [&](const ViewPoint* q) { return int(q->val.size()) == c * steps; }))
        numComp = c;
    if (!numComp) {
      host.warning("Skipping unknown type of data");
      continue;
    }
    coords.clear(), vals.clear();
    for (const ViewPoint* q : p) coords.insert(coords.end(), q->xyz, q->xyz + 3);
    for (int s = 0; s < steps; ++s)
      for (const ViewPoint* q : p)
        vals.insert(vals.end(), q->val.begin() + s * numComp, q->val.begin() + (s + 1) * numComp);
    out->addElement(listOf(kTetrahedron, numComp), false, coords, vals);
  }
  out->time = d->time;
  addNamedView(host, out, d->name + "_Tetrahedralize");
}

}  // namespace geovm::post
