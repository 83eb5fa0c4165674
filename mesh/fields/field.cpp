// The compiler of size field definitions into field nodes, the analytic field types
// (Box, Ball, Cylinder, Frustum, Threshold, MathEval, Min, Max, finite-difference
// operators, ...) and FieldSet's evaluation entry points (see field.h). The formulas are
// Gmsh's (src/mesh/Field.cpp), reimplemented.
#include "mesh/fields/field.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "common/checked_int.h"
#include "common/source_loc.h"
#include "mesh/fields/field_expr.h"
#include "mesh/fields/field_impl.h"

namespace geovm::mesh {

void FieldNode::metric(double x, double y, double z, const FieldEntity& e, double m[6]) const {
  const double h = value(x, y, z, e);
  m[0] = m[1] = m[2] = 1.0 / (h * h);
  m[3] = m[4] = m[5] = 0.0;
}

namespace {

Eigen::Matrix3d toMatrix(const double m[6]) {
  Eigen::Matrix3d a;
  a << m[0], m[3], m[4], m[3], m[1], m[5], m[4], m[5], m[2];
  return a;
}

void fromMatrix(const Eigen::Matrix3d& a, double m[6]) {
  m[0] = a(0, 0), m[1] = a(1, 1), m[2] = a(2, 2), m[3] = a(0, 1), m[4] = a(0, 2), m[5] = a(1, 2);
}

}  // namespace

double metricMinSize(const double m[6]) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(toMatrix(m), Eigen::EigenvaluesOnly);
  const double l = es.eigenvalues()(2);  // increasing order
  return l > 0 ? 1.0 / std::sqrt(l) : kNoSize;
}

double metricMaxSize(const double m[6]) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(toMatrix(m), Eigen::EigenvaluesOnly);
  const double l = es.eigenvalues()(0);
  return l > 0 ? 1.0 / std::sqrt(l) : kNoSize;
}

// The intersection of two metrics by simultaneous reduction: in the basis where a is the
// identity and b is diagonal, keep the larger of the two on each axis.
void intersectMetrics(const double a[6], const double b[6], double out[6]) {
  const Eigen::Matrix3d A = toMatrix(a), B = toMatrix(b);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> es(B, A);
  if (es.info() != Eigen::Success) {
    std::copy(a, a + 6, out);
    return;
  }
  const Eigen::Matrix3d V = es.eigenvectors();  // V^T A V = I, V^T B V = diag(l)
  const Eigen::Vector3d l = es.eigenvalues().cwiseMax(1.0);
  const Eigen::Matrix3d W = V.inverse();
  fromMatrix(W.transpose() * l.asDiagonal() * W, out);
}

// --- The option reader.

namespace {

const FieldOptionSpec* canonicalSpec(const FieldDefinition& d, const char* name) {
  for (const FieldOptionSpec& o : d.type->options)
    if (std::string_view(o.name) == name) return &o;
  return nullptr;
}

}  // namespace

double FieldReader::number(const char* name) const {
  const FieldOptionSpec* o = canonicalSpec(def, name);
  if (o && o->modelDelta && !def.options.count(name)) return ctx.modelSize / 1e4;
  return std::get<double>(def.get(name, tag));
}

int FieldReader::integer(const char* name) const { return checkedInt(number(name), name); }

std::vector<double> FieldReader::numbers(const char* name) const {
  return std::get<std::vector<double>>(def.get(name, tag));
}

std::vector<int> FieldReader::tags(const char* name) const {
  std::vector<int> out;
  for (double v : numbers(name)) out.push_back(checkedInt(v, name));
  return out;
}

std::string FieldReader::text(const char* name) const {
  return std::get<std::string>(def.get(name, tag));
}

const FieldNode* FieldReader::field(const char* name) const {
  int t = integer(name);
  return t == tag ? nullptr : resolve(t);
}

