// Mesh.TransfiniteTri: Gmsh's specific structured grid of 3-sided transfinite surfaces
// whose three sides have the same number of nodes (see transfinite_grid.h). Row i of the
// grid (i = 1..L-1, along the first side) has nodes j = 1..i-1 on the ray from the first
// corner, placed by the 3-sided interpolation with the second side's node at the same
// normalised arc length j/i; j >= i are the third side's nodes. Each row gives triangles
// (v1 v2 v3 and, off the diagonal, v1 v3 v4), or with Recombine quadrangles and one
// triangle per row placed by the arrangement.
#include <cmath>

#include "mesh/structured/transfinite_grid.h"

namespace geovm::mesh {
void interpolateTriangleGrid(Grid& g, const Sides& sd, const std::vector<Eigen::Vector2d>& U,
                             const std::vector<geo::Vec3>& X, const geo::SurfaceShape& geom) {
  const int L = g.L, H = g.H, n = int(sd.nodes.size());
  const int N1 = sd.N[0], N2 = sd.N[1], N3 = sd.N[2];
  const std::vector<double> fu = arcFractions(X, 0, L), fv = arcFractions(X, L, L + H);
  const bool inXyz = !geom.planar();  // filled surfaces, as Gmsh
  for (int i = 1; i < L; ++i) {
    const double u = fu[i];
    for (int j = 1; j < H; ++j) {
      if (j >= i) {  // on the third side
        const size_t b = g.at(i, H), k = g.at(i, j);
        g.tag[k] = g.tag[b], g.uv[k] = g.uv[b], g.xyz[k] = g.xyz[b];
        continue;
      }
      const double v = double(j) / i;
      int k = 1;
      while (k < H && !(v <= fv[k] && v > fv[k - 1])) ++k;
      const double a = (v - fv[k - 1]) / (fv[k] - fv[k - 1]);
      const int i1 = N1 + i, i3 = ((N3 + N2) - i) % n;
      auto tri = [&](const auto& c1, const auto& c2, const auto& c3, const auto& s2,
                     const auto& s3) {
        return u * c2 + (1 - v) * c1 + v * c3 - (u * (1 - v) * s2 + u * v * s3);
      };
      Eigen::Vector2d p;
      if (inXyz) {
        const geo::Vec3 x2 = X[N2 + k - 1] + a * (X[N2 + k] - X[N2 + k - 1]);
        p = geom.project(tri(X[i1], x2, X[i3], X[N2], X[N3]));
      } else {
        const Eigen::Vector2d u2 = U[N2 + k - 1] + a * (U[N2 + k] - U[N2 + k - 1]);
        p = tri(U[i1], u2, U[i3], U[N2], U[N3]);
      }
      const size_t c = g.at(i, j);
      g.uv[c] = p;
      g.xyz[c] = geom.point(p[0], p[1]);
      g.fresh[c] = 1;
    }
  }
}

// Each sweep moves node (i, j < i) to balance the springs to its six neighbours, by one
// Newton step in the surface's (u, v) with derivatives by differences (as Gmsh).
void smoothTriangleGrid(Grid& g, int sweeps, const geo::SurfaceShape& geom) {
  const double eps = 1e-4;
  for (int it = 0; it < sweeps; ++it)
    for (int i = 1; i < g.L; ++i)
      for (int j = 1; j < i; ++j) {
        const size_t c = g.at(i, j);
        const Eigen::Vector2d uv = geom.project(g.xyz[c]);
        const size_t nb[6] = {g.at(i - 1, j - 1), g.at(i - 1, j), g.at(i, j - 1),
                              g.at(i, j + 1),     g.at(i + 1, j), g.at(i + 1, j + 1)};
        auto force = [&](const geo::Vec3& p) {
          geo::Vec3 f = geo::Vec3::Zero();
          for (size_t k : nb) f += g.xyz[k] - p;
          return f;
        };
        const geo::Vec3 f = force(g.xyz[c]);
        const geo::Vec3 up = geom.point(uv[0] + eps, uv[1]), um = geom.point(uv[0] - eps, uv[1]);
        const geo::Vec3 vp = geom.point(uv[0], uv[1] + eps), vm = geom.point(uv[0], uv[1] - eps);
        const geo::Vec3 dfdu = (force(up) - force(um)) / (2 * eps),
                        dfdv = (force(vp) - force(vm)) / (2 * eps);
        const geo::Vec3 tu = ((up - um) / (2 * eps)).normalized(),
                        tv = ((vp - vm) / (2 * eps)).normalized();
        Eigen::Matrix2d m;
        m << dfdu.dot(tu), dfdv.dot(tu), dfdu.dot(tv), dfdv.dot(tv);
        const Eigen::Vector2d step = m.inverse() * Eigen::Vector2d(-f.dot(tu), -f.dot(tv));
        const Eigen::Vector2d q = uv + step;
        g.xyz[c] = geom.point(q[0], q[1]);
        g.uv[c] = q;
      }
}

void makeTriangleGridElements(SurfaceMeshContext& ctx, MeshEntity& e, const Grid& g, bool quads,
                              int arrangement) {
  auto add = [&](int type, std::initializer_list<Tag> nodes) {
    ElementBlock& b = e.block(type);
    b.tags.push_back(ctx.nextElement++);
    b.nodes.insert(b.nodes.end(), nodes);
  };
  constexpr int kTri = 2, kQuad = 3;
  for (int i = 0; i < g.L; ++i)
    for (int j = 0; j <= i; ++j) {
      const Tag v1 = g.tag[g.at(i, j)], v2 = g.tag[g.at(i + 1, j)], v3 = g.tag[g.at(i + 1, j + 1)],
                v4 = g.tag[g.at(i, j + 1)];
      auto v5 = [&] { return g.tag[g.at(i + 1, j + 2)]; };
      if (!quads) {
        if (i > 0 && j < i) add(kTri, {v1, v3, v4});
        add(kTri, {v1, v2, v3});
        continue;
      }
      if (arrangement == 1 || ((arrangement == 2 || arrangement == -2) && i % 2)) {
        if (i > 0 && j < i) add(kQuad, {v1, v2, v3, v4});
        if (i == j) add(kTri, {v1, v2, v3});
      } else if (arrangement == 2 || arrangement == -2) {
        if (j == 0) add(kTri, {v1, v2, v3});
        if (i > 0 && j < i) add(kQuad, {v1, v3, v5(), v4});
      } else {  // Left: the triangle in the middle of the row
        const int ni = 2 * (i / 4) + (i % 4 ? 1 : 0);
        if (i > 0 && j < ni) add(kQuad, {v1, v2, v3, v4});
        if (j == ni) add(kTri, {v1, v2, v3});
        if (i > 0 && j >= ni && j < i) add(kQuad, {v1, v3, v5(), v4});
      }
    }
}

}  // namespace geovm::mesh
