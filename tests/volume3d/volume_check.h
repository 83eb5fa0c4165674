// Test support for 3D meshes: an invariant checker of a volume's elements (no inverted
// or flat tetrahedron, every triangle of the bounding surfaces' meshes a face of exactly
// one element of the volume, every other face shared by exactly two, the faces of
// embedded surfaces interior) and its statistics (element counts, volume, worst gamma),
// plus a runner that meshes a script with the geovm binary at -3 and reads it back
// (surface2d/mesh_check.h's, whose -2 the -3 overrides).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/element_types.h"
#include "mesh/io/mesh_io.h"
#include "mesh/mesh_data.h"
#include "mesh/quality.h"
#include "support/process.h"
#include "surface2d/mesh_check.h"

namespace geovm::test {

struct VolumeStats {
  size_t tets = 0, pyramids = 0;
  double volume = 0;
  double minGamma = 1;
  std::string problems;  // empty when every invariant holds
};

using Face = std::array<mesh::Tag, 3>;
inline Face sortedFace(mesh::Tag a, mesh::Tag b, mesh::Tag c) {
  Face f{a, b, c};
  std::sort(f.begin(), f.end());
  return f;
}

inline double tetVolume(const double* a, const double* b, const double* c, const double* d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
               v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
               w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) /
         6.0;
}

// Checks volume `tag` of mesh m; `embedded` are surfaces whose triangles must be
// interior faces (shared by two elements).
inline VolumeStats checkVolume(const mesh::Mesh& m, int tag,
                               const std::vector<int>& embedded = {}) {
  VolumeStats r;
  std::ostringstream bad;
  const mesh::NodeIndex nodes(m);
  const mesh::MeshEntity* e = m.find(3, tag);
  if (!e) return {0, 0, 0, 0, "no volume entity"};
  std::map<Face, int> faces;  // triangular faces of the elements -> uses
  std::map<std::array<mesh::Tag, 4>, int> quadFaces;
  for (const auto& b : e->blocks) {
    if (b.type == 4) {
      for (size_t t = 0; t < b.size(); ++t) {
        const mesh::Tag* n = &b.nodes[4 * t];
        double xyz[12];
        for (int k = 0; k < 4; ++k) std::copy(nodes.xyz(n[k]), nodes.xyz(n[k]) + 3, xyz + 3 * k);
        const double vol = tetVolume(xyz, xyz + 3, xyz + 6, xyz + 9);
        if (!(vol > 0)) bad << "tetrahedron " << b.tags[t] << " is inverted or flat; ";
        r.volume += vol;
        r.minGamma = std::min(r.minGamma, mesh::elementGamma(mesh::Family::Tetrahedron, xyz));
        ++r.tets;
        for (int k = 0; k < 4; ++k)
          faces[sortedFace(n[(k + 1) % 4], n[(k + 2) % 4], n[(k + 3) % 4])]++;
      }
    } else if (b.type == 7) {
      for (size_t t = 0; t < b.size(); ++t) {
        const mesh::Tag* n = &b.nodes[5 * t];
        const double* p[5];
        for (int k = 0; k < 5; ++k) p[k] = nodes.xyz(n[k]);
        const double v1 = tetVolume(p[0], p[1], p[2], p[4]), v2 = tetVolume(p[0], p[2], p[3], p[4]);
        if (!(v1 > 0 && v2 > 0)) bad << "pyramid " << b.tags[t] << " is inverted or flat; ";
        r.volume += v1 + v2;
        ++r.pyramids;
        for (int k = 0; k < 4; ++k) faces[sortedFace(n[k], n[(k + 1) % 4], n[4])]++;
        std::array<mesh::Tag, 4> q{n[0], n[1], n[2], n[3]};
        std::sort(q.begin(), q.end());
        quadFaces[q]++;
      }
    } else if (b.size()) {
      bad << "unexpected element type " << b.type << "; ";
    }
  }
  std::map<Face, int> boundary;
  std::map<std::array<mesh::Tag, 4>, int> boundaryQuads;
  for (int s : e->boundary) {
    const mesh::MeshEntity* se = m.find(2, std::abs(s));
    if (!se) continue;
    for (const auto& b : se->blocks) {
      if (b.type == 2)
        for (size_t t = 0; t < b.size(); ++t)
          boundary[sortedFace(b.nodes[3 * t], b.nodes[3 * t + 1], b.nodes[3 * t + 2])]++;
      if (b.type == 3)
        for (size_t t = 0; t < b.size(); ++t) {
          std::array<mesh::Tag, 4> q{b.nodes[4 * t], b.nodes[4 * t + 1], b.nodes[4 * t + 2],
                                     b.nodes[4 * t + 3]};
          std::sort(q.begin(), q.end());
          boundaryQuads[q]++;
        }
    }
  }
  std::map<Face, int> inner;
  for (int s : embedded)
    if (const mesh::MeshEntity* se = m.find(2, s))
      for (const auto& b : se->blocks)
        if (b.type == 2)
          for (size_t t = 0; t < b.size(); ++t)
            inner[sortedFace(b.nodes[3 * t], b.nodes[3 * t + 1], b.nodes[3 * t + 2])]++;
  int reported = 0;
  for (const auto& [f, n] : boundary) {
    auto it = faces.find(f);
    if ((it == faces.end() || it->second != 1) && reported++ < 5)
      bad << "boundary triangle " << f[0] << "-" << f[1] << "-" << f[2] << " is a face of "
          << (it == faces.end() ? 0 : it->second) << " elements; ";
  }
  for (const auto& [q, n] : boundaryQuads)
    if (quadFaces[q] != 1 && reported++ < 5) bad << "boundary quadrangle without its pyramid; ";
  for (const auto& [f, n] : inner) {
    auto it = faces.find(f);
    if ((it == faces.end() || it->second != 2) && reported++ < 5)
      bad << "embedded triangle not interior; ";
  }
  for (const auto& [f, n] : faces) {
    const bool onBoundary = boundary.count(f) > 0;
    if (!onBoundary && n != 2 && reported++ < 5)
      bad << "face " << f[0] << "-" << f[1] << "-" << f[2] << " used " << n << " times; ";
  }
  r.problems = bad.str();
  return r;
}

// Meshes `script` with the geovm binary at -3 (plus `flags`) and reads the mesh back.
inline mesh::Mesh meshScript3D(const std::string& script, const std::string& flags = "",
                               std::string* log = nullptr) {
  return meshScript(script, "-3 " + flags, log);  // the last -N given wins
}

}  // namespace geovm::test