namespace {

// --- Shapes: a value inside, another outside, with an optional transition layer.

// VIn inside, VOut outside, linear in between over a layer of `Thickness` (Box, Ball).
class LayeredShapeNode : public FieldNode {
 protected:
  explicit LayeredShapeNode(const FieldReader& r)
      : vin_(r.number("VIn")), vout_(r.number("VOut")), thick_(r.number("Thickness")) {}
  // The value at distance d > 0 outside the shape.
  double outside(double d) const {
    return thick_ > 0 && d <= thick_ ? vin_ + d / thick_ * (vout_ - vin_) : vout_;
  }
  double vin_, vout_, thick_;
};

class BoxNode : public LayeredShapeNode {
 public:
  explicit BoxNode(const FieldReader& r)
      : LayeredShapeNode(r),
        lo_{r.number("XMin"), r.number("YMin"), r.number("ZMin")},
        hi_{r.number("XMax"), r.number("YMax"), r.number("ZMax")} {}
  double value(double x, double y, double z, const FieldEntity&) const override {
    const double p[3] = {x, y, z};
    bool inside = true;
    for (int i = 0; i < 3; ++i) inside = inside && p[i] >= lo_[i] && p[i] <= hi_[i];
    if (inside) return vin_;
    if (!(thick_ > 0)) return vout_;
    // Distance to the box: each coordinate clamped into its range (a degenerate range,
    // as in a 2D box, clamps to its single value).
    double d2 = 0;
    for (int i = 0; i < 3; ++i) {
      const double lo = std::min(lo_[i], hi_[i]), hi = std::max(lo_[i], hi_[i]);
      const double c = std::clamp(p[i], lo, hi) - p[i];
      d2 += c * c;
    }
    return outside(std::sqrt(d2));
  }

 private:
  double lo_[3], hi_[3];
};

class BallNode : public LayeredShapeNode {
 public:
  explicit BallNode(const FieldReader& r)
      : LayeredShapeNode(r),
        c_{r.number("XCenter"), r.number("YCenter"), r.number("ZCenter")},
        r_(r.number("Radius")) {}
  double value(double x, double y, double z, const FieldEntity&) const override {
    const double d = std::sqrt((x - c_[0]) * (x - c_[0]) + (y - c_[1]) * (y - c_[1]) +
                               (z - c_[2]) * (z - c_[2]));
    return d < r_ ? vin_ : outside(d - r_);
  }

 private:
  double c_[3], r_;
};

class CylinderNode : public FieldNode {
 public:
  explicit CylinderNode(const FieldReader& r)
      : vin_(r.number("VIn")),
        vout_(r.number("VOut")),
        c_{r.number("XCenter"), r.number("YCenter"), r.number("ZCenter")},
        a_{r.number("XAxis"), r.number("YAxis"), r.number("ZAxis")},
        r_(r.number("Radius")) {}
  double value(double x, double y, double z, const FieldEntity&) const override {
    double d[3] = {x - c_[0], y - c_[1], z - c_[2]};
    const double t = (a_[0] * d[0] + a_[1] * d[1] + a_[2] * d[2]) /
                     (a_[0] * a_[0] + a_[1] * a_[1] + a_[2] * a_[2]);
    for (int i = 0; i < 3; ++i) d[i] -= t * a_[i];
    const bool inside = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < r_ * r_ && std::fabs(t) < 1;
    return inside ? vin_ : vout_;
  }

 private:
  double vin_, vout_, c_[3], a_[3], r_;
};

class FrustumNode : public FieldNode {
 public:
  explicit FrustumNode(const FieldReader& r)
      : p1_{r.number("X1"), r.number("Y1"), r.number("Z1")},
        p2_{r.number("X2"), r.number("Y2"), r.number("Z2")},
        r1i_(r.number("InnerR1")),
        r1o_(r.number("OuterR1")),
        r2i_(r.number("InnerR2")),
        r2o_(r.number("OuterR2")),
        v1i_(r.number("InnerV1")),
        v1o_(r.number("OuterV1")),
        v2i_(r.number("InnerV2")),
        v2o_(r.number("OuterV2")) {}
  double value(double x, double y, double z, const FieldEntity&) const override {
    const double d[3] = {x - p1_[0], y - p1_[1], z - p1_[2]};
    const double a[3] = {p2_[0] - p1_[0], p2_[1] - p1_[1], p2_[2] - p1_[2]};
    const double l12 = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double l = (d[0] * a[0] + d[1] * a[1] + d[2] * a[2]) / l12;
    const double r = std::sqrt(std::max(0.0, d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - l * l));
    const double u = l / l12;  // 0 at P1, 1 at P2
    const double ri = (1 - u) * r1i_ + u * r2i_, ro = (1 - u) * r1o_ + u * r2o_;
    const double v = (r - ri) / (ro - ri);  // 0 on the inner radius, 1 on the outer
    if (u >= 0 && u <= 1 && v >= 0 && v <= 1)
      return (1 - v) * ((1 - u) * v1i_ + u * v2i_) + v * ((1 - u) * v1o_ + u * v2o_);
    return kNoSize;
  }

