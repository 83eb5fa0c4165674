// The small value types every geometry kernel and its readers share: coordinates,
// entity references (dimension and signed tag) and axis-aligned bounding boxes.
#pragma once
#include <Eigen/Dense>

namespace geovm::geo {

using Vec3 = Eigen::Vector3d;
using Mat4 = Eigen::Matrix4d;

// An entity reference: dimension 0..3 and a tag, signed where orientation matters.
struct DimTag {
  int dim = 0;
  int tag = 0;
  friend bool operator==(const DimTag&, const DimTag&) = default;
};

struct BoundingBox {
  Vec3 min = Vec3::Constant(1e300), max = Vec3::Constant(-1e300);
  bool empty() const { return min.x() > max.x(); }
  void add(const Vec3& p) { min = min.cwiseMin(p), max = max.cwiseMax(p); }
  void add(const BoundingBox& b) {
    if (!b.empty()) add(b.min), add(b.max);
  }
};

}  // namespace geovm::geo
