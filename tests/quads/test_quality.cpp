// Quality measures of known elements: ideal elements have gamma = SICN = 1, and the
// values of a few distorted ones are checked against their closed forms.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "mesh/quality.h"

using namespace geovm::mesh;

TEST(Quality, Triangles) {
  const double s3 = std::sqrt(3.0);
  const double equilateral[] = {0, 0, 0, 1, 0, 0, 0.5, s3 / 2, 0};
  EXPECT_NEAR(elementGamma(Family::Triangle, equilateral), 1.0, 1e-14);
  EXPECT_NEAR(elementSICN(Family::Triangle, equilateral), 1.0, 1e-14);
  // Right isosceles: 2 r / R = 2 (sqrt 2 - 1); SICN = 4 sqrt3 A / sum l^2 = sqrt3 / 2.
  const double right[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  EXPECT_NEAR(elementGamma(Family::Triangle, right), 2 * (std::sqrt(2.0) - 1), 1e-14);
  EXPECT_NEAR(elementSICN(Family::Triangle, right), s3 / 2, 1e-14);
  // Seen from below the triangle is inverted.
  const double down[] = {0, 0, -1};
  EXPECT_NEAR(elementSICN(Family::Triangle, right, down), -s3 / 2, 1e-14);
  const double flat[] = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  EXPECT_EQ(elementGamma(Family::Triangle, flat), 0.0);
}

TEST(Quality, Quadrangles) {
  const double square[] = {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0};
  EXPECT_NEAR(elementGamma(Family::Quadrangle, square), 1.0, 1e-14);
  EXPECT_NEAR(elementSICN(Family::Quadrangle, square), 1.0, 1e-14);
  EXPECT_NEAR(quadEta(square), 1.0, 1e-14);
  // A 2 x 1 rectangle: SICN = 2 * 2 / (4 + 1) at every corner, right angles.
  const double rect[] = {0, 0, 0, 2, 0, 0, 2, 1, 0, 0, 1, 0};
  EXPECT_NEAR(elementSICN(Family::Quadrangle, rect), 0.8, 1e-14);
  EXPECT_NEAR(quadEta(rect), 1.0, 1e-14);
  // A rhombus with 60 and 120 degree angles: eta = 1 - 30/90.
  const double s3 = std::sqrt(3.0);
  const double rhombus[] = {0, 0, 0, 1, 0, 0, 1.5, s3 / 2, 0, 0.5, s3 / 2, 0};
  EXPECT_NEAR(quadEta(rhombus), 2.0 / 3.0, 1e-14);
  EXPECT_NEAR(elementSICN(Family::Quadrangle, rhombus), s3 / 2, 1e-14);
  // Non-convex (a dart): eta 0 and a negative corner.
  const double dart[] = {0, 0, 0, 2, 0, 0, 0.5, 0.5, 0, 0, 2, 0};
  EXPECT_EQ(quadEta(dart), 0.0);
  EXPECT_LT(elementSICN(Family::Quadrangle, dart), 0.0);
}

TEST(Quality, Solids) {
  const double s3 = std::sqrt(3.0);
  const double regularTet[] = {0, 0, 0, 1, 0, 0, 0.5, s3 / 2, 0, 0.5, s3 / 6, std::sqrt(2.0 / 3.0)};
  EXPECT_NEAR(elementGamma(Family::Tetrahedron, regularTet), 1.0, 1e-12);
  EXPECT_NEAR(elementSICN(Family::Tetrahedron, regularTet), 1.0, 1e-12);
  // The corner of a cube: 3 r / R with r = 1 / (3 + sqrt 3), R = sqrt3 / 2.
  const double corner[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_NEAR(elementGamma(Family::Tetrahedron, corner), 3 * (1 / (3 + s3)) / (s3 / 2), 1e-12);
  const double inverted[] = {0, 0, 0, 1, 0, 0, 0.5, s3 / 2, 0, 0.5, s3 / 6, -std::sqrt(2.0 / 3.0)};
  EXPECT_NEAR(elementSICN(Family::Tetrahedron, inverted), -1.0, 1e-12);
  const double cube[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  EXPECT_NEAR(elementGamma(Family::Hexahedron, cube), 1.0, 1e-12);
  EXPECT_NEAR(elementSICN(Family::Hexahedron, cube), 1.0, 1e-12);
  // A 2 x 1 x 1 box: J = diag(2, 1, 1), 3 / (|J| |J^-1|) = 3 / (sqrt6 * 1.5).
  const double box[] = {0, 0, 0, 2, 0, 0, 2, 1, 0, 0, 1, 0, 0, 0, 1, 2, 0, 1, 2, 1, 1, 0, 1, 1};
  EXPECT_NEAR(elementSICN(Family::Hexahedron, box), 3 / (std::sqrt(6.0) * 1.5), 1e-12);
  // A sheared hexahedron: its gamma is its worst corner tetrahedron's (the corner at node
  // 2, between nodes 3, 1 and 6, here) over the cube corner's, the same bits as
  // tetGamma (the hexahedra's corners are computed side by side).
  const double sheared[] = {0, 0, 0, 1, 0, 0, 1.6, 1, 0, 0.3, 1, 0,
                            0, 0, 1, 1, 0, 1, 1.6, 1, 1, 0.3, 1, 1.2};
  double worst = 1;
  const int corners[8][4] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                             {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};
  for (const auto& c : corners)
    worst = std::min(worst, tetGamma(sheared + 3 * c[0], sheared + 3 * c[1], sheared + 3 * c[2],
                                     sheared + 3 * c[3]) /
                                tetGamma(corner, corner + 3, corner + 6, corner + 9));
  EXPECT_EQ(elementGamma(Family::Hexahedron, sheared), worst);
  EXPECT_LT(worst, 0.9);
  // Its SICN: the worst corner's 3 / (|E| |E^-1|), E the corner's edges as columns.
  double sicn = 1;
  for (const auto& c : corners) {
    Eigen::Matrix3d E;
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) E(d, k) = sheared[3 * c[k + 1] + d] - sheared[3 * c[0] + d];
    sicn = std::min(sicn, 3 / (E.norm() * E.inverse().norm()));
  }
  EXPECT_NEAR(elementSICN(Family::Hexahedron, sheared), sicn, 1e-14);
  EXPECT_LT(sicn, 0.9);
  const double prism[] = {0, 0, 0, 1, 0, 0, 0.5, s3 / 2, 0, 0, 0, 1, 1, 0, 1, 0.5, s3 / 2, 1};
  EXPECT_NEAR(elementGamma(Family::Prism, prism), 1.0, 1e-12);
  EXPECT_NEAR(elementSICN(Family::Prism, prism), 1.0, 1e-12);
  const double h = 1 / std::sqrt(2.0);
  const double pyramid[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, h};
  EXPECT_NEAR(elementGamma(Family::Pyramid, pyramid), 1.0, 1e-12);
  EXPECT_NEAR(elementSICN(Family::Pyramid, pyramid), 1.0, 1e-12);
  const double flatPyramid[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, 0};
  EXPECT_NEAR(elementSICN(Family::Pyramid, flatPyramid), 0.0, 1e-12);
}
