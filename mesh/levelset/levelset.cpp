// Level-set functions (see levelset.h): the primitives' formulas, as Gmsh defines them
// (negative inside), and their combinations.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/source_loc.h"
#include "mesh/fields/field.h"
#include "mesh/levelset/levelset.h"

namespace geovm::mesh {
namespace {

using Kind = LevelSet::Kind;

void needCount(const std::vector<double>& v, std::initializer_list<size_t> counts, const char* what,
               const char* form) {
  for (size_t n : counts)
    if (v.size() == n) return;
  throw ScriptError(fmt::format("Levelset {} expects {}", what, form));
}

// An orthonormal frame whose first axis is `dir` (normalised).
void frame(const double* dir, double e[3][3]) {
  double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  if (n == 0) throw ScriptError("Levelset: the axis direction is a null vector");
  for (int i = 0; i < 3; ++i) e[0][i] = dir[i] / n;
  // The second axis: the cross product with the coordinate axis least aligned with e0.
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(e[0][i]) < std::abs(e[0][k])) k = i;
  double a[3] = {0, 0, 0};
  a[k] = 1;
  double c[3] = {e[0][1] * a[2] - e[0][2] * a[1], e[0][2] * a[0] - e[0][0] * a[2],
                 e[0][0] * a[1] - e[0][1] * a[0]};
  double cn = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  for (int i = 0; i < 3; ++i) e[1][i] = c[i] / cn;
  e[2][0] = e[0][1] * e[1][2] - e[0][2] * e[1][1];
  e[2][1] = e[0][2] * e[1][0] - e[0][0] * e[1][2];
  e[2][2] = e[0][0] * e[1][1] - e[0][1] * e[1][0];
}

// The quadric sum_i w_i ((x - p).e_i)^2 + c.
void setQuadric(LevelSet& ls, const double* p, const double e[3][3], const double w[3], double c) {
  for (int r = 0; r < 3; ++r)
    for (int s = 0; s < 3; ++s) {
      double a = 0;
      for (int i = 0; i < 3; ++i) a += w[i] * e[i][r] * e[i][s];
      ls.A[r][s] = a;
    }
  // (x-p)^T A (x-p) = x^T A x - 2 (A p).x + p^T A p
  double pAp = 0;
  for (int r = 0; r < 3; ++r) {
    double ap = 0;
    for (int s = 0; s < 3; ++s) ap += ls.A[r][s] * p[s];
    ls.B[r] = -2 * ap;
    pAp += p[r] * ap;
  }
  ls.C = pAp + c;
}

}  // namespace

void LevelSets::add(LevelSet ls) {
  if (sets_.count(ls.tag)) throw ScriptError(fmt::format("Levelset {} already exists", ls.tag));
  if (ls.tag <= 0) throw ScriptError(fmt::format("Levelset tag {} must be positive", ls.tag));
  sets_[ls.tag] = std::move(ls);
}

void LevelSets::addPlane(int tag, const std::vector<double>& v) {
  needCount(v, {4, 6, 9}, "Plane", "{a,b,c,d}, {{point},{normal}} or {{p1},{p2},{p3}}");
  LevelSet ls;
  ls.kind = Kind::Plane;
  ls.tag = tag;
  if (v.size() == 4) {
    ls.params = v;
  } else {
    double n[3];
    if (v.size() == 6) {
      std::copy(v.begin() + 3, v.begin() + 6, n);
    } else {
      double u[3] = {v[3] - v[0], v[4] - v[1], v[5] - v[2]},
             w[3] = {v[6] - v[0], v[7] - v[1], v[8] - v[2]};
      n[0] = u[1] * w[2] - u[2] * w[1];
      n[1] = u[2] * w[0] - u[0] * w[2];
      n[2] = u[0] * w[1] - u[1] * w[0];
    }
    ls.params = {n[0], n[1], n[2], -(n[0] * v[0] + n[1] * v[1] + n[2] * v[2])};
  }
  add(std::move(ls));
}

void LevelSets::addSphere(int tag, const std::vector<double>& v) {
  needCount(v, {4}, "Sphere", "{{centre}, radius}");
  LevelSet ls;
  ls.kind = Kind::Sphere;
  ls.tag = tag;
  ls.params = v;
  add(std::move(ls));
}

void LevelSets::addEllipsoid(int tag, const std::vector<double>& v) {
  needCount(v, {9}, "Ellipsoid", "{{centre}, {axis}, a, b, c}");
  for (int i = 6; i < 9; ++i)
    if (v[i] == 0) throw ScriptError("Levelset Ellipsoid: the half-axes must not be zero");
  LevelSet ls;
  ls.kind = Kind::Quadric;
  ls.tag = tag;
  double e[3][3];
  frame(&v[3], e);
  const double w[3] = {1 / (v[6] * v[6]), 1 / (v[7] * v[7]), 1 / (v[8] * v[8])};
  setQuadric(ls, &v[0], e, w, -1);
  add(std::move(ls));
}

