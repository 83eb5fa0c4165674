// Exact fallbacks of the geometric predicates (see predicates.h): floating-point expansion
// arithmetic (sums of non-overlapping doubles, Knuth's two-sum and Dekker's two-product, or
// an FMA), used when the floating-point filter cannot certify the sign. The exact stage
// evaluates the same determinant from exact coordinate differences (each a 2-component
// expansion), so its sign is the sign of the true determinant.
// The file must be compiled without floating-point contraction (ISO C++ mode does that).
#include "common/numerics/predicates.h"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace geovm::numerics {
namespace {

// x + y == a + b exactly, x = fl(a + b) (Knuth).
inline void twoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a, av = x - bv;
  y = (a - av) + (b - bv);
}

// x + y == a + b exactly when |a| >= |b| (Dekker).
inline void fastTwoSum(double a, double b, double& x, double& y) {
  x = a + b;
  y = b - (x - a);
}

// x + y == a * b exactly, x = fl(a * b).
inline void twoProd(double a, double b, double& x, double& y) {
  x = a * b;
#if defined(__FMA__) || defined(__FP_FAST_FMA)
  y = std::fma(a, b, -x);
#else
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  double c = kSplitter * a;
  const double ahi = c - (c - a), alo = a - ahi;
  c = kSplitter * b;
  const double bhi = c - (c - b), blo = b - bhi;
  y = alo * blo - (((x - ahi * bhi) - alo * bhi) - ahi * blo);
#endif
}

// h = e + f for expansions (components sorted by increasing magnitude, non-overlapping),
// zero components removed. h needs ne + nf slots and must not alias e or f. Returns |h|.
int sumExp(int ne, const double* e, int nf, const double* f, double* h) {
  if (ne == 0) {
    std::copy(f, f + nf, h);
    return nf;
  }
  if (nf == 0) {
    std::copy(e, e + ne, h);
    return ne;
  }
  int i = 0, j = 0, nh = 0;
  auto next = [&]() {
    if (j >= nf || (i < ne && std::fabs(e[i]) < std::fabs(f[j]))) return e[i++];
    return f[j++];
  };
  double q = next(), x, y;
  if (i + j < ne + nf) {
    const double g = next();
    fastTwoSum(g, q, x, y);
    q = x;
    if (y != 0) h[nh++] = y;
    while (i + j < ne + nf) {
      twoSum(q, next(), x, y);
      q = x;
      if (y != 0) h[nh++] = y;
    }
  }
  if (q != 0 || nh == 0) h[nh++] = q;
  return nh;
}

// h = b * e, zero components removed. h needs 2 * ne slots. Returns |h|.
int scaleExp(int ne, const double* e, double b, double* h) {
  double q, hh, p1, p0, s;
  twoProd(e[0], b, q, hh);
  int nh = 0;
  if (hh != 0) h[nh++] = hh;
  for (int i = 1; i < ne; ++i) {
    twoProd(e[i], b, p1, p0);
    twoSum(q, p0, s, hh);
    if (hh != 0) h[nh++] = hh;
    fastTwoSum(p1, s, q, hh);
    if (hh != 0) h[nh++] = hh;
  }
  if (q != 0 || nh == 0) h[nh++] = q;
  return nh;
}

// The value of an expansion, rounded; its sign is the expansion's sign.
double estimate(int n, const double* e) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += e[i];
  return s;
}

// A fixed-capacity expansion whose capacity the compiler derives from the expression.
template <int N>
struct Exp {
  std::array<double, N> v;
  int n = 0;
  double value() const { return estimate(n, v.data()); }
};

Exp<2> diff(double a, double b) {
  Exp<2> r;
  twoSum(a, -b, r.v[1], r.v[0]);
  r.n = 2;
  if (r.v[0] == 0) {
    r.v[0] = r.v[1];
    r.n = 1;
  }
  return r;
}

