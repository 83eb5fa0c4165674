// Curve and surface evaluation with Gmsh's parametrisations (see geom.h): lines and
// Catmull-Rom splines piecewise on [0,1], uniform cubic B-splines, Bezier curves by de
// Casteljau, circle/ellipse arcs by angle, transfinite (Coons) fillings, exact swept
// surfaces for extrusions, and plane surfaces in a frame of their plane.
#include "geometry/geom.h"

#include <algorithm>
#include <cmath>

namespace geovm::geo {

Vec3 ExtrudeTransform::apply(const Vec3& p, double frac) const {
  if (kind == ExtrudeKind::Translate) return p + translation * frac;
  if (kind == ExtrudeKind::BoundaryLayer) return p;
  Eigen::Vector3d a = axis.normalized();
  Eigen::AngleAxisd rot(angle * frac, a);
  Vec3 q = point + rot * (p - point);
  if (kind == ExtrudeKind::TranslateRotate) q += translation * frac;
  return q;
}

namespace {

// Cubic weights (and their derivatives) of the Catmull-Rom basis at t.
void catmullRom(double t, int order, double s[4]) {
  const double t2 = t * t, t3 = t2 * t;
  if (order == 0) {
    s[0] = -.5 * t3 + t2 - .5 * t;
    s[1] = 1.5 * t3 - 2.5 * t2 + 1;
    s[2] = -1.5 * t3 + 2 * t2 + .5 * t;
    s[3] = .5 * t3 - .5 * t2;
  } else if (order == 1) {
    s[0] = -1.5 * t2 + 2 * t - .5;
    s[1] = 4.5 * t2 - 5 * t;
    s[2] = -4.5 * t2 + 4 * t + .5;
    s[3] = 1.5 * t2 - t;
  } else {
    s[0] = -3 * t + 2;
    s[1] = 9 * t - 5;
    s[2] = -9 * t + 4;
    s[3] = 3 * t - 1;
  }
}

// Segment index and local parameter of u on n equal segments of [0,1].
int segment(double u, int n, double& t) {
  int i = static_cast<int>(std::floor(u * n));
  i = std::clamp(i, 0, n - 1);
  t = u * n - i;
  return i;
}

// Control point j (0..3) of B-spline segment i of n points: wrapped for closed curves,
// clamped (after shifting by `openShift`) for open ones.
int controlIndex(int i, int j, int n, bool periodic, int openShift) {
  if (!periodic) return std::clamp(i + j + openShift, 0, n - 1);
  int k = (i - 1 + j) % (n - 1);
  return k < 0 ? k + n - 1 : k;
}

}  // namespace

Vec3 CurveGeom::evalPiecewise(double u, int order) const {
  const int n = static_cast<int>(cp.size());
  if (n < 2) return n ? (order ? Vec3::Zero() : cp[0]) : Vec3::Zero();
  double t;
  const int i = segment(u, n - 1, t);
  const double scale = std::pow(double(n - 1), order);
  if (type == CurveType::Line) {
    if (order == 0) return cp[i] + t * (cp[i + 1] - cp[i]);
    return order == 1 ? Vec3((cp[i + 1] - cp[i]) * (n - 1)) : Vec3::Zero();
  }
  // Catmull-Rom: neighbours wrap for closed splines, are mirrored at open ends.
  Vec3 v0 = i ? cp[i - 1] : (periodic ? cp[n - 2] : Vec3(2. * cp[0] - cp[1]));
  Vec3 v3 = (i == n - 2) ? (periodic ? cp[1] : Vec3(2. * cp[n - 1] - cp[n - 2])) : cp[i + 2];
  double s[4];
  catmullRom(t, order, s);
  return (s[0] * v0 + s[1] * cp[i] + s[2] * cp[i + 1] + s[3] * v3) * scale;
}

// Gmsh's cubic BSpline: closed curves are uniform periodic B-splines; open ones
// interpolate their end points, using dedicated bases on the first two and last two
// segments (each row gives the coefficients of t^3, t^2, t, 1).
namespace {
using Basis = double[4][4];
const Basis kUniform = {{-1. / 6, 3. / 6, -3. / 6, 1. / 6},
                        {3. / 6, -6. / 6, 3. / 6, 0},
                        {-3. / 6, 0, 3. / 6, 0},
                        {1. / 6, 4. / 6, 1. / 6, 0}};
const Basis kLinear = {{0, 0, 0, 0}, {0, 0, 0, 0}, {-1, 1, 0, 0}, {1, 0, 0, 0}};
const Basis kQuadratic = {{0, 0, 0, 0}, {1, -2, 1, 0}, {-2, 2, 0, 0}, {1, 0, 0, 0}};
const Basis kCubic = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
const Basis kFirst5 = {{-1, 7. / 4, -1, 1. / 4}, {3, -4.5, 1.5, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
const Basis kFirst6 = {
    {-1, 7. / 4, -11. / 12, 2. / 12}, {3, -4.5, 1.5, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
const Basis kSecond6 = {{-1. / 4, 7. / 12, -7. / 12, 1. / 4},
                        {3. / 4, -5. / 4, 1. / 2, 0},
                        {-3. / 4, 1. / 4, 1. / 2, 0},
                        {1. / 4, 7. / 12, 1. / 6, 0}};
const Basis kFirstN = {
    {-1, 7. / 4, -11. / 12, 1. / 6}, {3, -4.5, 1.5, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
const Basis kSecond7 = {{-1. / 4, 7. / 12, -1. / 2, 1. / 6},
                        {3. / 4, -5. / 4, 1. / 2, 0},
                        {-3. / 4, 1. / 4, 1. / 2, 0},
                        {1. / 4, 7. / 12, 1. / 6, 0}};
const Basis kSecondN = {{-1. / 4, 7. / 12, -.5, 1. / 6},
                        {3. / 4, -5. / 4, .5, 0},
                        {-3. / 4, 1. / 4, .5, 0},
                        {1. / 4, 7. / 12, 1. / 6, 0}};
}  // namespace

Vec3 CurveGeom::evalBSpline(double u, int order) const {
  const int n = static_cast<int>(cp.size());
  const int segs = std::max(n + (periodic ? -1 : -3), 1);
  double t;
  int i = segment(u, segs, t);
  Vec3 v[4];
  for (int j = 0; j < 4; j++) v[j] = cp[controlIndex(i, j, n, periodic, 0)];
  const Basis* m = &kUniform;
  double sign = 1.;
  if (!periodic) {
    // The last segments mirror the first ones.
    if ((n > 6 && i >= segs - 2) || (n > 4 && i == segs - 1)) {
      std::swap(v[0], v[3]);
      std::swap(v[1], v[2]);
      t = 1. - t;
      i = segs - 1 - i;
      sign = order == 1 ? -1. : 1.;
    }
    if (i == 0) {
      static const Basis* first[] = {&kLinear, &kQuadratic, &kCubic, &kFirst5, &kFirst6};
      m = n <= 6 ? first[std::max(n, 2) - 2] : &kFirstN;
    } else if (i == 1) {
      m = n == 6 ? &kSecond6 : n == 7 ? &kSecond7 : &kSecondN;
    }
  }
  double T[4];
  if (order == 0)
    T[0] = t * t * t, T[1] = t * t, T[2] = t, T[3] = 1;
  else if (order == 1)
    T[0] = 3 * t * t, T[1] = 2 * t, T[2] = 1, T[3] = 0;
  else
    T[0] = 6 * t, T[1] = 2, T[2] = 0, T[3] = 0;
  Vec3 r = Vec3::Zero();
  for (int j = 0; j < 4; j++) {
    double w = 0;
    for (int a = 0; a < 4; a++) w += T[a] * (*m)[a][j];
    r += w * v[j];
  }
  return r * (sign * std::pow(double(segs), order));
}

Vec3 CurveGeom::evalBezier(double u, int order) const {
  // Derivatives of a Bezier curve are Bezier curves of the differences.
  std::vector<Vec3> c = cp;
  double factor = 1.;
  for (int d = 0; d < order; d++) {
    const int m = static_cast<int>(c.size()) - 1;
    if (m < 1) return Vec3::Zero();
    for (int i = 0; i < m; i++) c[i] = c[i + 1] - c[i];
    c.pop_back();
    factor *= m;
  }
  for (std::size_t m = c.size(); m > 1; m--)
    for (std::size_t i = 0; i + 1 < m; i++) c[i] = (1 - u) * c[i] + u * c[i + 1];
  return c[0] * factor;
}

// Gmsh's non-uniform B-spline (GeoInterpolation.cpp): the de Boor basis of its knots
// (held as floats, as Gmsh holds them) on the span of u, u running over the knots'
// range as our u runs over [0, 1]; derivatives by central differences.
Vec3 CurveGeom::evalNurbs(double s, int order) const {
  if (order > 0) {
    const double h = order == 1 ? 1e-6 : 1e-4;
    const double a = std::max(0., s - h), b = std::min(1., s + h);
    return (evalNurbs(b, order - 1) - evalNurbs(a, order - 1)) / (b - a);
  }
  const int n = static_cast<int>(cp.size());
  const int deg = static_cast<int>(knots.size()) - n - 1;
  std::vector<double> U(knots.begin(), knots.end());
  for (double& k : U) k = static_cast<float>(k);
  const double u = U.front() + s * (U.back() - U.front());
  int span = deg;
  if (u >= U[n])
    span = n - 1;
  else if (u > U[0]) {
    int low = deg, high = n + 1, mid = (low + high) / 2;
    while (u < U[mid] || u >= U[mid + 1]) {
      (u < U[mid] ? high : low) = mid;
      mid = (low + high) / 2;
    }
    span = mid;
  }
  std::vector<double> N(deg + 1), left(deg + 1), right(deg + 1);
  N[0] = 1.;
  for (int j = 1; j <= deg; j++) {
    left[j] = u - U[span + 1 - j];
    right[j] = U[span + j] - u;
    double saved = 0.;
    for (int r = 0; r < j; r++) {
      const double t = N[r] / (right[r + 1] + left[j - r]);
      N[r] = saved + right[r + 1] * t;
      saved = left[j - r] * t;
    }
    N[j] = saved;
  }
  Vec3 p = Vec3::Zero();
  for (int i = 0; i <= deg; i++) p += N[i] * cp[span - deg + i];
  return p;
}

Vec3 CurveGeom::eval(double u, int order) const {
  switch (type) {
    case CurveType::Line:
    case CurveType::Spline: return evalPiecewise(u, order);
    case CurveType::BSpline: return evalBSpline(u, order);
    case CurveType::Bezier: return evalBezier(u, order);
    case CurveType::Nurbs: return evalNurbs(u, order);
    case CurveType::Circle:
    case CurveType::Ellipse: {
      const double w = arc.t2 - arc.t1;
      const double th = arc.t1 + w * u - arc.incl;
      const double ci = std::cos(arc.incl), si = std::sin(arc.incl);
      double c = std::cos(th), s = std::sin(th);
      // d/dtheta of (cos, sin) is (-sin, cos); apply `order` times.
      for (int k = 0; k < order; k++) {
        double nc = -s, ns = c;
        c = nc;
        s = ns;
      }
      Vec3 local(arc.f1 * c * ci - arc.f2 * s * si, arc.f1 * c * si + arc.f2 * s * ci, 0.);
      Vec3 r = arc.frame * local * std::pow(w, order);
      return order ? r : Vec3(r + arc.center);
    }
  }
  return Vec3::Zero();
}

// On a surface, Gmsh's BSpline is the uniform cubic B-spline of its parameters with
// the end points repeated (not the end-interpolating variant of 3D BSplines).
Vec3 CurveGeom::evalBSplineOnSurface(double u) const {
  const int n = static_cast<int>(cp.size());
  const int segs = n + (periodic ? -1 : 1);
  double t;
  const int i = segment(u, segs, t);
  Vec3 r = Vec3::Zero();
  const double t2 = t * t, t3 = t2 * t;
  const double w[4] = {(-t3 + 3 * t2 - 3 * t + 1) / 6, (3 * t3 - 6 * t2 + 4) / 6,
                       (-3 * t3 + 3 * t2 + 3 * t + 1) / 6, t3 / 6};
  for (int j = 0; j < 4; j++) r += w[j] * cp[controlIndex(i, j, n, periodic, -2)];
  return r;
}

Vec3 CurveGeom::point(double u) const {
  const double x = reversed ? 1. - u : u;
  if (!sphere) return eval(x, 0);
  const Vec3 p = type == CurveType::BSpline ? evalBSplineOnSurface(x) : eval(x, 0);
  return sphere->point(p.x(), p.y());
}

// Derivatives of curves on a sphere by finite differences of the mapped points.
static Vec3 fdCurve(const CurveGeom& g, double u, int order) {
  const double h = order == 1 ? 1e-6 : 1e-4;
  auto f = [&](double x) { return order == 1 ? g.point(x) : g.d1(x); };
  if (u - h < 0.) return (-3. * f(u) + 4. * f(u + h) - f(u + 2 * h)) / (2 * h);
  if (u + h > 1.) return (3. * f(u) - 4. * f(u - h) + f(u - 2 * h)) / (2 * h);
  return (f(u + h) - f(u - h)) / (2 * h);
}

Vec3 CurveGeom::d1(double u) const {
  if (sphere) return fdCurve(*this, u, 1);
  return reversed ? Vec3(-eval(1. - u, 1)) : eval(u, 1);
}
Vec3 CurveGeom::d2(double u) const {
  if (sphere) return fdCurve(*this, u, 2);
  return eval(reversed ? 1. - u : u, 2);
}

double CurveGeom::project(const Vec3& p, Vec3* closest) const {
  // Best of a sampling, then Newton on (P(u) - p) . P'(u) = 0, kept in [0,1].
  const int nSamples = std::max<int>(64, 16 * static_cast<int>(cp.size()));
  double best = 0., bestD = 1e300;
  for (int i = 0; i <= nSamples; i++) {
    double u = double(i) / nSamples;
    double d = (point(u) - p).squaredNorm();
    if (d < bestD) bestD = d, best = u;
  }
  double u = best;
  for (int it = 0; it < 30; it++) {
    Vec3 r = point(u) - p, t1 = d1(u), t2 = d2(u);
    double f = r.dot(t1), df = t1.squaredNorm() + r.dot(t2);
    if (std::abs(df) < 1e-300) break;
    double un = std::clamp(u - f / df, 0., 1.);
    if (std::abs(un - u) < 1e-15) {
      u = un;
      break;
    }
    u = un;
  }
  if ((point(u) - p).squaredNorm() > bestD) u = best;
  if (closest) *closest = point(u);
  return u;
}

// ---------------------------------------------------------------------------------
// Surfaces

const SurfaceGeom::Corners& SurfaceGeom::corners() const {
  if (!corners_) {
    Corners k;
    for (std::size_t i = 0; i < curves.size() && i < 4; i++) k.s[i] = curves[i].point(0);
    if (sphere && !curves.empty()) k.radius = (k.s[0] - center).norm();
    corners_ = k;
  }
  return *corners_;
}

Vec3 SurfaceGeom::ruledPoint(double u, double v) const {
  const CurveGeom* C = curves.data();
  const Vec3* S = corners().s;
  Vec3 T;
  if (kind == Kind::Ruled) {
    Vec3 c0 = C[0].point(u), c1 = C[1].point(v), c2 = C[2].point(1 - u), c3 = C[3].point(1 - v);
    T = (1 - u) * c3 + u * c1 + (1 - v) * c0 + v * c2 -
        ((1 - u) * (1 - v) * S[0] + u * (1 - v) * S[1] + u * v * S[2] + (1 - u) * v * S[3]);
  } else {
    if (oldTriangle) {
      Vec3 c0 = C[0].point(u), c1 = C[1].point(v), c2 = C[2].point(1 - u);
      T = u * c1 + (1 - v) * c0 + v * c2 - (u * (1 - v) * S[1] + u * v * S[2]);
    } else {
      Vec3 c0 = C[0].point(u - v), c1 = C[1].point(v), c2 = C[2].point(1 - u);
      Vec3 b0 = C[0].point(u), b1 = C[1].point(1 - u + v), b2 = C[2].point(1 - v);
      T = (1 - u) * (c0 + b2 - S[0]) + (u - v) * (c1 + b0 - S[1]) + v * (c2 + b1 - S[2]);
    }
  }
  if (sphere) {
    Vec3 d = T - center;
    const double s = d.norm();
    if (s > 0) T = center + corners().radius * d / s;
  }
  return T;
}

Vec3 SurfaceGeom::extrudedPoint(double u, double v) const {
  const CurveGeom& c = curves[sourceIndex];
  switch (sourceIndex) {
    case 0: return transform.apply(c.point(u), v);
    case 1: return transform.apply(c.point(v), 1. - u);
    case 2: return transform.apply(c.point(1. - u), 1. - v);
    default: return transform.apply(c.point(1. - v), u);
  }
}

Vec3 SurfaceGeom::point(double u, double v) const {
  switch (kind) {
    case Kind::Plane: return origin + u * axisU + v * axisV;
    case Kind::OnSphere: return polarSphere.point(u, v);
    case Kind::Extruded: return extrudedPoint(u, v);
    default: return ruledPoint(u, v);
  }
}

// Second-order finite difference of f on [0,1] at t (one-sided at the ends).
template <class F>
static Vec3 difference(F f, double t) {
  const double h = 1e-6;
  if (t - h < 0.) return (-3. * f(t) + 4. * f(t + h) - f(t + 2 * h)) / (2 * h);
  if (t + h > 1.) return (3. * f(t) - 4. * f(t - h) + f(t - 2 * h)) / (2 * h);
  return (f(t + h) - f(t - h)) / (2 * h);
}

Vec3 SurfaceGeom::du(double u, double v) const {
  if (kind == Kind::Plane) return axisU;
  return difference([&](double x) { return point(x, v); }, u);
}

Vec3 SurfaceGeom::dv(double u, double v) const {
  if (kind == Kind::Plane) return axisV;
  return difference([&](double x) { return point(u, x); }, v);
}

void SurfaceGeom::tangents(double u, double v, Vec3& du, Vec3& dv) const {
  if (kind == Kind::Plane) {
    du = axisU, dv = axisV;
    return;
  }
  // Steps into the parameter square where it has one (OnSphere's plane has no edge).
  const double h = 1e-7;
  const bool square = kind != Kind::OnSphere;
  const double hu = square && u + h > 1. ? -h : h, hv = square && v + h > 1. ? -h : h;
  const Vec3 p = point(u, v);
  du = (point(u + hu, v) - p) / hu;
  dv = (point(u, v + hv) - p) / hv;
}

Vec3 SurfaceGeom::normal(double u, double v) const {
  if (kind == Kind::Plane) return normalVec;
  Vec3 n = du(u, v).cross(dv(u, v));
  double l = n.norm();
  return l > 0 ? Vec3(n / l) : n;
}

Eigen::Vector2d SurfaceGeom::project(const Vec3& p) const {
  if (kind == Kind::Plane) return {(p - origin).dot(axisU), (p - origin).dot(axisV)};
  if (kind == Kind::OnSphere) {
    // Inverse stereographic projection (from the south pole).
    const Vec3 q = (p - polarSphere.center) / polarSphere.radius;
    return {-q.x() / (1 + q.z()), -q.y() / (1 + q.z())};
  }
  // Best sample of a grid, then Gauss-Newton on the tangent plane, kept in range.
  const int n = 24;
  double bu = 0.5, bv = 0.5, bd = 1e300;
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) {
      double u = double(i) / n, v = double(j) / n;
      double d = (point(u, v) - p).squaredNorm();
      if (d < bd) bd = d, bu = u, bv = v;
    }
  double u = bu, v = bv;
  for (int it = 0; it < 50; it++) {
    Vec3 r = p - point(u, v), a = du(u, v), b = dv(u, v);
    Eigen::Matrix2d m;
    m << a.dot(a), a.dot(b), a.dot(b), b.dot(b);
    Eigen::Vector2d rhs(a.dot(r), b.dot(r));
    if (std::abs(m.determinant()) < 1e-300) break;
    Eigen::Vector2d step = m.inverse() * rhs;
    double nu = std::clamp(u + step[0], 0., 1.), nv = std::clamp(v + step[1], 0., 1.);
    bool done = std::abs(nu - u) + std::abs(nv - v) < 1e-14;
    u = nu, v = nv;
    if (done) break;
  }
  if ((point(u, v) - p).squaredNorm() > bd) u = bu, v = bv;
  return {u, v};
}

}  // namespace geovm::geo
