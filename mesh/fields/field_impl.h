// Internal interface of the size field module: the compiled field node (one per defined
// field), the option reader the node constructors use, and the constructors of the
// geometric fields (field_geometry.cpp) called by the compiler (field.cpp).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nanoflann.hpp>

#include "mesh/fields/field.h"

namespace geovm::mesh {

// A compiled field. value() and metric() are const and allocate nothing.
class FieldNode {
 public:
  virtual ~FieldNode() = default;
  virtual double value(double x, double y, double z, const FieldEntity& e) const = 0;
  virtual bool isotropic() const { return true; }
  // m = {m11, m22, m33, m12, m13, m23}; the default is the isotropic I / value^2.
  virtual void metric(double x, double y, double z, const FieldEntity& e, double m[6]) const;
};

// The value of an input field (nullptr: a missing or self-referencing input, which
// imposes nothing, as in Gmsh).
inline double eval(const FieldNode* f, double x, double y, double z, const FieldEntity& e) {
  return f ? f->value(x, y, z, e) : kNoSize;
}

// Reads a definition's options with their defaults, and resolves references to other
// fields (compiling them first).
struct FieldReader {
  int tag;
  const FieldDefinition& def;
  const FieldContext& ctx;
  // Compiles field `t` (or warns and returns nullptr when it does not exist).
  std::function<const FieldNode*(int t)> resolve;

  double number(const char* name) const;
  int integer(const char* name) const;
  bool flag(const char* name) const { return number(name) != 0; }
  std::vector<double> numbers(const char* name) const;
  std::vector<int> tags(const char* name) const;
  std::string text(const char* name) const;
  // The field an option names (InField...): nullptr for itself or an unknown tag.
  const FieldNode* field(const char* name) const;
};

// A static point set with nearest-point queries. Queries are const and allocate nothing.
class PointTree {
 public:
  explicit PointTree(std::vector<double> xyz) : cloud_{std::move(xyz)} {
    if (!cloud_.xyz.empty())
      tree_ = std::make_unique<Tree>(3, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  }
  PointTree(const PointTree&) = delete;
  PointTree& operator=(const PointTree&) = delete;
  size_t size() const { return cloud_.xyz.size() / 3; }
  // The nearest point's index and squared distance; false when the set is empty.
  bool nearest(double x, double y, double z, size_t& index, double& d2) const {
    if (!tree_) return false;
    const double q[3] = {x, y, z};
    uint32_t i = 0;
    tree_->knnSearch(q, 1, &i, &d2);
    index = i;
    return true;
  }

 private:
  struct Cloud {
    std::vector<double> xyz;
    size_t kdtree_get_point_count() const { return xyz.size() / 3; }
    double kdtree_get_pt(size_t i, size_t d) const { return xyz[3 * i + d]; }
    template <class B>
    bool kdtree_get_bbox(B&) const {
      return false;
    }
  };
  using Tree =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3>;
  Cloud cloud_;
  std::unique_ptr<Tree> tree_;
};

// Geometric fields (field_geometry.cpp).
std::unique_ptr<FieldNode> makeDistance(const FieldReader& r);
std::unique_ptr<FieldNode> makeAttractorAnisoCurve(const FieldReader& r);
std::unique_ptr<FieldNode> makeRestrict(const FieldReader& r);
std::unique_ptr<FieldNode> makeConstant(const FieldReader& r);
std::unique_ptr<FieldNode> makeExtend(const FieldReader& r);
// BoundaryLayer (boundary_layer_field.cpp).
std::unique_ptr<FieldNode> makeBoundaryLayer(const FieldReader& r);

// Metric helpers (field.cpp): the largest size of a metric (1/sqrt of its smallest
// eigenvalue) and the smallest (1/sqrt of its largest) (intersectMetrics: field.h).
double metricMaxSize(const double m[6]);
double metricMinSize(const double m[6]);

}  // namespace geovm::mesh
