// The 1D mesher (see mesher1d.h): adaptive trapezoidal integration of the node density
// along the curve, Gmsh's smoothing of the primitive, interval count rounding, node
// placement at equal increments of the integral, and removal of nodes closer than 0.3
// of the local size.
#include "mesh/mesher1d.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/source_loc.h"

namespace geovm::mesh {
namespace {

double norm(const Point3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// One integration sample: parameter, density (dx/dt / size), primitive, |dx/dt|.
struct Sample {
  double t = 0, lc = 0, p = 0, xp = 0;
};

using Density = std::function<double(double)>;

double trapezoid(const Sample& a, const Sample& b) { return 0.5 * (a.lc + b.lc) * (b.t - a.t); }

// Splits [from, to] until the trapezoidal rule agrees with its two halves within
// `prec` (at least 6 levels deep, at most 25), appending samples with the primitive.
void integrate(const Density& f, Sample from, Sample to, std::vector<Sample>& pts, double prec,
               int& depth) {
  depth++;
  Sample mid;
  mid.t = 0.5 * (from.t + to.t);
  mid.lc = f(mid.t);
  const double v1 = trapezoid(from, to), v2 = trapezoid(from, mid), v3 = trapezoid(mid, to);
  // A density that is not a finite number (a curve through huge coordinates) converges
  // at once: the caller then reports the length, rather than splitting 2^25 times.
  if ((!(std::abs(v1 - v2 - v3) >= prec) && depth > 6) || depth > 25) {
    mid.p = pts.back().p + v2;
    pts.push_back(mid);
    to.p = pts.back().p + v3;
    pts.push_back(to);
  } else {
    integrate(f, from, mid, pts, prec, depth);
    integrate(f, mid, to, pts, prec, depth);
  }
  depth--;
}

double integrate(const Density& f, double t0, double t1, std::vector<Sample>& pts, double prec) {
  pts.clear();
  Sample a, b;
  a.t = t0;
  a.lc = f(t0);
  b.t = t1;
  b.lc = f(t1);
  pts.push_back(a);
  int depth = 0;
  integrate(f, a, b, pts, prec, depth);
  return pts.back().p;
}

// Gmsh's smoothing: limits the growth of the size between samples to `alpha`
// (Gauss-Seidel sweeps forward and backward), then recomputes the primitive.
double smoothPrimitive(double alpha, std::vector<Sample>& pts) {
  for (int iter = 0; iter < 2000; iter++) {
    int changed = 0;
    for (size_t i = 1; i < pts.size(); i++) {
      double dh = pts[i].xp / pts[i].lc - pts[i - 1].xp / pts[i - 1].lc;
      double dt = pts[i].t - pts[i - 1].t;
      if (dh / dt / pts[i].xp > (alpha - 1.) * 1.01) {
        double h = pts[i - 1].xp / pts[i - 1].lc + dt * (alpha - 1) * pts[i].xp;
        pts[i].lc = pts[i].xp / h;
        changed++;
      }
    }
    for (size_t i = pts.size() - 1; i > 0; i--) {
      double dh = pts[i - 1].xp / pts[i - 1].lc - pts[i].xp / pts[i].lc;
      double dt = std::abs(pts[i - 1].t - pts[i].t);
      if (dh / dt / pts[i - 1].xp > (alpha - 1.) * 1.01) {
        double h = pts[i].xp / pts[i].lc + dt * (alpha - 1) * pts[i].xp;
        pts[i - 1].lc = pts[i - 1].xp / h;
        changed++;
      }
    }
    if (!changed) break;
  }
  for (size_t i = 1; i < pts.size(); i++)
    pts[i].p = pts[i - 1].p + (pts[i].t - pts[i - 1].t) * 0.5 * (pts[i].lc + pts[i - 1].lc);
  return pts.back().p;
}

double dfbeta(double t, double beta) {
  double zlog = std::log((1 + beta) / (beta - 1));
  return 2 * beta / ((1 + beta - t) * (-1 + beta + t) * zlog);
}

// The transfinite density at parameter t (Gmsh's progression, bump and beta laws).
double transfiniteDensity(const CurveEvaluator& c, const TransfiniteCurve& tf, int nbpt,
                          double length, double t0, double t1, double tp) {
  const double d = norm(c.firstDerivative(tp));
  const double coef = tf.coef;
  const int atype = std::abs(tf.type);
  const double t = (tp - t0) / (t1 - t0);
  if (coef <= 0.0 || coef == 1.0 || (atype == 3 && coef < 1.)) return d * coef / length;
  switch (atype) {
    case 1: {
      double r = tf.type >= 0 ? coef : 1. / coef;
      double a = length * (r - 1.) / (std::pow(r, nbpt - 1.) - 1.);
      int i = int(std::log(t * length / a * (r - 1.) + 1.) / std::log(r));
      return d / (a * std::pow(r, double(i)));
    }
    case 2: {
      double a;
      if (coef > 1.0)
        a = -4. * std::sqrt(coef - 1.) * std::atan2(1.0, std::sqrt(coef - 1.)) /
            (double(nbpt) * length);
      else
        a = 2. * std::sqrt(1. - coef) *
            std::log(
                std::abs((1. + 1. / std::sqrt(1. - coef)) / (1. - 1. / std::sqrt(1. - coef)))) /
            (double(nbpt) * length);
      double b = -a * length * length / (4. * (coef - 1.));
      return d / (-a * std::pow(t * length - length * 0.5, 2) + b);
    }
    case 3: return tf.type < 0 ? dfbeta(1. - t, coef) : dfbeta(t, coef);
    default: throw ScriptError(fmt::format("unknown transfinite curve distribution {}", tf.type));
  }
}

// Drops interior nodes closer than 0.3 * size to the previous kept node, the closest
// first, as long as at least `minPoints` nodes remain.
void filterPoints(const CurveMeshInput& in, const Point3& begin, double tBegin, int minPoints,
                  CurveMesh1D& m) {
  std::vector<std::pair<double, size_t>> close;
  Point3 v0 = begin;
  double tPrev = tBegin;
  for (size_t i = 0; i < m.params.size(); i++) {
    const Point3& v = m.points[i];
    double d = std::sqrt((v[0] - v0[0]) * (v[0] - v0[0]) + (v[1] - v0[1]) * (v[1] - v0[1]) +
                         (v[2] - v0[2]) * (v[2] - v0[2]));
    double t = m.params[i];
    if (i != 0) t = 0.5 * (t + tPrev);
    double lc = in.size(t, in.curve->point(t));
    if (d < lc * .3)
      close.emplace_back(lc / d, i);
    else
      v0 = v, tPrev = m.params[i];
  }
  if (close.empty()) return;
  std::sort(close.begin(), close.end());
  int last = int(close.size());
  if (in.recombineParity)
    while (last % 2 != 0) last--;
  if (int(m.params.size()) - last < minPoints) return;
  std::vector<char> drop(m.params.size(), 0);
  for (int i = 0; i < last; i++) drop[close[size_t(i)].second] = 1;
  size_t w = 0;
  for (size_t i = 0; i < m.params.size(); i++)
    if (!drop[i]) m.params[w] = m.params[i], m.points[w] = m.points[i], w++;
  m.params.resize(w);
  m.points.resize(w);
}

}  // namespace

double CurveEvaluator::curvature(double t) const {
  auto [t0, t1] = range();
  double h = 1e-5 * (t1 - t0);
  Point3 d1 = firstDerivative(t);
  Point3 a = firstDerivative(std::min(t + h, t1)), b = firstDerivative(std::max(t - h, t0));
  double dt = std::min(t + h, t1) - std::max(t - h, t0);
  Point3 d2 = {(a[0] - b[0]) / dt, (a[1] - b[1]) / dt, (a[2] - b[2]) / dt};
  Point3 c = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
              d1[0] * d2[1] - d1[1] * d2[0]};
  double n = norm(d1);
  return n > 0 ? norm(c) / (n * n * n) : 0.0;
}

double CurveSizeModel::operator()(const CurveEvaluator& c, double t, const Point3& p) const {
  double lc = modelSize;
  if (fromPoints) {
    auto [t0, t1] = c.range();
    double a = (t1 > t0) ? (t - t0) / (t1 - t0) : 0.0;
    if (beginSize >= kMaxSize && endSize >= kMaxSize)
      lc = std::min(lc, modelSize / 10);  // as Gmsh
    else
      lc = std::min(lc, (1 - a) * beginSize + a * endSize);
  }
  if (fromCurvature > 0) {
    double k = c.curvature(t);
    if (surfaceCurvature) k = std::max(k, surfaceCurvature(t));
    if (k > 0) lc = std::min(lc, 2 * M_PI / k / fromCurvature);
  }
  if (field) lc = std::min(lc, field(p));
  lc = std::min(lc, entitySize);
  lc = std::max(lc, minSize);
  lc = std::min(lc, maxSize);
  if (lc <= 0)
    throw ScriptError(fmt::format("wrong mesh element size lc = {} (lcmin = {}, lcmax = {})", lc,
                                  minSize, maxSize));
  return lc * entityFactor * factor;
}

// The most nodes one curve's mesh may have: far beyond any real mesh (a curve of 10^8
// nodes needs gigabytes on its own), so that a size a million times too small, or a
// size field giving 0, is an error at once instead of the memory running out.
constexpr double kMaxCurveNodes = 1e8;

void checkNodeCount(const CurveMeshInput& in, double n) {
  if (!(n <= kMaxCurveNodes))
    throw ScriptError(
        fmt::format("Curve {}: the mesh size asks for {:.3g} nodes on it (at most "
                    "{:g}): check the sizes (Mesh.MeshSizeMin/Max, fields)",
                    in.tag, n, kMaxCurveNodes));
}

int minimumSegments(const CurveMeshInput& in, const Mesh1DOptions& opt) {
  int np = 1;
  if (in.kind == CurveKind::Circle) {
    double a = std::abs(in.angle);
    int n = opt.minCircleNodes;
    np = a > 6.28 ? n : int(0.99 + (n - 1) * a / (2 * M_PI));
  } else if (in.kind == CurveKind::Other) {
    np = opt.minCurveNodes - 1;
  }
  return std::max(np, in.minimumMeshSegments);
}

CurveMesh1D meshCurve(const CurveMeshInput& in, const Mesh1DOptions& opt) {
  CurveMesh1D m;
  if (!in.curve) throw ScriptError("1D mesher: no curve");
  if (in.degenerate) return m;
  m.meshed = true;
  const CurveEvaluator& c = *in.curve;
  const double t0 = c.range().first, t1 = c.range().second;  // captured below (clang 14)
  std::vector<Sample> pts;
  m.length = integrate([&](double t) { return norm(c.firstDerivative(t)); }, t0, t1, pts,
                       opt.lcIntegrationPrecision * opt.modelSize);
  if (!std::isfinite(m.length))
    throw ScriptError(
        fmt::format("Curve {}: its length is not a finite number ({}): check the "
                    "coordinates of its points",
                    in.tag, m.length));
  int N = 1, filterMin = 1;
  double a = 0;
  if (m.length == 0.0) {
    N = 1;
  } else if (in.transfinite) {
    const TransfiniteCurve& tf = *in.transfinite;
    int nbpt = tf.numNodes;
    if (opt.flexibleTransfinite && opt.meshSizeFactor) {
      checkNodeCount(in, nbpt / opt.meshSizeFactor);
      nbpt = int(nbpt / opt.meshSizeFactor);
    }
    checkNodeCount(in, nbpt);
    a = integrate([&](double t) { return transfiniteDensity(c, tf, nbpt, m.length, t0, t1, t); },
                  t0, t1, pts, opt.lcIntegrationPrecision);
    N = nbpt;
  } else if (in.metricDensity) {
    a = integrate([&](double t) { return in.metricDensity(t, c.point(t), c.firstDerivative(t)); },
                  t0, t1, pts, opt.lcIntegrationPrecision);
    filterMin = minimumSegments(in, opt) + 1;
    checkNodeCount(in, a + 1.99);
    N = std::max(filterMin, int(a + 1.99));
  } else {
    if (!in.size) throw ScriptError("1D mesher: no size callback");
    integrate([&](double t) { return norm(c.firstDerivative(t)) / in.size(t, c.point(t)); }, t0, t1,
              pts, opt.lcIntegrationPrecision);
    for (Sample& s : pts) s.xp = norm(c.firstDerivative(s.t));
    a = smoothPrimitive(std::sqrt(opt.smoothRatio), pts);
    filterMin = minimumSegments(in, opt) + 1;
    checkNodeCount(in, a + 1.99);
    N = std::max(filterMin, int(a + 1.99));
  }
  if ((!in.transfinite || opt.flexibleTransfinite) && in.recombineParity) {
    if (N % 2 == 0) N++;
    if (in.recombineParity == 2 && ((N + 1) / 2 - 1) % 2 != 0) N += 2;
  }
  if (N > 1) {
    const double b = a / double(N - 1);
    size_t count = 1;
    int nump = 1;
    while (nump < N - 1 && count < pts.size()) {
      const Sample& p1 = pts[count - 1];
      const Sample& p2 = pts[count];
      const double d = double(nump) * b;
      if (std::abs(p2.p) >= std::abs(d) && std::abs(p1.p) < std::abs(d)) {
        double t = p1.t + (p2.t - p1.t) / (p2.p - p1.p) * (d - p1.p);
        m.params.push_back(t);
        m.points.push_back(c.point(t));
        nump++;
      } else {
        count++;
      }
    }
  }
  if (in.filter && !in.transfinite && !in.metricDensity && !m.params.empty())
    filterPoints(in, c.point(t0), t0, filterMin - 2, m);
  return m;
}

void storeCurveMesh(Mesh& mesh, int tag, Tag beginNode, Tag endNode, const CurveMesh1D& m,
                    Tag& nextNode, Tag& nextElement) {
  MeshEntity& e = mesh.entity(1, tag);
  e.clearMesh();
  if (!m.meshed) return;
  e.hasParams = true;
  Tag prev = beginNode;
  ElementBlock& lines = e.block(1);
  for (size_t i = 0; i < m.params.size(); i++) {
    Tag t = nextNode++;
    e.addNode(t, m.points[i][0], m.points[i][1], m.points[i][2], &m.params[i]);
    lines.tags.push_back(nextElement++);
    lines.nodes.insert(lines.nodes.end(), {prev, t});
    prev = t;
  }
  lines.tags.push_back(nextElement++);
  lines.nodes.insert(lines.nodes.end(), {prev, endNode});
}

}  // namespace geovm::mesh
