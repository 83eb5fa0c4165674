// Element quality measures: gamma, SICN and the quadrangle angle quality (see quality.h).
#include "mesh/quality.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "common/parallel_for.h"

namespace geovm::mesh {
namespace {

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

V3 at(const double* xyz, int i) { return V3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]); }

// 2 r / R of a triangle: 16 A^2 / (perimeter * a b c).
double gammaTri(const V3& a, const V3& b, const V3& c) {
  const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
  const double area = 0.5 * (b - a).cross(c - a).norm();
  const double den = (la + lb + lc) * la * lb * lc;
  return den > 0 ? 16 * area * area / den : 0.0;
}

double dot3(const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; }

void cross3(const double* x, const double* y, double* r) {
  r[0] = x[1] * y[2] - x[2] * y[1], r[1] = x[2] * y[0] - x[0] * y[2],
  r[2] = x[0] * y[1] - x[1] * y[0];
}

struct CornerQuality {
  double gamma, sicn;
};

// Both measures of the corner at p0 of the tetrahedron p0 p1 p2 p3, from its edges
// a = p1 - p0, b = p2 - p0, c = p3 - p0 and e = p2 - p1, f = p3 - p1 (inlined everywhere:
// a caller that wants one measure pays for that one only).
//   gamma = 3 r / R: r = 3 V / S (S the sum of the face areas) and R = |o| / (2 |det|)
//     with o the circumcentre's offset times 2 det, so that 3 r / R = 3 det^2 / (S |o|);
//   sicn = 3 / (|J| |J^-1|) (Frobenius norms) of J = (a b c): J^-1's rows are the
//     columns' cross products over det, so it is 3 det / (|J| |adj J|).
[[gnu::always_inline]] inline CornerQuality cornerQuality(const double* a, const double* b,
                                                          const double* c, const double* e,
                                                          const double* f) {
  double ab[3], bc[3], ca[3], ef[3];
  cross3(a, b, ab), cross3(b, c, bc), cross3(c, a, ca), cross3(e, f, ef);
  const double det = dot3(a, bc);
  const double fab = dot3(ab, ab), fbc = dot3(bc, bc), fca = dot3(ca, ca);
  const double faces =
      0.5 * (std::sqrt(fab) + std::sqrt(fbc) + std::sqrt(fca) + std::sqrt(dot3(ef, ef)));
  const double la = dot3(a, a), lb = dot3(b, b), lc = dot3(c, c);
  double o[3];
  for (int k = 0; k < 3; ++k) o[k] = la * bc[k] + lb * ca[k] + lc * ab[k];
  const double on = std::sqrt(dot3(o, o));
  const double n2 = la + lb + lc, adj2 = fab + fbc + fca;
  return {det != 0 && on > 0 && faces > 0 ? 3 * det * det / (faces * on) : 0.0,
          det != 0 && n2 != 0 && adj2 != 0 ? 3 * det / std::sqrt(n2 * adj2) : 0.0};
}

}  // namespace