void LevelSets::addCylinder(int tag, const std::vector<double>& v) {
  if (v.size() > 7)
    throw ScriptError("'Levelset Cylinder' with inner radius and height is not implemented yet");
  needCount(v, {7}, "Cylinder", "{{point}, {axis}, radius}");
  LevelSet ls;
  ls.kind = Kind::Quadric;
  ls.tag = tag;
  double e[3][3];
  frame(&v[3], e);
  const double w[3] = {0, 1, 1};
  setQuadric(ls, &v[0], e, w, -v[6] * v[6]);
  add(std::move(ls));
}

void LevelSets::addMathEval(int tag, const std::string& expression) {
  LevelSet ls;
  ls.kind = Kind::MathEval;
  ls.tag = tag;
  ls.expr = std::make_shared<FieldExpression>();
  std::string error;
  if (!ls.expr->compile(expression, error))
    throw ScriptError(fmt::format("Levelset MathEval ({}): {}", tag, error));
  if (!ls.expr->fields().empty())
    throw ScriptError(fmt::format("Levelset MathEval ({}): a level set cannot read fields (F{})",
                                  tag, ls.expr->fields().front()));
  add(std::move(ls));
}

void LevelSets::addPostView(int tag, std::shared_ptr<const ViewSampler> view) {
  LevelSet ls;
  ls.kind = Kind::PostView;
  ls.tag = tag;
  ls.view = std::move(view);
  add(std::move(ls));
}

void LevelSets::addCombination(int tag, LevelSet::Kind kind, const std::vector<int>& children) {
  if (children.empty()) throw ScriptError(fmt::format("Levelset {} combines no level set", tag));
  if (kind == Kind::Reverse && children.size() != 1)
    throw ScriptError("Levelset Reverse takes one level set");
  for (int c : children)
    if (!has(c)) throw ScriptError(fmt::format("Unknown levelset ({})", c));
  LevelSet ls;
  ls.kind = kind;
  ls.tag = tag;
  ls.children = children;
  add(std::move(ls));
}

const LevelSet& LevelSets::get(int tag) const {
  auto it = sets_.find(tag);
  if (it == sets_.end()) throw ScriptError(fmt::format("Unknown levelset ({})", tag));
  return it->second;
}

std::vector<int> LevelSets::primitives(int tag) const {
  const LevelSet& ls = get(tag);
  if (ls.primitive()) return {tag};
  std::vector<int> out;
  for (int c : ls.children) {
    std::vector<int> p = primitives(c);
    out.insert(out.end(), p.begin(), p.end());
  }
  return out;
}

double LevelSets::combineAt(int tag, const double* values, size_t& next) const {
  const LevelSet& ls = get(tag);
  if (ls.primitive()) return values[next++];
  double d = combineAt(ls.children[0], values, next);
  if (ls.kind == Kind::Reverse) return -d;
  for (size_t i = 1; i < ls.children.size(); ++i) {
    double e = combineAt(ls.children[i], values, next);
    if (ls.kind == Kind::Intersection)
      d = std::max(d, e);
    else if (ls.kind == Kind::Union)
      d = std::min(d, e);
    else  // Cut: inside the first and outside the others
      d = std::max(d, -e);
  }
  return d;
}

double LevelSets::combine(int tag, const double* primitiveValues) const {
  size_t next = 0;
  return combineAt(tag, primitiveValues, next);
}

double LevelSets::value(int tag, double x, double y, double z) const {
  const LevelSet& ls = get(tag);
  const std::vector<double>& p = ls.params;
  switch (ls.kind) {
    case Kind::Plane: return p[0] * x + p[1] * y + p[2] * z + p[3];
    case Kind::Sphere: {
      double d =
          std::sqrt((x - p[0]) * (x - p[0]) + (y - p[1]) * (y - p[1]) + (z - p[2]) * (z - p[2]));
      return p[3] >= 0 ? d - p[3] : -p[3] - d;
    }
    case Kind::Quadric: {
      const double X[3] = {x, y, z};
      double v = ls.C;
      for (int r = 0; r < 3; ++r) {
        v += ls.B[r] * X[r];
        for (int s = 0; s < 3; ++s) v += X[r] * ls.A[r][s] * X[s];
      }
      return v;
    }
    case Kind::MathEval: return ls.expr->eval(x, y, z, nullptr);
    case Kind::PostView: {
      double v = 1.;
      if (!ls.view || !ls.view->value(x, y, z, v)) v = 1.;
      return v;
    }
    default: {
      std::vector<int> prims = primitives(tag);
      std::vector<double> vals(prims.size());
      for (size_t i = 0; i < prims.size(); ++i) vals[i] = value(prims[i], x, y, z);
      return combine(tag, vals.data());
    }
  }
}

}  // namespace geovm::mesh
