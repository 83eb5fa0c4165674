// Surface curvature for the curve mesh sizes (see surface_curvature.h).
#include "mesh/surface_curvature.h"

#include <cmath>
#include <map>
#include <memory>
#include <vector>

namespace geovm::mesh {

double maxSurfaceCurvature(const geo::SurfaceShape& s, double u, double v, double hu, double hv) {
  auto unitNormal = [&](double a, double b, geo::Vec3* ta = nullptr, geo::Vec3* tb = nullptr) {
    geo::Vec3 x, y;
    s.tangents(a, b, x, y);
    if (ta) *ta = x, *tb = y;
    const geo::Vec3 n = x.cross(y);
    const double l = n.norm();
    return l > 0 ? geo::Vec3(n / l) : n;
  };
  geo::Vec3 xu, xv;
  unitNormal(u, v, &xu, &xv);
  const geo::Vec3 nu = (unitNormal(u + hu, v) - unitNormal(u - hu, v)) / (2 * hu);
  const geo::Vec3 nv = (unitNormal(u, v + hv) - unitNormal(u, v - hv)) / (2 * hv);
  // Second fundamental form from the normal's derivatives; |k|max = |H| + sqrt(H^2 - K).
  const double E = xu.dot(xu), F = xu.dot(xv), G = xv.dot(xv), det = E * G - F * F;
  if (!(det > 1e-12 * (E + G) * (E + G))) return 0.;
  const double L = -xu.dot(nu), M = -0.5 * (xu.dot(nv) + xv.dot(nu)), N = -xv.dot(nv);
  const double H = (E * N - 2 * F * M + G * L) / (2 * det), K = (L * N - M * M) / det;
  const double k = std::abs(H) + std::sqrt(std::max(H * H - K, 0.));
  return std::isfinite(k) ? k : 0.;
}

namespace {

// The non-planar surfaces around each curve, their shapes made once.
struct AroundCurves {
  const geo::Kernel& k;
  std::map<int, std::vector<int>> surfacesOf;  // curve -> the surfaces it bounds
  std::map<int, std::unique_ptr<geo::SurfaceShape>> shapes;

  explicit AroundCurves(const geo::Kernel& kernel) : k(kernel) {
    for (int s : k.entityTags(2)) {
      std::unique_ptr<geo::SurfaceShape> g = k.surfaceShape(s);
      if (g->planar()) continue;
      for (const std::vector<int>& wire : k.surfaceWires(s))
        for (int c : wire) {
          std::vector<int>& around = surfacesOf[std::abs(c)];
          if (around.empty() || around.back() != s) around.push_back(s);
        }
      shapes[s] = std::move(g);
    }
  }

  double at(int curve, double t) const {
    auto it = surfacesOf.find(std::abs(curve));
    if (it == surfacesOf.end()) return 0.;
    double k = 0.;
    for (int s : it->second) {
      const geo::SurfaceShape& g = *shapes.at(s);
      const Eigen::Vector2d uv = this->k.curveParamOnSurface(s, std::abs(curve), t, 0);
      const geo::ParamRange ru = g.rangeU(), rv = g.rangeV();
      const double hu = 1e-5 * (ru.max - ru.min), hv = 1e-5 * (rv.max - rv.min);
      if (hu > 0 && hv > 0) k = std::max(k, maxSurfaceCurvature(g, uv.x(), uv.y(), hu, hv));
    }
    return k;
  }
};

}  // namespace

std::function<double(int curve, double t)> boundedSurfacesCurvature(const geo::Kernel& k) {
  auto around = std::make_shared<const AroundCurves>(k);
  return [around](int curve, double t) { return around->at(curve, t); };
}

}  // namespace geovm::mesh
