// Surface curvature for the curve mesh sizes (see surface_curvature.h).
#include "mesh/surface_curvature.h"

#include "geometry/surface_curvature_query.h"

#include <cmath>
#include <map>
#include <memory>
#include <vector>

namespace geovm::mesh {

double maxSurfaceCurvature(const geo::SurfaceShape& s, double u, double v, double hu, double hv) {
  if (const auto* exact = dynamic_cast<const geo::SurfaceCurvatureQuery*>(&s))
    return exact->maxCurvature(u, v);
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
  // Second fundamental form from the normal's derivatives.
  return geo::maxPrincipalCurvature(xu.dot(xu), xu.dot(xv), xv.dot(xv), -xu.dot(nu),
                                    -0.5 * (xu.dot(nv) + xv.dot(nu)), -xv.dot(nv));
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