// Plain doubles: the 3D optimiser calls it millions of times.
double tetGamma(const double* p0, const double* p1, const double* p2, const double* p3) {
  const double a[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
  const double b[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
  const double c[3] = {p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2]};
  const double e[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
  const double f[3] = {p3[0] - p1[0], p3[1] - p1[1], p3[2] - p1[2]};
  return cornerQuality(a, b, c, e, f).gamma;
}

namespace {

// The three neighbours of each corner, ordered so the ideal element's corner frame is
// right-handed (MSH node order).
constexpr int kHexCorners[8][4] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                   {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};
constexpr int kPrismCorners[6][4] = {{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5},
                                     {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}};
constexpr int kPyramidCorners[4][4] = {{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}};
constexpr int kTetCorner[1][4] = {{0, 1, 2, 3}};

// The corners of a family and its ideal corner W (the corner's edges as columns): SICN
// maps each corner through W^-1; gamma is relative to the ideal corner tetrahedron's.
struct CornerSet {
  const int (*corners)[4];
  int count;
  double Winv[9];  // row-major
  double idealGamma;
};

CornerSet cornerSet(Family f) {
  M3 W = M3::Identity();
  CornerSet cs{kHexCorners, 8, {}, 1.0};
  switch (f) {
    case Family::Hexahedron: break;
    case Family::Prism:
      W << 1, 0.5, 0, 0, std::sqrt(3.0) / 2, 0, 0, 0, 1;
      cs.corners = kPrismCorners, cs.count = 6;
      break;
    case Family::Tetrahedron:
      W << 1, 0.5, 0.5, 0, std::sqrt(3.0) / 2, std::sqrt(3.0) / 6, 0, 0, std::sqrt(2.0 / 3.0);
      cs.corners = kTetCorner, cs.count = 1;
      break;
    default:  // pyramid
      W << 1, 0, 0.5, 0, 1, 0.5, 0, 0, 1 / std::sqrt(2.0);
      cs.corners = kPyramidCorners, cs.count = 4;
  }
  const M3 inv = W.inverse();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) cs.Winv[3 * r + c] = inv(r, c);
  const double z[3] = {0, 0, 0}, c0[3] = {W(0, 0), W(1, 0), W(2, 0)},
               c1[3] = {W(0, 1), W(1, 1), W(2, 1)}, c2[3] = {W(0, 2), W(1, 2), W(2, 2)};
  cs.idealGamma = tetGamma(z, c0, c1, c2);
  return cs;
}

// Gamma and SICN of a hexahedron (W = I), both at once: cornerQuality's arithmetic, the
// same operations in the same order, on the eight corners laid out as arrays so that each
// step is one loop over the corners the compiler runs side by side (with
// -fno-math-errno on this file, the square roots too).
void hexQuality(const double* xyz, double idealGamma, double* gamma, double* sicn) {
  double v[5][3][8];  // a, b, c, e, f of cornerQuality: [vector][coordinate][corner]
  for (int i = 0; i < 8; ++i) {
    const int* c = kHexCorners[i];
    const double *p0 = xyz + 3 * c[0], *p1 = xyz + 3 * c[1], *p2 = xyz + 3 * c[2],
                 *p3 = xyz + 3 * c[3];
    for (int d = 0; d < 3; ++d) {
      v[0][d][i] = p1[d] - p0[d], v[1][d][i] = p2[d] - p0[d], v[2][d][i] = p3[d] - p0[d];
      v[3][d][i] = p2[d] - p1[d], v[4][d][i] = p3[d] - p1[d];
    }
  }
  // cross3(x, y) into r, corner by corner.
  auto cross = [](const double(&x)[3][8], const double(&y)[3][8], double(&r)[3][8]) {
    for (int i = 0; i < 8; ++i) {
      r[0][i] = x[1][i] * y[2][i] - x[2][i] * y[1][i];
      r[1][i] = x[2][i] * y[0][i] - x[0][i] * y[2][i];
      r[2][i] = x[0][i] * y[1][i] - x[1][i] * y[0][i];
    }
  };
  auto dot = [](const double(&x)[3][8], const double(&y)[3][8], int i) {
    return x[0][i] * y[0][i] + x[1][i] * y[1][i] + x[2][i] * y[2][i];
  };
  const auto &a = v[0], &b = v[1], &c = v[2], &e = v[3], &f = v[4];
  double ab[3][8], bc[3][8], ca[3][8], ef[3][8];
  cross(a, b, ab), cross(b, c, bc), cross(c, a, ca), cross(e, f, ef);
  double g[8], q[8];
  for (int i = 0; i < 8; ++i) {
    const double det = dot(a, bc, i);
    const double fab = dot(ab, ab, i), fbc = dot(bc, bc, i), fca = dot(ca, ca, i);
    const double faces =
        0.5 * (std::sqrt(fab) + std::sqrt(fbc) + std::sqrt(fca) + std::sqrt(dot(ef, ef, i)));
    const double la = dot(a, a, i), lb = dot(b, b, i), lc = dot(c, c, i);
    double o[3];
    for (int k = 0; k < 3; ++k) o[k] = la * bc[k][i] + lb * ca[k][i] + lc * ab[k][i];
    const double on = std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
    const double n2 = la + lb + lc, adj2 = fab + fbc + fca;
    // Both quotients taken unconditionally (a 0 or NaN one is then replaced by 0).
    const double gi = 3 * det * det / (faces * on), qi = 3 * det / std::sqrt(n2 * adj2);
    g[i] = (det != 0 && on > 0 && faces > 0 ? gi : 0.0) / idealGamma;
    q[i] = det != 0 && n2 != 0 && adj2 != 0 ? qi : 0.0;
  }
  double gm = 1.0, qm = 1.0;
  for (int i = 0; i < 8; ++i) gm = std::min(gm, g[i]), qm = std::min(qm, q[i]);
  *gamma = std::min(gm, 1.0), *sicn = qm;
}

// Gamma (minimum corner-tetrahedron gamma relative to the ideal element's, at most 1)
// and SICN (minimum over the corners) of a prism, pyramid or tetrahedron, either or both.
void solidQuality(const CornerSet& cs, const double* xyz, double* gamma, double* sicn) {
  double g = 1.0, q = 1.0;
  for (int i = 0; i < cs.count; ++i) {
    const int* c = cs.corners[i];
    const double *p0 = xyz + 3 * c[0], *p1 = xyz + 3 * c[1];
    double e[5][3];  // a, b, c, e, f of cornerQuality
    for (int d = 0; d < 3; ++d) {
      for (int j = 0; j < 3; ++j) e[j][d] = xyz[3 * c[j + 1] + d] - p0[d];
      e[3][d] = xyz[3 * c[2] + d] - p1[d], e[4][d] = xyz[3 * c[3] + d] - p1[d];
    }
    if (gamma) g = std::min(g, cornerQuality(e[0], e[1], e[2], e[3], e[4]).gamma / cs.idealGamma);
    if (!sicn) continue;
    double m[3][3];  // the columns of E W^-1
    for (int col = 0; col < 3; ++col)
      for (int d = 0; d < 3; ++d)
        m[col][d] =
            e[0][d] * cs.Winv[col] + e[1][d] * cs.Winv[3 + col] + e[2][d] * cs.Winv[6 + col];
    q = std::min(q, cornerQuality(m[0], m[1], m[2], e[3], e[4]).sicn);
  }
  if (gamma) *gamma = std::min(g, 1.0);
  if (sicn) *sicn = q;
}

double solidGamma(Family f, const double* xyz) {
  const CornerSet cs = cornerSet(f);
  double g, q;
  f == Family::Hexahedron ? hexQuality(xyz, cs.idealGamma, &g, &q)
                          : solidQuality(cs, xyz, &g, nullptr);
  return g;
}

double solidSICN(Family f, const double* xyz) {
  const CornerSet cs = cornerSet(f);
  double g, q;
  f == Family::Hexahedron ? hexQuality(xyz, cs.idealGamma, &g, &q)
                          : solidQuality(cs, xyz, nullptr, &q);
  return q;
}

V3 quadNormal(const double* xyz, const double* normal) {
  if (normal) return V3(normal[0], normal[1], normal[2]).normalized();
  return (at(xyz, 2) - at(xyz, 0)).cross(at(xyz, 3) - at(xyz, 1)).normalized();
}

}  // namespace

double elementGamma(Family family, const double* xyz) {
  switch (family) {
    case Family::Point:
    case Family::Line: return 1.0;
    case Family::Triangle: return gammaTri(at(xyz, 0), at(xyz, 1), at(xyz, 2));
    case Family::Quadrangle: {
      const double ideal = 2 * (std::sqrt(2.0) - 1);  // the right isosceles triangle
      double q = 1.0;
      for (int i = 0; i < 4; ++i)
        q = std::min(q, gammaTri(at(xyz, (i + 3) % 4), at(xyz, i), at(xyz, (i + 1) % 4)) / ideal);
      return std::min(q, 1.0);
    }
    case Family::Tetrahedron: return tetGamma(xyz, xyz + 3, xyz + 6, xyz + 9);
    default: return solidGamma(family, xyz);
  }
}

double elementSICN(Family family, const double* xyz, const double* normal) {
  switch (family) {
    case Family::Point:
    case Family::Line: return 1.0;
    case Family::Triangle: {
      const V3 a = at(xyz, 0), b = at(xyz, 1), c = at(xyz, 2);
      const V3 cr = (b - a).cross(c - a);
      const double area2 =
          normal ? cr.dot(V3(normal[0], normal[1], normal[2]).normalized()) : cr.norm();
      const double l2 = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
      return l2 > 0 ? 2 * std::sqrt(3.0) * area2 / l2 : 0.0;
    }
    case Family::Quadrangle: {
      const V3 n = quadNormal(xyz, normal);
      double q = 1.0;
      for (int i = 0; i < 4; ++i) {
        const V3 o = at(xyz, i);
        const V3 e1 = at(xyz, (i + 1) % 4) - o, e2 = at(xyz, (i + 3) % 4) - o;
        const double l2 = e1.squaredNorm() + e2.squaredNorm();
        q = std::min(q, l2 > 0 ? 2 * e1.cross(e2).dot(n) / l2 : 0.0);
      }
      return q;
    }
    default: return solidSICN(family, xyz);  // tetrahedra: one corner
  }
}

double elementQuality(QualityMeasure m, Family family, const double* xyz) {
  return m == QualityMeasure::Gamma ? elementGamma(family, xyz) : elementSICN(family, xyz);
}

double quadEta(const double* xyz, const double* normal) {
  const V3 n = quadNormal(xyz, normal);
  double worst = 0;
  for (int i = 0; i < 4; ++i) {
    const V3 o = at(xyz, i);
    const V3 e1 = at(xyz, (i + 1) % 4) - o, e2 = at(xyz, (i + 3) % 4) - o;
    const double angle = std::atan2(e1.cross(e2).dot(n), e1.dot(e2));
    if (!(angle > 0)) return 0.0;
    worst = std::max(worst, std::abs(angle - M_PI / 2));
  }
  return std::max(0.0, 1 - worst / (M_PI / 2));
}

void QualitySummary::add(double q) {
  min = count ? std::min(min, q) : q;
  sum += q;
  ++count;
}

QualityReport meshQuality(const Mesh& mesh, int dim, int threads) {
  QualityReport r;
  const NodeIndex nodes(mesh);
  std::vector<double> g, q;  // by element, when shared among threads
  for (const MeshEntity& e : mesh.entities()) {
    if (e.dim != dim) continue;
    for (const ElementBlock& b : e.blocks) {
      const ElementType& t = elementType(b.type);
      const int n = t.numNodes;
      r.counts[t.family] += b.size();
      const bool solid = t.family == Family::Hexahedron || t.family == Family::Prism ||
                         t.family == Family::Pyramid;
      const CornerSet cs = cornerSet(solid ? t.family : Family::Hexahedron);
      // Element i's gamma and SICN; xyz has room for its corners.
      auto quality = [&](size_t i, double* xyz, double& gi, double& qi) {
        for (int k = 0; k < t.numCorners; ++k) {
          const double* p = nodes.xyz(b.nodes[i * size_t(n) + size_t(k)]);
          std::copy(p, p + 3, xyz + 3 * k);
        }
        if (t.family == Family::Hexahedron) {
          hexQuality(xyz, cs.idealGamma, &gi, &qi);
        } else if (solid) {
          solidQuality(cs, xyz, &gi, &qi);
        } else {
          gi = elementGamma(t.family, xyz), qi = elementSICN(t.family, xyz);
        }
      };
      constexpr size_t kGrain = 20000;  // elements worth a thread
      if (threads <= 1 || b.size() < kGrain) {
        std::vector<double> xyz(3 * size_t(t.numCorners));
        for (size_t i = 0; i < b.size(); ++i) {
          double gi, qi;
          quality(i, xyz.data(), gi, qi);
          r.gamma.add(gi), r.sicn.add(qi);
        }
        continue;
      }
      g.resize(b.size()), q.resize(b.size());
      parallelFor(threads, b.size(), kGrain, [&](size_t lo, size_t hi) {
        std::vector<double> xyz(3 * size_t(t.numCorners));
        for (size_t i = lo; i < hi; ++i) quality(i, xyz.data(), g[i], q[i]);
      });
      for (size_t i = 0; i < b.size(); ++i) r.gamma.add(g[i]), r.sicn.add(q[i]);  // in order
    }
  }
  return r;
}

}  // namespace geovm::mesh
