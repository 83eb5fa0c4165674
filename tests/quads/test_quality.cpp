// Quality measures of known elements: ideal elements have gamma = SICN = 1, and the
// values of a few distorted ones are checked against their closed forms.
#include <gtest/gtest.h>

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
