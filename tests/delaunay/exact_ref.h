// Reference arithmetic for the predicate tests: exact big-integer evaluation of the
// determinants from the binary values of the doubles (independent of mesh/predicates.cpp).
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

namespace geovm::test {

// A signed arbitrary-precision integer (base 2^32 limbs, little-endian magnitude).
struct BigInt {
  bool neg = false;
  std::vector<uint32_t> mag;

  void trim() {
    while (!mag.empty() && mag.back() == 0) mag.pop_back();
    if (mag.empty()) neg = false;
  }
  int sign() const { return mag.empty() ? 0 : (neg ? -1 : 1); }
  static int cmpMag(const BigInt& a, const BigInt& b) {
    if (a.mag.size() != b.mag.size()) return a.mag.size() < b.mag.size() ? -1 : 1;
    for (size_t i = a.mag.size(); i-- > 0;)
      if (a.mag[i] != b.mag[i]) return a.mag[i] < b.mag[i] ? -1 : 1;
    return 0;
  }
  static BigInt addMag(const BigInt& a, const BigInt& b) {
    BigInt r;
    uint64_t carry = 0;
    for (size_t i = 0; i < std::max(a.mag.size(), b.mag.size()) || carry; ++i) {
      uint64_t s = carry;
      if (i < a.mag.size()) s += a.mag[i];
      if (i < b.mag.size()) s += b.mag[i];
      r.mag.push_back(uint32_t(s));
      carry = s >> 32;
    }
    return r;
  }
  static BigInt subMag(const BigInt& a, const BigInt& b) {  // |a| >= |b|
    BigInt r;
    int64_t borrow = 0;
    for (size_t i = 0; i < a.mag.size(); ++i) {
      int64_t d = int64_t(a.mag[i]) - borrow - (i < b.mag.size() ? int64_t(b.mag[i]) : 0);
      borrow = d < 0 ? 1 : 0;
      if (d < 0) d += (int64_t(1) << 32);
      r.mag.push_back(uint32_t(d));
    }
    r.trim();
    return r;
  }
  friend BigInt operator+(const BigInt& a, const BigInt& b) {
    BigInt r;
    if (a.neg == b.neg) {
      r = addMag(a, b);
      r.neg = a.neg;
    } else if (cmpMag(a, b) >= 0) {
      r = subMag(a, b);
      r.neg = a.neg;
    } else {
      r = subMag(b, a);
      r.neg = b.neg;
    }
    r.trim();
    return r;
  }
  friend BigInt operator-(const BigInt& a, BigInt b) {
    b.neg = !b.neg;
    b.trim();
    return a + b;
  }
  friend BigInt operator*(const BigInt& a, const BigInt& b) {
    BigInt r;
    r.mag.assign(a.mag.size() + b.mag.size() + 1, 0);
    for (size_t i = 0; i < a.mag.size(); ++i) {
      uint64_t carry = 0;
      for (size_t j = 0; j < b.mag.size() || carry; ++j) {
        uint64_t cur =
            r.mag[i + j] + carry + (j < b.mag.size() ? uint64_t(a.mag[i]) * b.mag[j] : 0);
        r.mag[i + j] = uint32_t(cur);
        carry = cur >> 32;
      }
    }
    r.neg = a.neg != b.neg;
    r.trim();
    return r;
  }
};

// The doubles of one test case as integers: value = int * 2^minExp.
struct Scaled {
  int minExp = 100000;
  void see(double v) {
    if (v == 0) return;
    int e;
    std::frexp(v, &e);
    minExp = std::min(minExp, e - 53);
  }
  BigInt operator()(double v) const {
    BigInt r;
    if (v == 0) return r;
    int e;
    const double f = std::frexp(std::fabs(v), &e);
    uint64_t m = uint64_t(std::ldexp(f, 53));
    int shift = e - 53 - minExp;
    r.mag = {uint32_t(m), uint32_t(m >> 32)};
    BigInt two;
    two.mag = {2};
    for (; shift >= 16; shift -= 16) {
      BigInt s;
      s.mag = {1u << 16};
      r = r * s;
    }
    for (; shift > 0; --shift) r = r * two;
    r.neg = v < 0;
    r.trim();
    return r;
  }
};

inline int exactOrient2d(const double* a, const double* b, const double* c) {
  Scaled s;
  for (const double* p : {a, b, c}) s.see(p[0]), s.see(p[1]);
  const BigInt acx = s(a[0]) - s(c[0]), acy = s(a[1]) - s(c[1]);
  const BigInt bcx = s(b[0]) - s(c[0]), bcy = s(b[1]) - s(c[1]);
  return (acx * bcy - acy * bcx).sign();
}

inline int exactIncircle(const double* a, const double* b, const double* c, const double* d) {
  Scaled s;
  for (const double* p : {a, b, c, d}) s.see(p[0]), s.see(p[1]);
  BigInt x[3], y[3], l[3];
  const double* p[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    x[i] = s(p[i][0]) - s(d[0]);
    y[i] = s(p[i][1]) - s(d[1]);
    l[i] = x[i] * x[i] + y[i] * y[i];
  }
  auto cr = [&](int i, int j) { return x[i] * y[j] - x[j] * y[i]; };
  return (l[0] * cr(1, 2) + l[1] * cr(2, 0) + l[2] * cr(0, 1)).sign();
}

// det[a-d; b-d; c-d].
inline int exactOrient3d(const double* a, const double* b, const double* c, const double* d) {
  Scaled s;
  for (const double* p : {a, b, c, d}) s.see(p[0]), s.see(p[1]), s.see(p[2]);
  BigInt m[3][3];
  const double* p[3] = {a, b, c};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) m[i][k] = s(p[i][k]) - s(d[k]);
  return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
          m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
          m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
      .sign();
}

// Sign of the in-sphere determinant with the convention: positive when e is inside the
// sphere of a, b, c, d with exactOrient3d(a, b, c, d) > 0.
inline int exactInsphere(const double* a, const double* b, const double* c, const double* d,
                         const double* e) {
  Scaled s;
  for (const double* p : {a, b, c, d, e}) s.see(p[0]), s.see(p[1]), s.see(p[2]);
  const double* p[4] = {a, b, c, d};
  BigInt m[4][4];
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < 3; ++k) m[i][k] = s(p[i][k]) - s(e[k]);
    m[i][3] = m[i][0] * m[i][0] + m[i][1] * m[i][1] + m[i][2] * m[i][2];
  }
  auto det3 = [&](int r0, int r1, int r2, int c0, int c1, int c2) {
    return m[r0][c0] * (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) -
           m[r0][c1] * (m[r1][c0] * m[r2][c2] - m[r1][c2] * m[r2][c0]) +
           m[r0][c2] * (m[r1][c0] * m[r2][c1] - m[r1][c1] * m[r2][c0]);
  };
  // Expansion of the 4x4 determinant along the lift column (column 3).
  const BigInt det = m[1][3] * det3(0, 2, 3, 0, 1, 2) - m[0][3] * det3(1, 2, 3, 0, 1, 2) -
                     m[2][3] * det3(0, 1, 3, 0, 1, 2) + m[3][3] * det3(0, 1, 2, 0, 1, 2);
  // det[a-e, lift; ...] is positive for e inside when orient3d > 0 with this ordering.
  return det.sign();
}

}  // namespace geovm::test
