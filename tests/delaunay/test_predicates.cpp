// Exact predicates on near-degenerate input, compared with big-integer evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/numerics/predicates.h"
#include "delaunay/exact_ref.h"

using namespace geovm::numerics;
using geovm::test::exactIncircle;
using geovm::test::exactInsphere;
using geovm::test::exactOrient2d;
using geovm::test::exactOrient3d;

namespace {
int sgn(double v) { return (v > 0) - (v < 0); }
}  // namespace

// Shewchuk's classic: p = (0.5 + i ulp, 0.5 + j ulp) against the line through (12,12) and
// (24,24); naive evaluation gets a large share of these signs wrong.
TEST(Predicates, Orient2dUlpGridNearLine) {
  const double b[2] = {12, 12}, c[2] = {24, 24};
  int zeros = 0, naiveWrong = 0;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) {
      const double a[2] = {0.5 + i * std::ldexp(1.0, -53), 0.5 + j * std::ldexp(1.0, -53)};
      const int ref = exactOrient2d(a, b, c);
      ASSERT_EQ(sgn(orient2d(a, b, c)), ref) << i << " " << j;
      zeros += ref == 0;
      const double naive = (a[0] - c[0]) * (b[1] - c[1]) - (a[1] - c[1]) * (b[0] - c[0]);
      naiveWrong += sgn(naive) != ref;
    }
  }
  EXPECT_EQ(zeros, 64);        // the diagonal i == j is exactly on the line
  EXPECT_GT(naiveWrong, 100);  // the test really exercises the exact stage
}

// Points on y = x / 3 with offsets of 1e-17 and large coordinates.
TEST(Predicates, Orient2dTinyOffsetsAndLargeCoordinates) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (double scale : {1.0, 1e-10, 1e15, 1e30}) {
    for (int k = 0; k < 2000; ++k) {
      const double t0 = u(rng) * scale, t1 = u(rng) * scale, t2 = u(rng) * scale;
      const double a[2] = {t0, t0 / 3}, b[2] = {t1, t1 / 3};
      const double c[2] = {t2, t2 / 3 + (k % 5 - 2) * 1e-17 * scale};
      ASSERT_EQ(sgn(orient2d(a, b, c)), exactOrient2d(a, b, c)) << scale << " " << k;
      ASSERT_EQ(sgn(orient2d(b, c, a)), exactOrient2d(a, b, c));
      ASSERT_EQ(sgn(orient2d(b, a, c)), -exactOrient2d(a, b, c));
    }
  }
}

// Cocircular integer points (on x^2 + y^2 = 25 * 2^2k) are exactly 0; ulp moves decide.
TEST(Predicates, IncircleCocircularAndPerturbed) {
  const double pts[12][2] = {{5, 0},  {4, 3},   {3, 4},   {0, 5},  {-3, 4}, {-4, 3},
                             {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  for (double s : {1.0, 1024.0, std::ldexp(1.0, 40), std::ldexp(1.0, -40)}) {
    for (int i = 0; i < 12; ++i) {
      for (int j = i + 1; j < 12; ++j) {
        for (int k = j + 1; k < 12; ++k) {
          const double a[2] = {pts[i][0] * s, pts[i][1] * s}, b[2] = {pts[j][0] * s, pts[j][1] * s};
          const double c[2] = {pts[k][0] * s, pts[k][1] * s};
          for (int l = 0; l < 12; ++l) {
            double d[2] = {pts[l][0] * s, pts[l][1] * s};
            ASSERT_EQ(incircle(a, b, c, d), 0.0);
            // Moves of about one ulp of the coordinates' magnitude.
            d[0] += std::ldexp(s, -50);
            ASSERT_EQ(sgn(incircle(a, b, c, d)), exactIncircle(a, b, c, d));
            d[1] -= std::ldexp(s, -49);
            ASSERT_EQ(sgn(incircle(a, b, c, d)), exactIncircle(a, b, c, d));
          }
        }
      }
    }
  }
}

TEST(Predicates, IncircleRandomNearCircle) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 2 * M_PI);
  int nonzeroNear = 0;
  for (double scale : {1.0, 1e12, 1e-12}) {
    for (int k = 0; k < 3000; ++k) {
      double p[4][2];
      for (auto& q : p) {
        const double t = u(rng);
        q[0] = 0.3 * scale + scale * std::cos(t);
        q[1] = -0.7 * scale + scale * std::sin(t);
      }
      if (orient2d(p[0], p[1], p[2]) < 0) std::swap(p[0], p[1]);
      const int ref = exactIncircle(p[0], p[1], p[2], p[3]);
      ASSERT_EQ(sgn(incircle(p[0], p[1], p[2], p[3])), ref);
      nonzeroNear += ref != 0;
    }
  }
  EXPECT_GT(nonzeroNear, 8000);
  // Orientation convention: the centre is inside, a far point outside.
  const double a[2] = {0, 0}, b[2] = {1, 0}, c[2] = {0, 1}, in[2] = {0.5, 0.5}, out[2] = {2, 2};
  EXPECT_GT(incircle(a, b, c, in), 0);
  EXPECT_LT(incircle(a, b, c, out), 0);
}