 private:
  double p1_[3], p2_[3], r1i_, r1o_, r2i_, r2o_, v1i_, v1o_, v2i_, v2o_;
};

// --- Fields of other fields.

class ThresholdNode : public FieldNode {
 public:
  explicit ThresholdNode(const FieldReader& r)
      : in_(r.field("InField")),
        dmin_(r.number("DistMin")),
        dmax_(r.number("DistMax")),
        lmin_(r.number("SizeMin")),
        lmax_(r.number("SizeMax")),
        sigmoid_(r.flag("Sigmoid")),
        stop_(r.flag("StopAtDistMax")) {}
  double value(double x, double y, double z, const FieldEntity& e) const override {
    if (!in_) return kNoSize;
    const double d = in_->value(x, y, z, e);
    if (stop_ && d >= dmax_) return kNoSize;
    const double r = std::clamp((d - dmin_) / (dmax_ - dmin_), 0.0, 1.0);
    if (sigmoid_) {
      const double s = std::exp(12 * r - 6) / (1 + std::exp(12 * r - 6));
      return lmin_ * (1 - s) + lmax_ * s;
    }
    return lmin_ * (1 - r) + lmax_ * r;
  }

 private:
  const FieldNode* in_;
  double dmin_, dmax_, lmin_, lmax_;
  bool sigmoid_, stop_;
};

// Gradient, Curvature, MaxEigenHessian, Laplacian, Mean: finite differences of InField
// with step Delta.
class DifferenceNode : public FieldNode {
 public:
  enum Kind { Gradient, Curvature, Hessian, Laplacian, Mean };
  DifferenceNode(const FieldReader& r, Kind k)
      : kind_(k),
        in_(r.field("InField")),
        d_(r.number("Delta")),
        component_(k == Gradient ? r.integer("Kind") : 0) {
    if (k == Gradient && (component_ < 0 || component_ > 3))
      throw ScriptError(
          fmt::format("Field {} (Gradient): Kind is {}; it must be 0 (x), 1 (y), 2 (z) or 3 (norm)",
                      r.tag, component_));
  }
  double value(double x, double y, double z, const FieldEntity& e) const override {
    if (!in_) return kNoSize;
    auto f = [&](double a, double b, double c) { return in_->value(a, b, c, e); };
    const double d = d_, h = d_ / 2;
    switch (kind_) {
      case Gradient: {
        const double g[3] = {(f(x + h, y, z) - f(x - h, y, z)) / d,
                             (f(x, y + h, z) - f(x, y - h, z)) / d,
                             (f(x, y, z + h) - f(x, y, z - h)) / d};
        return component_ < 3 ? g[component_] : std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      }
      case Curvature: {
        double g[6][3];
        unitGradient(x + h, y, z, e, g[0]);
        unitGradient(x - h, y, z, e, g[1]);
        unitGradient(x, y + h, z, e, g[2]);
        unitGradient(x, y - h, z, e, g[3]);
        unitGradient(x, y, z + h, e, g[4]);
        unitGradient(x, y, z - h, e, g[5]);
        return (g[0][0] - g[1][0] + g[2][1] - g[3][1] + g[4][2] - g[5][2]) / d;
      }
      case Hessian: {
        const double c = f(x, y, z);
        Eigen::Matrix3d H;
        H(0, 0) = f(x + d, y, z) + f(x - d, y, z) - 2 * c;
        H(1, 1) = f(x, y + d, z) + f(x, y - d, z) - 2 * c;
        H(2, 2) = f(x, y, z + d) + f(x, y, z - d) - 2 * c;
        H(0, 1) = H(1, 0) =
            f(x + h, y + h, z) + f(x - h, y - h, z) - f(x - h, y + h, z) - f(x + h, y - h, z);
        H(0, 2) = H(2, 0) =
            f(x + h, y, z + h) + f(x - h, y, z - h) - f(x - h, y, z + h) - f(x + h, y, z - h);
        H(1, 2) = H(2, 1) =
            f(x, y + h, z + h) + f(x, y - h, z - h) - f(x, y - h, z + h) - f(x, y + h, z - h);
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(H, Eigen::EigenvaluesOnly);
        return es.eigenvalues()(2) / (d * d);
      }
      case Laplacian:
        return (f(x + d, y, z) + f(x - d, y, z) + f(x, y + d, z) + f(x, y - d, z) + f(x, y, z + d) +
                f(x, y, z - d) - 6 * f(x, y, z)) /
               (d * d);
      case Mean:
        return (f(x + d, y, z) + f(x - d, y, z) + f(x, y + d, z) + f(x, y - d, z) + f(x, y, z + d) +
                f(x, y, z - d) + f(x, y, z)) /
               7;
    }
    return kNoSize;
  }

