// Exact geometric predicates: the one place where orientation and in-circle/in-sphere tests
// live. Each predicate first evaluates the determinant in floating point and returns it when
// a proven forward error bound (Shewchuk's bounds for the "A" stage) guarantees the sign;
// otherwise it falls back to an exact evaluation with floating-point expansions
// (two-sum / two-product, FMA when the target has it). The sign is always exact; the
// magnitude is only approximate. Inputs must be finite and free of overflow/underflow.
#pragma once
#include <cmath>
#include <cstdint>

namespace geovm::numerics {

namespace pred_detail {
constexpr double kEps = 1.1102230246251565e-16;  // 2^-53: half an ulp of 1
constexpr double kCcwBound = (3.0 + 16.0 * kEps) * kEps;
constexpr double kIccBound = (10.0 + 96.0 * kEps) * kEps;
constexpr double kIccBoundB = (4.0 + 48.0 * kEps) * kEps;  // in-circle, second stage
constexpr double kO3dBound = (7.0 + 56.0 * kEps) * kEps;
constexpr double kIspBound = (16.0 + 224.0 * kEps) * kEps;
double orient2dExact(const double* a, const double* b, const double* c);
double incircleExact(const double* a, const double* b, const double* c, const double* d);
double orient3dExact(const double* a, const double* b, const double* c, const double* d);
double insphereExact(const double* a, const double* b, const double* c, const double* d,
                     const double* e);
}  // namespace pred_detail

// Positive if a, b, c are in counter-clockwise order, negative if clockwise, 0 if collinear.
inline double orient2d(const double* a, const double* b, const double* c) {
  const double l = (a[0] - c[0]) * (b[1] - c[1]);
  const double r = (a[1] - c[1]) * (b[0] - c[0]);
  const double det = l - r;
  const double bound = pred_detail::kCcwBound * (std::fabs(l) + std::fabs(r));
  if (det > bound || -det > bound) return det;
  return pred_detail::orient2dExact(a, b, c);
}

// Positive if d lies inside the circle through a, b, c (taken counter-clockwise), negative
// if outside, 0 if the four points are cocircular.
inline double incircle(const double* a, const double* b, const double* c, const double* d) {
  const double adx = a[0] - d[0], ady = a[1] - d[1];
  const double bdx = b[0] - d[0], bdy = b[1] - d[1];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1];
  const double bc1 = bdx * cdy, bc2 = cdx * bdy;
  const double ca1 = cdx * ady, ca2 = adx * cdy;
  const double ab1 = adx * bdy, ab2 = bdx * ady;
  const double al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy;
  const double cl = cdx * cdx + cdy * cdy;
  const double det = al * (bc1 - bc2) + bl * (ca1 - ca2) + cl * (ab1 - ab2);
  const double perm = (std::fabs(bc1) + std::fabs(bc2)) * al +
                      (std::fabs(ca1) + std::fabs(ca2)) * bl +
                      (std::fabs(ab1) + std::fabs(ab2)) * cl;
  const double bound = pred_detail::kIccBound * perm;
  if (det > bound || -det > bound) return det;
  return pred_detail::incircleExact(a, b, c, d);
}

// Positive if d lies below the plane of a, b, c (a, b, c counter-clockwise seen from above),
// i.e. the sign of det[a-d; b-d; c-d]; 0 if coplanar.
double orient3d(const double* a, const double* b, const double* c, const double* d);

// Positive if e lies inside the sphere through a, b, c, d (with orient3d(a,b,c,d) > 0),
// negative if outside, 0 if cospherical.
double insphere(const double* a, const double* b, const double* c, const double* d,
                const double* e);

// Symbolically perturbed in-circle test: the exact incircle sign, and when it is 0
// (cocircular points) the sign obtained by lifting each point i to x^2+y^2+eps^(k_i) where
// points with larger ids get larger perturbations. Never returns 0 when a, b, c are not
// collinear. ia..id are the points' global ids (distinct).
int incircleSoS(const double* a, const double* b, const double* c, const double* d, int64_t ia,
                int64_t ib, int64_t ic, int64_t id);
// The perturbed sign for four points already known to be exactly cocircular (incircle 0).
int incircleTieBreak(const double* a, const double* b, const double* c, const double* d, int64_t ia,
                     int64_t ib, int64_t ic, int64_t id);

}  // namespace geovm::numerics