template <int A, int B>
Exp<A + B> operator+(const Exp<A>& e, const Exp<B>& f) {
  Exp<A + B> r;
  r.n = sumExp(e.n, e.v.data(), f.n, f.v.data(), r.v.data());
  return r;
}

template <int A>
Exp<A> operator-(Exp<A> e) {
  for (int i = 0; i < e.n; ++i) e.v[i] = -e.v[i];
  return e;
}

template <int A, int B>
Exp<A + B> operator-(const Exp<A>& e, const Exp<B>& f) {
  return e + (-f);
}

// Product of two expansions: the sum of e scaled by each component of f.
// The partial sums alternate between the result and a scratch buffer (never swapping
// whole arrays: the largest hold 512 doubles).
template <int A, int B>
Exp<2 * A * B> operator*(const Exp<A>& e, const Exp<B>& f) {
  Exp<2 * A * B> acc;
  std::array<double, 2 * A * B> tmp{};  // zeroed: GCC cannot see that only written parts are read
  std::array<double, 2 * A> sc;
  double* cur = (f.n % 2) ? acc.v.data() : tmp.data();  // the last sum lands in acc
  double* other = (f.n % 2) ? tmp.data() : acc.v.data();
  int n = 0;
  for (int j = 0; j < f.n; ++j) {
    const int ns = scaleExp(e.n, e.v.data(), f.v[j], sc.data());
    n = sumExp(n, other, ns, sc.data(), cur);
    std::swap(cur, other);
  }
  acc.n = n;
  return acc;
}

Exp<1> single(double x) {
  Exp<1> r;
  r.v[0] = x;
  r.n = 1;
  return r;
}

// A heap-allocated expansion for the large in-sphere determinant.
struct DynExp {
  std::vector<double> v;
  double value() const { return estimate(int(v.size()), v.data()); }
};

template <int A>
DynExp toDyn(const Exp<A>& e) {
  return DynExp{std::vector<double>(e.v.begin(), e.v.begin() + e.n)};
}

DynExp operator+(const DynExp& e, const DynExp& f) {
  DynExp r;
  r.v.resize(e.v.size() + f.v.size());
  r.v.resize(sumExp(int(e.v.size()), e.v.data(), int(f.v.size()), f.v.data(), r.v.data()));
  return r;
}

DynExp operator-(DynExp e) {
  for (double& x : e.v) x = -x;
  return e;
}

DynExp operator*(const DynExp& e, const DynExp& f) {
  DynExp acc, tmp;
  std::vector<double> sc(2 * e.v.size());
  for (double fj : f.v) {
    const int ns = scaleExp(int(e.v.size()), e.v.data(), fj, sc.data());
    tmp.v.resize(acc.v.size() + ns);
    tmp.v.resize(sumExp(int(acc.v.size()), acc.v.data(), ns, sc.data(), tmp.v.data()));
    std::swap(acc, tmp);
  }
  return acc;
}

template <typename E>
auto cross(const E& ax, const E& ay, const E& bx, const E& by) {
  return ax * by - bx * ay;
}

}  // namespace