 private:
  // The gradient of InField at (x, y, z) by centred differences, normalised (zero
  // where the field is flat).
  void unitGradient(double x, double y, double z, const FieldEntity& e, double g[3]) const {
    const double h = d_ / 2;
    g[0] = in_->value(x + h, y, z, e) - in_->value(x - h, y, z, e);
    g[1] = in_->value(x, y + h, z, e) - in_->value(x, y - h, z, e);
    g[2] = in_->value(x, y, z + h, e) - in_->value(x, y, z - h, e);
    const double n = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (n > 0)
      for (int i = 0; i < 3; ++i) g[i] /= n;
  }

  Kind kind_;
  const FieldNode* in_;
  double d_;
  int component_;
};

// One compiled expression with the fields its F<n> read.
struct CompiledExpr {
  FieldExpression expr;
  std::vector<const FieldNode*> inputs;  // per expr.fields()

  void compile(const FieldReader& r, const char* option) {
    const std::string src = r.text(option);
    std::string error;
    if (!expr.compile(src, error))
      throw ScriptError(fmt::format("Field {} ({}): invalid expression {} = \"{}\": {}", r.tag,
                                    r.def.type->name, option, src, error));
    for (int t : expr.fields()) {
      if (t == r.tag)
        throw ScriptError(fmt::format("Field {} ({}): {} reads the field itself (F{})", r.tag,
                                      r.def.type->name, option, t));
      inputs.push_back(r.resolve(t));
    }
  }
  double eval(double x, double y, double z, const FieldEntity& e) const {
    double f[FieldExpression::kMaxFields];
    for (size_t i = 0; i < inputs.size(); ++i) f[i] = mesh::eval(inputs[i], x, y, z, e);
    return expr.eval(x, y, z, f);
  }
};

class MathEvalNode : public FieldNode {
 public:
  explicit MathEvalNode(const FieldReader& r) { f_.compile(r, "F"); }
  double value(double x, double y, double z, const FieldEntity& e) const override {
    return f_.eval(x, y, z, e);
  }

 private:
  CompiledExpr f_;
};

class MathEvalAnisoNode : public FieldNode {
 public:
  explicit MathEvalAnisoNode(const FieldReader& r) {
    const char* names[6] = {"M11", "M22", "M33", "M12", "M13", "M23"};
    for (int i = 0; i < 6; ++i) m_[i].compile(r, names[i]);
  }
  bool isotropic() const override { return false; }
  // As Gmsh: the isotropic value of this field is M11.
  double value(double x, double y, double z, const FieldEntity& e) const override {
    return m_[0].eval(x, y, z, e);
  }
  void metric(double x, double y, double z, const FieldEntity& e, double m[6]) const override {
    for (int i = 0; i < 6; ++i) m[i] = m_[i].eval(x, y, z, e);
  }

 private:
  CompiledExpr m_[6];
};

class ParamNode : public FieldNode {
 public:
  explicit ParamNode(const FieldReader& r) : in_(r.field("InField")) {
    fx_.compile(r, "FX");
    fy_.compile(r, "FY");
    fz_.compile(r, "FZ");
  }
  double value(double x, double y, double z, const FieldEntity& e) const override {
    return mesh::eval(in_, fx_.eval(x, y, z, e), fy_.eval(x, y, z, e), fz_.eval(x, y, z, e), e);
  }

