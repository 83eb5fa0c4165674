// Test support for 2D meshes in 3D: an invariant checker of one surface's triangles and
// quadrangles (the
// mesh conforms to the 1D mesh of the surface's boundary, every other edge is shared by
// exactly two triangles with opposite orientations, embedded curves' edges are interior
// edges, no triangle is degenerate or turned against the reference normal) and its
// statistics (area, triangle count, worst shape quality), plus runners that mesh a script
// with the geovm binary and read the result back.
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "mesh/io/mesh_io.h"
#include "mesh/mesh_data.h"
#include "support/process.h"

namespace geovm::test {

using Vec = std::array<double, 3>;
inline Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

struct SurfaceStats {
  size_t triangles = 0;
  size_t quads = 0;
  double area = 0;
  double minQuality = 1;  // 4 sqrt(3) A / sum of squared edge lengths
  std::string problems;   // empty when every invariant holds
};

// Node coordinates of the whole mesh by tag.
inline std::map<mesh::Tag, Vec> nodeCoordinates(const mesh::Mesh& m) {
  std::map<mesh::Tag, Vec> xyz;
  for (const auto& e : m.entities())
    for (size_t i = 0; i < e.nodeTags.size(); ++i)
      xyz[e.nodeTags[i]] = {e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]};
  return xyz;
}

// Undirected edges of the line elements of curve c.
inline std::set<std::pair<mesh::Tag, mesh::Tag>> curveEdges(const mesh::Mesh& m, int c) {
  std::set<std::pair<mesh::Tag, mesh::Tag>> out;
  const mesh::MeshEntity* e = m.find(1, c);
  if (!e) return out;
  for (const auto& b : e->blocks)
    for (size_t i = 0; i < b.size(); ++i) {
      mesh::Tag p = b.nodes[2 * i], q = b.nodes[2 * i + 1];
      out.insert({std::min(p, q), std::max(p, q)});
    }
  return out;
}

// Checks surface s of mesh m. `normal` (optional) gives the expected orientation at a
// point: every triangle's normal must point the same way. `embeddedCurves` are curves
// whose edges must be interior edges.
inline SurfaceStats checkSurface(const mesh::Mesh& m, int s,
                                 const std::function<Vec(const Vec&)>& normal = nullptr,
                                 const std::vector<int>& embeddedCurves = {}) {
  SurfaceStats r;
  std::ostringstream bad;
  const auto xyz = nodeCoordinates(m);
  const mesh::MeshEntity* e = m.find(2, s);
  if (!e) return {0, 0, 0, 0, "no surface entity"};
  std::map<std::pair<mesh::Tag, mesh::Tag>, int> directed;
  // Triangles, and quadrangles (type 3) checked as their two halves (0, 1, 2), (0, 2, 3).
  for (const auto& b : e->blocks) {
    if (b.type != 2 && b.type != 3) continue;
    const int nn = b.type == 2 ? 3 : 4;
    if (b.type == 3) r.quads += b.size();
    for (size_t t = 0; t < b.size(); ++t) {
      for (int k = 0; k < nn; ++k)
        directed[{b.nodes[nn * t + k], b.nodes[nn * t + (k + 1) % nn]}]++;
      for (int half = 0; half + 2 < nn; ++half) {
        const mesh::Tag n[3] = {b.nodes[nn * t], b.nodes[nn * t + 1 + half],
                                b.nodes[nn * t + 2 + half]};
        const Vec &a = xyz.at(n[0]), &p = xyz.at(n[1]), &c = xyz.at(n[2]);
        const Vec nv = cross(sub(p, a), sub(c, a));
        const double area2 = norm(nv);
        const double l2 =
            dot(sub(p, a), sub(p, a)) + dot(sub(c, a), sub(c, a)) + dot(sub(c, p), sub(c, p));
        const double q = l2 > 0 ? 2 * std::sqrt(3.0) * area2 / l2 : 0;
        r.minQuality = std::min(r.minQuality, q);
        if (!(q > 1e-3)) bad << "element " << b.tags[t] << " is degenerate; ";
        if (normal) {
          const Vec g = {(a[0] + p[0] + c[0]) / 3, (a[1] + p[1] + c[1]) / 3,
                         (a[2] + p[2] + c[2]) / 3};
          if (!(dot(nv, normal(g)) > 0)) bad << "element " << b.tags[t] << " is inverted; ";
        }
        r.area += 0.5 * area2;
      }
      if (nn == 3) ++r.triangles;
    }
  }
  std::set<std::pair<mesh::Tag, mesh::Tag>> boundary, embedded;
  for (int c : e->boundary)
    for (const auto& ed : curveEdges(m, std::abs(c))) boundary.insert(ed);
  for (int c : embeddedCurves)
    for (const auto& ed : curveEdges(m, c)) embedded.insert(ed);
  std::map<std::pair<mesh::Tag, mesh::Tag>, std::pair<int, int>> undirected;  // (forward, backward)
  for (const auto& [d, n] : directed) {
    if (n > 1) bad << "edge " << d.first << "-" << d.second << " used twice the same way; ";
    auto key = std::make_pair(std::min(d.first, d.second), std::max(d.first, d.second));
    (d.first < d.second ? undirected[key].first : undirected[key].second) += n;
  }
  for (const auto& [ed, fb] : undirected) {
    const int uses = fb.first + fb.second;
    const bool onBoundary = boundary.count(ed) > 0;
    if (onBoundary && uses != 1)
      bad << "boundary edge " << ed.first << "-" << ed.second << " used " << uses << " times; ";
    if (!onBoundary && (fb.first != 1 || fb.second != 1))
      bad << "interior edge " << ed.first << "-" << ed.second
          << " not shared by two consistently oriented triangles; ";
  }
  for (const auto& ed : boundary)
    if (!undirected.count(ed))
      bad << "boundary edge " << ed.first << "-" << ed.second << " missing; ";
  for (const auto& ed : embedded) {
    auto it = undirected.find(ed);
    if (it == undirected.end() || it->second.first + it->second.second != 2)
      bad << "embedded edge " << ed.first << "-" << ed.second << " is not an interior edge; ";
  }
  r.problems = bad.str().substr(0, 600);
  return r;
}

// Meshes `script` with the geovm binary (-2 plus `flags`) and reads the mesh back;
// `log` receives the program's output.
inline mesh::Mesh meshScript(const std::string& script, const std::string& flags = "",
                             std::string* log = nullptr) {
  const std::string dir = tempDir();
  { std::ofstream(dir + "/s.geo") << script; }
  RunResult r = run(geovmBin() + " s.geo -2 -save_all " + flags + " -o s.msh", dir);
  if (log) *log = r.out + r.err;
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  mesh::Mesh m;
  if (r.status == 0) mesh::readMsh(m, dir + "/s.msh");
  std::system(("rm -rf '" + dir + "'").c_str());
  return m;
}

}  // namespace geovm::test
