// An exact curvature query that a geo::SurfaceShape (geometry/kernel.h) may also
// implement: the OpenCASCADE kernel's faces do, from OCCT's second derivatives, in one
// evaluation where mesh/surface_curvature's central differences take five of the first
// derivatives (on B-spline faces' borders, OCCT's uncached path each time). Kept out of
// geometry/kernel.h, which most of the tree includes.
#pragma once
#include <algorithm>
#include <cmath>

namespace geovm::geo {

class SurfaceCurvatureQuery {
 public:
  virtual ~SurfaceCurvatureQuery() = default;
  // The largest principal curvature |k| at (u, v); 0 where the parametrisation
  // degenerates.
  virtual double maxCurvature(double u, double v) const = 0;
};

// |k|max = |H| + sqrt(H^2 - K) from the first (E, F, G) and second (L, M, N) fundamental
// forms; 0 where E G - F^2 vanishes (a degenerate parametrisation) or k is not finite.
// Inline: the OpenCASCADE module (geometry/occ) uses it without linking geometry.
inline double maxPrincipalCurvature(double E, double F, double G, double L, double M, double N) {
  const double det = E * G - F * F;
  if (!(det > 1e-12 * (E + G) * (E + G))) return 0.;
  const double H = (E * N - 2 * F * M + G * L) / (2 * det), K = (L * N - M * M) / det;
  const double k = std::abs(H) + std::sqrt(std::max(H * H - K, 0.));
  return std::isfinite(k) ? k : 0.;
}

}  // namespace geovm::geo