 private:
  const FieldNode* in_;
  CompiledExpr fx_, fy_, fz_;
};

// The fields of a FieldsList, without the field itself and unknown tags.
std::vector<const FieldNode*> fieldList(const FieldReader& r) {
  std::vector<const FieldNode*> out;
  for (int t : r.tags("FieldsList"))
    if (t != r.tag)
      if (const FieldNode* f = r.resolve(t)) out.push_back(f);
  return out;
}

// Min and Max (of the isotropic values; for anisotropic inputs the smallest, resp.
// largest, size of their metric).
class MinMaxNode : public FieldNode {
 public:
  MinMaxNode(const FieldReader& r, bool max) : max_(max), in_(fieldList(r)) {}
  double value(double x, double y, double z, const FieldEntity& e) const override {
    double v = max_ ? -kNoSize : kNoSize;
    for (const FieldNode* f : in_) {
      double s;
      if (f->isotropic()) {
        s = f->value(x, y, z, e);
      } else {
        double m[6];
        f->metric(x, y, z, e, m);
        s = max_ ? metricMaxSize(m) : metricMinSize(m);
      }
      v = max_ ? std::max(v, s) : std::min(v, s);
    }
    return v;
  }

 private:
  bool max_;
  std::vector<const FieldNode*> in_;
};

// MinAniso and IntersectAniso: the intersection of the inputs' metrics (isotropic inputs
// as I / h^2); the isotropic value is the smallest size of the intersection.
class IntersectNode : public FieldNode {
 public:
  IntersectNode(const FieldReader& r, bool fromFirst) : fromFirst_(fromFirst), in_(fieldList(r)) {}
  bool isotropic() const override { return false; }
  double value(double x, double y, double z, const FieldEntity& e) const override {
    double m[6];
    metric(x, y, z, e, m);
    return std::min(kNoSize, metricMinSize(m));
  }
  void metric(double x, double y, double z, const FieldEntity& e, double m[6]) const override {
    const double none = 1.0 / (kNoSize * kNoSize);
    double acc[6] = {none, none, none, 0, 0, 0};
    for (size_t i = 0; i < in_.size(); ++i) {
      double fm[6];
      in_[i]->metric(x, y, z, e, fm);
      if (i == 0 && fromFirst_)
        std::copy(fm, fm + 6, acc);
      else
        intersectMetrics(acc, fm, acc);
    }
    std::copy(acc, acc + 6, m);
  }

 private:
  bool fromFirst_;
  std::vector<const FieldNode*> in_;
};

class LonLatNode : public FieldNode {
 public:
  explicit LonLatNode(const FieldReader& r)
      : in_(r.field("InField")),
        stereo_(r.integer("FromStereo") == 1),
        radius_(r.number("RadiusStereo")) {}
  double value(double x, double y, double z, const FieldEntity& e) const override {
    if (stereo_) {
      const double r2 = radius_ * radius_, q = 4 * r2 + x * x + y * y;
      const double xs = 4 * r2 * x / q, ys = 4 * r2 * y / q,
                   zs = radius_ * (4 * r2 - x * x - y * y) / q;
      x = xs, y = ys, z = zs;
    }
    return mesh::eval(in_, std::atan2(y, x), std::asin(z / radius_), 0, e);
  }

 private:
  const FieldNode* in_;
  bool stereo_;
  double radius_;
};

// Octree: Gmsh caches its input on an octree to evaluate it faster; evaluation here is
// already cheap, so the input field is evaluated exactly.
class PassNode : public FieldNode {
 public:
  explicit PassNode(const FieldReader& r) : in_(r.field("InField")) {}
  double value(double x, double y, double z, const FieldEntity& e) const override {
    return mesh::eval(in_, x, y, z, e);
  }

