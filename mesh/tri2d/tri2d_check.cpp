// The invariant checker of 2D triangulations (used by the kernel's tests and available to
// the surface mesher's): conformity, orientation, boundary, area and Delaunay property.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "common/numerics/predicates.h"
#include "mesh/tri2d/delaunay2d.h"

namespace geovm::mesh {
namespace {

uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
}

// Each edge's uses: up to two (triangle, opposite vertex) records.
struct EdgeUse {
  int n = 0;
  int tri[2] = {-1, -1};
  int opp[2] = {-1, -1};
};

}  // namespace

std::string checkTriangulation(const std::vector<double>& xy, const std::vector<int>& tris,
                               const CheckSpec& spec) {
  std::string err;
  int problems = 0;
  auto report = [&](const std::string& s) {
    if (++problems <= 10) err += s + "\n";
  };
  const int nv = int(xy.size() / 2), nt = int(tris.size() / 3);
  const double* P = xy.data();
  std::unordered_map<uint64_t, EdgeUse> edges;
  edges.reserve(size_t(nt) * 2);
  long double area = 0.0;
  for (int t = 0; t < nt; ++t) {
    const int* v = &tris[3 * t];
    if (std::min({v[0], v[1], v[2]}) < 0 || std::max({v[0], v[1], v[2]}) >= nv) {
      report(fmt::format("triangle {} has an invalid node index", t));
      continue;
    }
    const double o = numerics::orient2d(P + 2 * v[0], P + 2 * v[1], P + 2 * v[2]);
    if (!(o > 0)) report(fmt::format("triangle {} is not counter-clockwise (orient2d {})", t, o));
    const double* a = P + 2 * v[0];
    const double* b = P + 2 * v[1];
    const double* c = P + 2 * v[2];
    area += 0.5L * (long double)((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    for (int i = 0; i < 3; ++i) {
      EdgeUse& e = edges[edgeKey(v[(i + 1) % 3], v[(i + 2) % 3])];
      if (e.n < 2) {
        e.tri[e.n] = t;
        e.opp[e.n] = v[i];
      }
      ++e.n;
    }
  }
  std::unordered_map<uint64_t, int> bnd, emb;
  for (size_t i = 0; i + 1 < spec.boundary.size(); i += 2)
    bnd[edgeKey(spec.boundary[i], spec.boundary[i + 1])] = 1;
  for (size_t i = 0; i + 1 < spec.embedded.size(); i += 2)
    emb[edgeKey(spec.embedded[i], spec.embedded[i + 1])] = 1;
  for (const auto& [key, e] : edges) {
    const int a = int(key >> 32), b = int(uint32_t(key));
    if (e.n > 2) report(fmt::format("edge {}-{} is used by {} triangles", a, b, e.n));
    const bool isB = bnd.count(key) != 0;
    if (e.n == 1 && !isB) report(fmt::format("edge {}-{} is a boundary edge but no segment", a, b));
    if (e.n == 2 && isB) report(fmt::format("segment {}-{} is inside the mesh", a, b));
    if (spec.delaunay && e.n == 2 && !isB && !emb.count(key)) {
      const int* t = &tris[3 * e.tri[0]];
      const double s =
          numerics::incircle(P + 2 * t[0], P + 2 * t[1], P + 2 * t[2], P + 2 * e.opp[1]);
      if (s > 0) report(fmt::format("edge {}-{} is not locally Delaunay", a, b));
    }
  }
  for (const auto& [key, one] : bnd) {
    auto it = edges.find(key);
    if (it == edges.end())
      report(fmt::format("segment {}-{} is missing", int(key >> 32), int(uint32_t(key))));
  }
  for (const auto& [key, one] : emb) {
    auto it = edges.find(key);
    if (it == edges.end() || it->second.n != 2)
      report(fmt::format("embedded segment {}-{} is missing", int(key >> 32), int(uint32_t(key))));
  }
  if (spec.expectedArea > 0 &&
      std::fabs(double(area) - spec.expectedArea) > 1e-12 * spec.expectedArea)
    report(fmt::format("area {:.17g} differs from the expected {:.17g}", double(area),
                       spec.expectedArea));
  if (problems > 10) err += fmt::format("... {} problems in all\n", problems);
  return err;
}

}  // namespace geovm::mesh
