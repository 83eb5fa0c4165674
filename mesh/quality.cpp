// Element quality measures: gamma, SICN and the quadrangle angle quality (see quality.h).
#include "mesh/quality.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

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

// 3 r / R of a tetrahedron: r = 3 V / S (S the sum of the face areas) and
// R = |o| / (2 |det|) with o the circumcentre's offset times 2 det, so that
// 3 r / R = 3 det^2 / (S |o|). Plain doubles: the 3D optimiser calls it millions of times.
}  // namespace

double tetGamma(const double* p0, const double* p1, const double* p2, const double* p3) {
  const double a[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
  const double b[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
  const double c[3] = {p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2]};
  const double e[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
  const double f[3] = {p3[0] - p1[0], p3[1] - p1[1], p3[2] - p1[2]};
  auto cross = [](const double* x, const double* y, double* r) {
    r[0] = x[1] * y[2] - x[2] * y[1], r[1] = x[2] * y[0] - x[0] * y[2],
    r[2] = x[0] * y[1] - x[1] * y[0];
  };
  auto dot = [](const double* x, const double* y) {
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  };
  double ab[3], bc[3], ca[3], ef[3];
  cross(a, b, ab), cross(b, c, bc), cross(c, a, ca), cross(e, f, ef);
  const double det = dot(a, bc);
  if (det == 0) return 0.0;
  const double faces = 0.5 * (std::sqrt(dot(ab, ab)) + std::sqrt(dot(bc, bc)) +
                              std::sqrt(dot(ca, ca)) + std::sqrt(dot(ef, ef)));
  const double la = dot(a, a), lb = dot(b, b), lc = dot(c, c);
  double o[3];
  for (int k = 0; k < 3; ++k) o[k] = la * bc[k] + lb * ca[k] + lc * ab[k];
  const double on = std::sqrt(dot(o, o));
  return on > 0 && faces > 0 ? 3 * det * det / (faces * on) : 0.0;
}

namespace {

double gammaTet(const V3& p0, const V3& p1, const V3& p2, const V3& p3) {
  return tetGamma(p0.data(), p1.data(), p2.data(), p3.data());
}

// Signed inverse condition number 3 / (|J| |J^-1|) of the map J = E W^-1 from the ideal
// corner W to the corner E (both with the corner's three edges as columns).
double cornerSICN(const M3& E, const M3& Winv) {
  const M3 J = E * Winv;
  const double det = J.determinant();
  const double n = J.norm();
  if (det == 0 || n == 0) return 0.0;
  const double ninv = J.inverse().norm();
  return (det > 0 ? 3.0 : -3.0) / (n * ninv);
}

// The three neighbours of each corner, ordered so the ideal element's corner frame is
// right-handed (MSH node order).
constexpr int kHexCorners[8][4] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                   {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};
constexpr int kPrismCorners[6][4] = {{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5},
                                     {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}};
constexpr int kPyramidCorners[4][4] = {{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}};

struct CornerSet {
  const int (*corners)[4];
  int count;
  M3 W;  // the ideal corner's edges as columns
};

CornerSet cornerSet(Family f) {
  M3 W;
  switch (f) {
    case Family::Hexahedron: return {kHexCorners, 8, M3::Identity()};
    case Family::Prism:
      W << 1, 0.5, 0, 0, std::sqrt(3.0) / 2, 0, 0, 0, 1;
      return {kPrismCorners, 6, W};
    default:  // pyramid
      W << 1, 0, 0.5, 0, 1, 0.5, 0, 0, 1 / std::sqrt(2.0);
      return {kPyramidCorners, 4, W};
  }
}

M3 cornerEdges(const double* xyz, const int* c) {
  M3 E;
  const V3 o = at(xyz, c[0]);
  for (int k = 0; k < 3; ++k) E.col(k) = at(xyz, c[k + 1]) - o;
  return E;
}

// Gamma of a hexahedron, prism or pyramid: minimum corner-tetrahedron gamma, relative
// to the ideal element's.
double solidGamma(Family f, const double* xyz) {
  const CornerSet cs = cornerSet(f);
  const V3 z = V3::Zero();
  const double ideal = gammaTet(z, cs.W.col(0), cs.W.col(1), cs.W.col(2));
  double q = 1.0;
  for (int i = 0; i < cs.count; ++i) {
    const int* c = cs.corners[i];
    q = std::min(q, gammaTet(at(xyz, c[0]), at(xyz, c[1]), at(xyz, c[2]), at(xyz, c[3])) / ideal);
  }
  return std::min(q, 1.0);
}

double solidSICN(Family f, const double* xyz) {
  const CornerSet cs = cornerSet(f);
  const M3 Winv = cs.W.inverse();
  double q = 1.0;
  for (int i = 0; i < cs.count; ++i)
    q = std::min(q, cornerSICN(cornerEdges(xyz, cs.corners[i]), Winv));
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
    case Family::Tetrahedron: {
      M3 W;
      W << 1, 0.5, 0.5, 0, std::sqrt(3.0) / 2, std::sqrt(3.0) / 6, 0, 0, std::sqrt(2.0 / 3.0);
      const int c[4] = {0, 1, 2, 3};
      return cornerSICN(cornerEdges(xyz, c), W.inverse());
    }
    default: return solidSICN(family, xyz);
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

QualityReport meshQuality(const Mesh& mesh, int dim) {
  QualityReport r;
  const NodeIndex nodes(mesh);
  std::vector<double> xyz;
  for (const MeshEntity& e : mesh.entities()) {
    if (e.dim != dim) continue;
    for (const ElementBlock& b : e.blocks) {
      const ElementType& t = elementType(b.type);
      const int n = t.numNodes;
      r.counts[t.family] += b.size();
      xyz.resize(3 * size_t(t.numCorners));
      for (size_t i = 0; i < b.size(); ++i) {
        for (int k = 0; k < t.numCorners; ++k) {
          const double* p = nodes.xyz(b.nodes[i * size_t(n) + size_t(k)]);
          std::copy(p, p + 3, xyz.begin() + 3 * k);
        }
        r.gamma.add(elementGamma(t.family, xyz.data()));
        r.sicn.add(elementSICN(t.family, xyz.data()));
      }
    }
  }
  return r;
}

}  // namespace geovm::mesh