 private:
  const FieldNode* in_;
};

// Structured: trilinear interpolation of values on a grid read from a file.
class StructuredNode : public FieldNode {
 public:
  explicit StructuredNode(const FieldReader& r)
      : outsideSet_(r.flag("SetOutsideValue")), outside_(r.number("OutsideValue")) {
    const std::string path = r.text("FileName");
    const bool text = r.flag("TextFormat");
    std::ifstream in(path, text ? std::ios::in : std::ios::binary);
    if (!in) throw ScriptError(fmt::format("Field {} (Structured): cannot open '{}'", r.tag, path));
    if (text) {
      in >> o_[0] >> o_[1] >> o_[2] >> d_[0] >> d_[1] >> d_[2] >> n_[0] >> n_[1] >> n_[2];
    } else {
      in.read(reinterpret_cast<char*>(o_), sizeof o_);
      in.read(reinterpret_cast<char*>(d_), sizeof d_);
      in.read(reinterpret_cast<char*>(n_), sizeof n_);
    }
    const long long count = (long long)n_[0] * n_[1] * n_[2];
    if (!in || n_[0] <= 0 || n_[1] <= 0 || n_[2] <= 0)
      throw ScriptError(
          fmt::format("Field {} (Structured): '{}' has no valid grid header", r.tag, path));
    v_.resize(size_t(count));
    if (text)
      for (double& x : v_) in >> x;
    else
      in.read(reinterpret_cast<char*>(v_.data()), std::streamsize(count * sizeof(double)));
    if (!in)
      throw ScriptError(fmt::format("Field {} (Structured): '{}' holds fewer than {} values", r.tag,
                                    path, count));
    for (int i = 0; i < 3; ++i) {
      if (n_[i] == 1 && d_[i] == 0) d_[i] = 1;
      if (d_[i] == 0)
        throw ScriptError(
            fmt::format("Field {} (Structured): the grid steps must not be zero", r.tag));
    }
  }
  double value(double x, double y, double z, const FieldEntity&) const override {
    const double p[3] = {x, y, z};
    int id[2][3];
    double t[3];
    for (int i = 0; i < 3; ++i) {
      id[0][i] = int(std::floor((p[i] - o_[i]) / d_[i]));
      id[1][i] = id[0][i] + 1;
      if (outsideSet_ && n_[i] > 1 && (id[0][i] < 0 || id[1][i] >= n_[i])) return outside_;
      id[0][i] = std::clamp(id[0][i], 0, n_[i] - 1);
      id[1][i] = std::clamp(id[1][i], 0, n_[i] - 1);
      t[i] = std::clamp((p[i] - (o_[i] + id[0][i] * d_[i])) / d_[i], 0.0, 1.0);
    }
    double v = 0;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        for (int k = 0; k < 2; ++k)
          v += v_[size_t(id[i][0]) * n_[1] * n_[2] + size_t(id[j][1]) * n_[2] + id[k][2]] *
               (i ? t[0] : 1 - t[0]) * (j ? t[1] : 1 - t[1]) * (k ? t[2] : 1 - t[2]);
    return v;
  }