TEST(Predicates, IncircleSoSNeverZero) {
  const double a[2] = {1, 0}, b[2] = {0, 1}, c[2] = {-1, 0}, d[2] = {0, -1};
  const int s = incircleSoS(a, b, c, d, 0, 1, 2, 3);
  EXPECT_NE(s, 0);
  // The same four points, the same ids: the answer does not depend on which three form
  // the triangle (b, c, d with a tested gives the "opposite" configuration consistently).
  EXPECT_EQ(incircleSoS(b, c, a, d, 1, 2, 0, 3), s);
  const double e[2] = {0.1, 0.1};
  EXPECT_EQ(incircleSoS(a, b, c, e, 0, 1, 2, 4), 1);
}

TEST(Predicates, Orient3dNearCoplanar) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  int zeros = 0;
  for (double scale : {1.0, std::ldexp(1.0, 60), std::ldexp(1.0, -60)}) {
    for (int k = 0; k < 3000; ++k) {
      // Points on the plane z = x/2 + y/4 (exact in binary), then tiny moves.
      double p[4][3];
      for (auto& q : p) {
        q[0] = std::ldexp(std::round(u(rng) * 1e6), -20) * scale;
        q[1] = std::ldexp(std::round(u(rng) * 1e6), -20) * scale;
        q[2] = q[0] / 2 + q[1] / 4;
      }
      if (k % 3 == 1) p[3][2] = std::nextafter(p[3][2], 1e300);
      if (k % 3 == 2) p[3][0] = std::nextafter(p[3][0], -1e300);
      const int ref = exactOrient3d(p[0], p[1], p[2], p[3]);
      ASSERT_EQ(sgn(orient3d(p[0], p[1], p[2], p[3])), ref) << k;
      zeros += ref == 0;
    }
  }
  EXPECT_GT(zeros, 2500);
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, below[3] = {0, 0, -1};
  EXPECT_GT(orient3d(a, b, c, below), 0);
}