namespace pred_detail {

double orient2dExact(const double* a, const double* b, const double* c) {
  const auto acx = diff(a[0], c[0]), acy = diff(a[1], c[1]);
  const auto bcx = diff(b[0], c[0]), bcy = diff(b[1], c[1]);
  return cross(acx, acy, bcx, bcy).value();
}

double incircleExact(const double* a, const double* b, const double* c, const double* d) {
  // Stage B (Shewchuk): the exact determinant of the rounded differences; it has the true
  // sign when the differences were exact or when it exceeds the stage's error bound.
  const double dx[3] = {a[0] - d[0], b[0] - d[0], c[0] - d[0]};
  const double dy[3] = {a[1] - d[1], b[1] - d[1], c[1] - d[1]};
  bool exactDiffs = true;
  const double* pts[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    double x, y;
    twoSum(pts[i][0], -d[0], x, y);
    exactDiffs = exactDiffs && y == 0;
    twoSum(pts[i][1], -d[1], x, y);
    exactDiffs = exactDiffs && y == 0;
  }
  {
    Exp<1> ex[3], ey[3];
    double perm = 0;
    for (int i = 0; i < 3; ++i) ex[i] = single(dx[i]), ey[i] = single(dy[i]);
    auto term = [&](int i, int j, int k) {
      perm +=
          (std::fabs(dx[j] * dy[k]) + std::fabs(dx[k] * dy[j])) * (dx[i] * dx[i] + dy[i] * dy[i]);
      return (ex[i] * ex[i] + ey[i] * ey[i]) * cross(ex[j], ey[j], ex[k], ey[k]);
    };
    const auto det = term(0, 1, 2) + term(1, 2, 0) + term(2, 0, 1);
    const double v = det.value();
    if (exactDiffs || std::fabs(v) >= kIccBoundB * perm) return v;
  }
  const auto adx = diff(a[0], d[0]), ady = diff(a[1], d[1]);
  const auto bdx = diff(b[0], d[0]), bdy = diff(b[1], d[1]);
  const auto cdx = diff(c[0], d[0]), cdy = diff(c[1], d[1]);
  const auto al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy;
  const auto cl = cdx * cdx + cdy * cdy;
  const auto det = al * cross(bdx, bdy, cdx, cdy) + bl * cross(cdx, cdy, adx, ady) +
                   cl * cross(adx, ady, bdx, bdy);
  return det.value();
}

double orient3dExact(const double* a, const double* b, const double* c, const double* d) {
  const auto adx = diff(a[0], d[0]), ady = diff(a[1], d[1]), adz = diff(a[2], d[2]);
  const auto bdx = diff(b[0], d[0]), bdy = diff(b[1], d[1]), bdz = diff(b[2], d[2]);
  const auto cdx = diff(c[0], d[0]), cdy = diff(c[1], d[1]), cdz = diff(c[2], d[2]);
  const auto det = adz * cross(bdx, bdy, cdx, cdy) + bdz * cross(cdx, cdy, adx, ady) +
                   cdz * cross(adx, ady, bdx, bdy);
  return det.value();
}

double insphereExact(const double* a, const double* b, const double* c, const double* d,
                     const double* e) {
  const double* p[4] = {a, b, c, d};
  DynExp x[4], y[4], z[4], lift[4];
  for (int i = 0; i < 4; ++i) {
    const auto dx = diff(p[i][0], e[0]), dy = diff(p[i][1], e[1]), dz = diff(p[i][2], e[2]);
    x[i] = toDyn(dx);
    y[i] = toDyn(dy);
    z[i] = toDyn(dz);
    lift[i] = toDyn(dx * dx + dy * dy + dz * dz);
  }
  // xy minors, then the four 3x3 minors abc, bcd, cda, dab.
  auto m = [&](int i, int j) { return x[i] * y[j] + -(x[j] * y[i]); };
  const DynExp ab = m(0, 1), bc = m(1, 2), cd = m(2, 3), da = m(3, 0), ac = m(0, 2), bd = m(1, 3);
  const DynExp abc = z[0] * bc + -(z[1] * ac) + z[2] * ab;
  const DynExp bcd = z[1] * cd + -(z[2] * bd) + z[3] * bc;
  const DynExp cda = z[2] * da + z[3] * ac + z[0] * cd;
  const DynExp dab = z[3] * ab + z[0] * bd + z[1] * da;
  const DynExp det = (lift[3] * abc + -(lift[2] * dab)) + (lift[1] * cda + -(lift[0] * bcd));
  return det.value();
}

}  // namespace pred_detail