 private:
  bool outsideSet_;
  double outside_;
  double o_[3] = {0, 0, 0}, d_[3] = {0, 0, 0};
  int n_[3] = {0, 0, 0};
  std::vector<double> v_;
};

// PostView: the value of a view, interpolated in its element containing the point;
// where none contains it, or the value is not positive (CropNegativeValues), it
// imposes nothing. A view with tensors makes it anisotropic, as in Gmsh: its metric is
// the tensor interpolated at the point (zero, hence no constraint, outside the view)
// and its scalar value that of the view's scalar elements (none: no size).
class PostViewNode : public FieldNode {
 public:
  explicit PostViewNode(const FieldReader& r) : crop_(r.flag("CropNegativeValues")) {
    std::string error = "no post-processing views";
    if (r.ctx.views) sampler_ = r.ctx.views(r.integer("ViewIndex"), r.integer("ViewTag"), error);
    if (!sampler_) throw ScriptError(fmt::format("Field {}: {}", r.tag, error));
    if (!sampler_->hasScalars() && !sampler_->hasTensors())
      throw ScriptError(
          fmt::format("Field {}: the view has no first-order scalar elements", r.tag));
  }
  double value(double x, double y, double z, const FieldEntity&) const override {
    double v = 0;
    if (!sampler_->value(x, y, z, v)) v = 0;
    return v <= 0 && crop_ ? kNoSize : v;
  }
  bool isotropic() const override { return !sampler_->hasTensors(); }
  void metric(double x, double y, double z, const FieldEntity& e, double m[6]) const override {
    if (isotropic()) return FieldNode::metric(x, y, z, e, m);
    double t[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    sampler_->tensor(x, y, z, t);
    // Gmsh fills a symmetric matrix row by row: the lower triangle's entries stay.
    m[0] = t[0], m[1] = t[4], m[2] = t[8], m[3] = t[3], m[4] = t[6], m[5] = t[7];
  }

 private:
  bool crop_;
  std::shared_ptr<const ViewSampler> sampler_;
};

std::unique_ptr<FieldNode> makeNode(const FieldReader& r) {
  const FieldTypeSpec& t = *r.def.type;
  if (t.unsupported) throw ScriptError(fmt::format("Field {}: {}", r.tag, t.unsupported));
  const std::string_view n = t.name;
  using D = DifferenceNode;
  if (n == "Box") return std::make_unique<BoxNode>(r);
  if (n == "Ball") return std::make_unique<BallNode>(r);
  if (n == "Cylinder") return std::make_unique<CylinderNode>(r);
  if (n == "Frustum") return std::make_unique<FrustumNode>(r);
  if (n == "Threshold") return std::make_unique<ThresholdNode>(r);
  if (n == "Gradient") return std::make_unique<D>(r, D::Gradient);
  if (n == "Curvature") return std::make_unique<D>(r, D::Curvature);
  if (n == "MaxEigenHessian") return std::make_unique<D>(r, D::Hessian);
  if (n == "Laplacian") return std::make_unique<D>(r, D::Laplacian);
  if (n == "Mean") return std::make_unique<D>(r, D::Mean);
  if (n == "MathEval") return std::make_unique<MathEvalNode>(r);
  if (n == "MathEvalAniso") return std::make_unique<MathEvalAnisoNode>(r);
  if (n == "Param") return std::make_unique<ParamNode>(r);
  if (n == "Min") return std::make_unique<MinMaxNode>(r, false);
  if (n == "Max") return std::make_unique<MinMaxNode>(r, true);
  if (n == "MinAniso") return std::make_unique<IntersectNode>(r, false);
  if (n == "IntersectAniso") return std::make_unique<IntersectNode>(r, true);
  if (n == "LonLat") return std::make_unique<LonLatNode>(r);
  if (n == "Octree") return std::make_unique<PassNode>(r);
  if (n == "Structured") return std::make_unique<StructuredNode>(r);
  if (n == "Distance" || n == "Attractor") return makeDistance(r);
  if (n == "AttractorAnisoCurve") return makeAttractorAnisoCurve(r);
  if (n == "Restrict") return makeRestrict(r);
  if (n == "Constant") return makeConstant(r);
  if (n == "Extend") return makeExtend(r);
  if (n == "BoundaryLayer") return makeBoundaryLayer(r);
  if (n == "PostView") return std::make_unique<PostViewNode>(r);
  throw ScriptError(fmt::format("Field {}: {} fields are not implemented yet", r.tag, t.name));
}

}  // namespace

FieldSet::FieldSet() = default;
FieldSet::~FieldSet() = default;
FieldSet::FieldSet(FieldSet&&) noexcept = default;
FieldSet& FieldSet::operator=(FieldSet&&) noexcept = default;

FieldSet FieldSet::compile(const FieldDefinitions& defs, const FieldContext& ctx,
                           const std::vector<int>* roots) {
  FieldSet set;
  std::set<int> inProgress;
  std::function<const FieldNode*(int)> resolve = [&](int t) -> const FieldNode* {
    if (auto it = set.byTag_.find(t); it != set.byTag_.end()) return it->second;
    auto d = defs.find(t);
    if (d == defs.end()) {
      ctx.warn(fmt::format("Unknown Field {}", t));
      set.byTag_[t] = nullptr;
      return nullptr;
    }
    if (!inProgress.insert(t).second)
      throw ScriptError(fmt::format("Field {} depends on itself (through the fields it reads)", t));
    FieldReader r{t, d->second, ctx, resolve};
    set.nodes_.push_back(makeNode(r));
    inProgress.erase(t);
    return set.byTag_[t] = set.nodes_.back().get();
  };
  if (roots) {
    for (int t : *roots) resolve(t);
  } else {
    for (const auto& [t, d] : defs) resolve(t);
  }
  return set;
}

bool FieldSet::has(int tag) const {
  auto it = byTag_.find(tag);
  return it != byTag_.end() && it->second;
}

double FieldSet::value(int tag, double x, double y, double z, const FieldEntity& e) const {
  auto it = byTag_.find(tag);
  return it == byTag_.end() ? kNoSize : eval(it->second, x, y, z, e);
}

bool FieldSet::isotropic(int tag) const {
  auto it = byTag_.find(tag);
  return it == byTag_.end() || !it->second || it->second->isotropic();
}

void FieldSet::metric(int tag, double x, double y, double z, double m[6],
                      const FieldEntity& e) const {
  auto it = byTag_.find(tag);
  if (it == byTag_.end() || !it->second) {
    const double none = 1.0 / (kNoSize * kNoSize);
    m[0] = m[1] = m[2] = none;
    m[3] = m[4] = m[5] = 0;
    return;
  }
  it->second->metric(x, y, z, e, m);
}

}  // namespace geovm::mesh