TEST(Predicates, InsphereCosphericalAndPerturbed) {
  const double pts[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  int checked = 0;
  for (double s : {1.0, std::ldexp(1.0, 30), std::ldexp(1.0, -30)}) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        for (int k = 0; k < 6; ++k)
          for (int l = 0; l < 6; ++l) {
            if (i == j || i == k || i == l || j == k || j == l || k == l) continue;
            double a[3], b[3], c[3], d[3];
            for (int x = 0; x < 3; ++x) {
              a[x] = pts[i][x] * s, b[x] = pts[j][x] * s, c[x] = pts[k][x] * s,
              d[x] = pts[l][x] * s;
            }
            if (orient3d(a, b, c, d) == 0) continue;
            for (int m = 0; m < 6; ++m) {
              double e[3] = {pts[m][0] * s, pts[m][1] * s, pts[m][2] * s};
              ASSERT_EQ(insphere(a, b, c, d, e), 0.0);
              e[m % 3] += ((m & 1) ? 1 : -1) * std::ldexp(s, -51);
              ASSERT_EQ(sgn(insphere(a, b, c, d, e)), exactInsphere(a, b, c, d, e));
              ++checked;
            }
          }
  }
  EXPECT_GT(checked, 1000);
  // Convention: the centre is inside when orient3d > 0.
  double a[3] = {1, 0, 0}, b[3] = {0, 1, 0}, c[3] = {-1, 0, 0}, d[3] = {0, 0, 1};
  if (orient3d(a, b, c, d) < 0) std::swap(a, b);
  const double centre[3] = {0, 0, 0}, far[3] = {5, 5, 5};
  EXPECT_GT(insphere(a, b, c, d, centre), 0);
  EXPECT_LT(insphere(a, b, c, d, far), 0);
  EXPECT_EQ(exactInsphere(a, b, c, d, centre), 1);
}

// The 12 integer points of the circle x^2 + y^2 = 25 shifted by a non-representable offset
// (so the coordinates are rounded and the differences are inexact), the fourth point moved
// by a few ulps: the float filter cannot decide, and the second (rounded-differences) stage
// and the full exact stage must give the reference sign.
TEST(Predicates, IncircleInexactDifferencesNearCircle) {
  const int ip[12][2] = {{5, 0},  {4, 3},   {3, 4},   {0, 5},  {-3, 4}, {-4, 3},
                         {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  double pts[12][2];
  for (int i = 0; i < 12; ++i) pts[i][0] = ip[i][0] + 0.1, pts[i][1] = ip[i][1] - 0.3;
  int undecidedByFilter = 0, checked = 0;
  for (int i = 0; i < 12; ++i)
    for (int j = i + 1; j < 12; ++j)
      for (int k = j + 1; k < 12; ++k)
        for (int l = 0; l < 12; ++l)
          for (int move = -3; move <= 3; ++move) {
            double d[2] = {pts[l][0], pts[l][1]};
            for (int m = 0; m < std::abs(move); ++m) d[0] = std::nextafter(d[0], move * 1e300);
            const double* a = pts[i];
            const double* b = pts[j];
            const double* c = pts[k];
            const int ref = exactIncircle(a, b, c, d);
            ASSERT_EQ(sgn(incircle(a, b, c, d)), ref) << i << j << k << l << move;
            if (ref == 0) {
              EXPECT_EQ(incircleTieBreak(a, b, c, d, 0, 1, 2, 3),
                        incircleSoS(a, b, c, d, 0, 1, 2, 3));
            }
            // The float filter's decision (as in predicates.h): undecided cases reach the
            // exact stages.
            const double adx = a[0] - d[0], ady = a[1] - d[1], bdx = b[0] - d[0];
            const double bdy = b[1] - d[1], cdx = c[0] - d[0], cdy = c[1] - d[1];
            const double al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy;
            const double cl = cdx * cdx + cdy * cdy;
            const double det = al * (bdx * cdy - cdx * bdy) + bl * (cdx * ady - adx * cdy) +
                               cl * (adx * bdy - bdx * ady);
            const double perm = (std::fabs(bdx * cdy) + std::fabs(cdx * bdy)) * al +
                                (std::fabs(cdx * ady) + std::fabs(adx * cdy)) * bl +
                                (std::fabs(adx * bdy) + std::fabs(bdx * ady)) * cl;
            undecidedByFilter += std::fabs(det) <= 1.2e-15 * perm;
            ++checked;
          }
  EXPECT_GT(undecidedByFilter, checked / 4);
}
