// Shared helpers of the structured meshing tests: meshes a model to 1D, 2D and 3D with
// default settings and gives node coordinates, element blocks, areas and volumes.
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "geometry/model.h"
#include "mesh/curve_mesher.h"
#include "mesh/surface_mesher.h"
#include "mesh/volume_mesher.h"

namespace structured_test {
using namespace geovm;
using V3 = std::array<double, 3>;

struct Meshed {
  mesh::Mesh mesh;
  std::map<mesh::Tag, V3> xyz;
  const mesh::ElementBlock* block(int dim, int tag, int type) const {
    const mesh::MeshEntity* e = mesh.find(dim, tag);
    if (!e) return nullptr;
    for (const auto& b : e->blocks)
      if (b.type == type) return &b;
    return nullptr;
  }
  size_t count(int dim, int tag, int type) const {
    const mesh::ElementBlock* b = block(dim, tag, type);
    return b ? b->size() : 0;
  }
  V3 at(mesh::Tag t) const { return xyz.at(t); }
};

inline Meshed meshModel(const geo::Model& model, int dim,
                        const mesh::SurfaceMeshSettings& ss = {}) {
  Log log;
  log.setVerbosity(0);
  Meshed r;
  mesh::syncEntities(model, model.tables(), r.mesh);
  mesh::meshCurves(model, model.attributes(), r.mesh, mesh::CurveMeshSettings(), log);
  if (dim >= 2) mesh::meshSurfaces(model, model.attributes(), r.mesh, ss, log);
  if (dim >= 3)
    mesh::meshVolumes(model, model.attributes(), r.mesh, mesh::VolumeMeshSettings{}, log);
  for (const auto& e : r.mesh.entities())
    for (size_t i = 0; i < e.nodeTags.size(); ++i) {
      EXPECT_TRUE(
          r.xyz.emplace(e.nodeTags[i], V3{e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]}).second)
          << "node " << e.nodeTags[i] << " defined twice";
    }
  return r;
}

inline V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3 cross(V3 a, V3 b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Vector area (normal times area) of a triangle or a planar quadrangle.
inline V3 vectorArea(const Meshed& m, const mesh::Tag* v, int n) {
  V3 s{0, 0, 0};
  for (int i = 1; i + 1 < n; ++i) {
    V3 c = cross(sub(m.at(v[i]), m.at(v[0])), sub(m.at(v[i + 1]), m.at(v[0])));
    for (int k = 0; k < 3; ++k) s[k] += 0.5 * c[k];
  }
  return s;
}

// Sum over a block's elements of their area, each checked to have a normal along `n`.
inline double areaAlong(const Meshed& m, const mesh::ElementBlock& b, V3 n) {
  const int k = b.type == 2 ? 3 : 4;
  double total = 0;
  for (size_t i = 0; i < b.size(); ++i) {
    V3 a = vectorArea(m, &b.nodes[k * i], k);
    double len = std::sqrt(dot(a, a));
    EXPECT_GT(dot(a, n), 0.999 * len)
        << "element " << b.tags[i] << " is not oriented along the normal";
    total += len;
  }
  return total;
}

// A polygon (points 1..n, lines i from point i to i+1, loop 1, plane surface 1).
inline void polygon(geo::Model& m, const std::vector<geo::Vec3>& pts) {
  const int n = int(pts.size());
  for (int i = 0; i < n; ++i) m.addPoint(i + 1, pts[i], 0.1);
  std::vector<int> loop;
  for (int i = 0; i < n; ++i)
    m.addCurve(i + 1, geo::CurveType::Line, {i + 1, (i + 1) % n + 1}), loop.push_back(i + 1);
  m.addCurveLoop(1, loop);
  m.addPlaneSurface(1, {1});
}

// A w x h rectangle in z = 0.
inline void rectangle(geo::Model& m, double w, double h) {
  polygon(m, {{0, 0, 0}, {w, 0, 0}, {w, h, 0}, {0, h, 0}});
}

}  // namespace structured_test