double orient3d(const double* a, const double* b, const double* c, const double* d) {
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  const double adz = a[2] - d[2], bdz = b[2] - d[2], cdz = c[2] - d[2];
  const double bc1 = bdx * cdy, bc2 = cdx * bdy;
  const double ca1 = cdx * ady, ca2 = adx * cdy;
  const double ab1 = adx * bdy, ab2 = bdx * ady;
  const double det = adz * (bc1 - bc2) + bdz * (ca1 - ca2) + cdz * (ab1 - ab2);
  const double perm = (std::fabs(bc1) + std::fabs(bc2)) * std::fabs(adz) +
                      (std::fabs(ca1) + std::fabs(ca2)) * std::fabs(bdz) +
                      (std::fabs(ab1) + std::fabs(ab2)) * std::fabs(cdz);
  const double bound = pred_detail::kO3dBound * perm;
  if (det > bound || -det > bound) return det;
  return pred_detail::orient3dExact(a, b, c, d);
}

double insphere(const double* a, const double* b, const double* c, const double* d,
                const double* e) {
  const double* p[4] = {a, b, c, d};
  double x[4], y[4], z[4], l[4];
  for (int i = 0; i < 4; ++i) {
    x[i] = p[i][0] - e[0];
    y[i] = p[i][1] - e[1];
    z[i] = p[i][2] - e[2];
    l[i] = x[i] * x[i] + y[i] * y[i] + z[i] * z[i];
  }
  auto m = [&](int i, int j) { return x[i] * y[j] - x[j] * y[i]; };
  const double ab = m(0, 1), bc = m(1, 2), cd = m(2, 3), da = m(3, 0), ac = m(0, 2), bd = m(1, 3);
  const double abc = z[0] * bc - z[1] * ac + z[2] * ab;
  const double bcd = z[1] * cd - z[2] * bd + z[3] * bc;
  const double cda = z[2] * da + z[3] * ac + z[0] * cd;
  const double dab = z[3] * ab + z[0] * bd + z[1] * da;
  const double det = (l[3] * abc - l[2] * dab) + (l[1] * cda - l[0] * bcd);
  // Permanent: the same expression with absolute values of every product.
  auto pm = [&](int i, int j) { return std::fabs(x[i] * y[j]) + std::fabs(x[j] * y[i]); };
  auto p3 = [&](int i, int j, int k) {
    return std::fabs(z[i]) * pm(j, k) + std::fabs(z[j]) * pm(i, k) + std::fabs(z[k]) * pm(i, j);
  };
  const double perm =
      l[3] * p3(0, 1, 2) + l[2] * p3(3, 0, 1) + l[1] * p3(2, 3, 0) + l[0] * p3(1, 2, 3);
  const double bound = pred_detail::kIspBound * perm;
  if (det > bound || -det > bound) return det;
  return pred_detail::insphereExact(a, b, c, d, e);
}

int incircleSoS(const double* a, const double* b, const double* c, const double* d, int64_t ia,
                int64_t ib, int64_t ic, int64_t id) {
  const double s = incircle(a, b, c, d);
  if (s > 0) return 1;
  if (s < 0) return -1;
  return incircleTieBreak(a, b, c, d, ia, ib, ic, id);
}

int incircleTieBreak(const double* a, const double* b, const double* c, const double* d, int64_t ia,
                     int64_t ib, int64_t ic, int64_t id) {
  // d/d(lift_i) of the determinant: +o(bcd), -o(acd), +o(abd), -o(abc).
  struct Term {
    int64_t id;
    int which;
  } t[4] = {{ia, 0}, {ib, 1}, {ic, 2}, {id, 3}};
  std::sort(t, t + 4, [](const Term& u, const Term& v) { return u.id > v.id; });
  for (const Term& term : t) {
    double o = 0;
    switch (term.which) {
      case 0: o = orient2d(b, c, d); break;
      case 1: o = -orient2d(a, c, d); break;
      case 2: o = orient2d(a, b, d); break;
      default: o = -orient2d(a, b, c); break;
    }
    if (o > 0) return 1;
    if (o < 0) return -1;
  }
  return 0;
}

}  // namespace geovm::numerics
