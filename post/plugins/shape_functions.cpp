// Shape functions and Gauss rules of the first-order elements (see shape_functions.h).
// Reference elements as Gmsh's: lines, quadrangles and hexahedra on [-1, 1], simplices
// on the unit simplex, prisms a triangle times [-1, 1], pyramids a [-1, 1]^2 base under
// the apex (0, 0, 1) with Gmsh's rational shape functions.
#include "post/plugins/shape_functions.h"

#include <cmath>
#include <vector>

#include "post/plugins/list_elements.h"

namespace geovm::post {

namespace {

struct GaussPoint {
  double u, v, w, weight;
};

constexpr double kG = 0.57735026918962576;  // 1 / sqrt(3)

// Gauss rules exact for the products of values and Jacobians of each shape's elements
// (degree 2 on simplices, 2 points per direction on the others).
std::vector<GaussPoint> gaussPoints(Shape s) {
  const double g[2] = {-kG, kG};
  std::vector<GaussPoint> p;
  switch (s) {
    case kPoint: return {{0, 0, 0, 1}};
    case kLine:
      for (double a : g) p.push_back({a, 0, 0, 1});
      return p;
    case kTriangle:
      return {
          {1. / 6, 1. / 6, 0, 1. / 6}, {2. / 3, 1. / 6, 0, 1. / 6}, {1. / 6, 2. / 3, 0, 1. / 6}};
    case kQuadrangle:
      for (double a : g)
        for (double b : g) p.push_back({a, b, 0, 1});
      return p;
    case kTetrahedron: {
      const double a = 0.58541019662496845, b = 0.13819660112501052;
      return {{a, b, b, 1. / 24}, {b, a, b, 1. / 24}, {b, b, a, 1. / 24}, {b, b, b, 1. / 24}};
    }
    case kHexahedron:
      for (double a : g)
        for (double b : g)
          for (double c : g) p.push_back({a, b, c, 1});
      return p;
    case kPrism:
      for (const GaussPoint& t : gaussPoints(kTriangle))
        for (double c : g) p.push_back({t.u, t.v, c, t.weight});
      return p;
    case kPyramid:  // the cube (a, b, c) collapsed: w = (1 + c) / 2, u = a (1 - w), ...
      for (double a : g)
        for (double b : g)
          for (double c : g) {
            double w = (1 + c) / 2;
            p.push_back({a * (1 - w), b * (1 - w), w, (1 - w) * (1 - w) / 2});
          }
      return p;
    default: return {};
  }
}

// Shape functions N and their derivatives dN (3 per node) at (u, v, w).
void shape(Shape s, double u, double v, double w, double* N, double (*dN)[3]) {
  auto set = [&](int i, double n, double du, double dv, double dw) {
    N[i] = n;
    dN[i][0] = du, dN[i][1] = dv, dN[i][2] = dw;
  };
  switch (s) {
    case kPoint: set(0, 1, 0, 0, 0); return;
    case kLine:
      set(0, (1 - u) / 2, -0.5, 0, 0);
      set(1, (1 + u) / 2, 0.5, 0, 0);
      return;
    case kTriangle:
      set(0, 1 - u - v, -1, -1, 0);
      set(1, u, 1, 0, 0);
      set(2, v, 0, 1, 0);
      return;
    case kQuadrangle: {
      const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
      for (int i = 0; i < 4; ++i)
        set(i, (1 + su[i] * u) * (1 + sv[i] * v) / 4, su[i] * (1 + sv[i] * v) / 4,
            sv[i] * (1 + su[i] * u) / 4, 0);
      return;
    }
    case kTetrahedron:
      set(0, 1 - u - v - w, -1, -1, -1);
      set(1, u, 1, 0, 0);
      set(2, v, 0, 1, 0);
      set(3, w, 0, 0, 1);
      return;
    case kHexahedron: {
      const double su[8] = {-1, 1, 1, -1, -1, 1, 1, -1}, sv[8] = {-1, -1, 1, 1, -1, -1, 1, 1},
                   sw[8] = {-1, -1, -1, -1, 1, 1, 1, 1};
      for (int i = 0; i < 8; ++i) {
        double a = 1 + su[i] * u, b = 1 + sv[i] * v, c = 1 + sw[i] * w;
        set(i, a * b * c / 8, su[i] * b * c / 8, sv[i] * a * c / 8, sw[i] * a * b / 8);
      }
      return;
    }
    case kPrism: {
      const double t[3] = {1 - u - v, u, v}, tu[3] = {-1, 1, 0}, tv[3] = {-1, 0, 1};
      for (int i = 0; i < 6; ++i) {
        int k = i % 3;
        double sw = i < 3 ? -1 : 1, c = (1 + sw * w) / 2;
        set(i, t[k] * c, tu[k] * c, tv[k] * c, t[k] * sw / 2);
      }
      return;
    }
    case kPyramid: {
      double q = w == 1 ? 0 : 1 / (1 - w);
      double r = u * v * w * q, ru = v * w * q, rv = u * w * q, rw = u * v * q * q;
      const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1}, sr[4] = {1, -1, 1, -1};
      for (int i = 0; i < 4; ++i)
        set(i, ((1 + su[i] * u) * (1 + sv[i] * v) - w + sr[i] * r) / 4,
            (su[i] * (1 + sv[i] * v) + sr[i] * ru) / 4, (sv[i] * (1 + su[i] * u) + sr[i] * rv) / 4,
            (-1 + sr[i] * rw) / 4);
      set(4, w, 0, 0, 1);
      return;
    }
    default: return;
  }
}

// The columns of the Jacobian (dx/du, dx/dv, dx/dw) at a point.
void jacobian(const ElementGeometry& g, int nn, double (*dN)[3], double J[3][3]) {
  for (int k = 0; k < 3; ++k) {
    J[k][0] = J[k][1] = J[k][2] = 0;
    for (int i = 0; i < nn; ++i) {
      J[k][0] += dN[i][k] * g.x[i];
      J[k][1] += dN[i][k] * g.y[i];
      J[k][2] += dN[i][k] * g.z[i];
    }
  }
}

void cross(const double* a, const double* b, double* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

// Integrates f(N, J) * weight over the Gauss points of the element.
template <class F>
double integrate(const ElementGeometry& g, F f) {
  int nn = shapeNodes(g.shape, false);
  double N[8], dN[8][3], J[3][3], sum = 0;
  for (const GaussPoint& p : gaussPoints(g.shape)) {
    shape(g.shape, p.u, p.v, p.w, N, dN);
    jacobian(g, nn, dN, J);
    sum += p.weight * f(N, J, nn);
  }
  return sum;
}

// Solves M x = b (3x3, rows of M); false when M is singular.
bool solve3(const double M[3][3], const double b[3], double x[3]) {
  double d = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
             M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
             M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  if (d == 0) return false;
  for (int k = 0; k < 3; ++k) {
    double A[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A[i][j] = j == k ? b[i] : M[i][j];
    x[k] = (A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
            A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
            A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0])) /
           d;
  }
  return true;
}

void unit(double* a) {
  double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  if (l > 0)
    for (int k = 0; k < 3; ++k) a[k] /= l;
}

// Completes the Jacobian columns of a surface or line element with unit normals.
void completeJacobian(int dim, double J[3][3]) {
  if (dim == 2) {
    cross(J[0], J[1], J[2]);
    unit(J[2]);
  } else if (dim == 1) {
    double t[3] = {J[0][0], J[0][1], J[0][2]}, a[3] = {0, 0, 0};
    unit(t);
    a[std::fabs(t[0]) < 0.5 ? 0 : std::fabs(t[1]) < 0.5 ? 1 : 2] = 1;
    cross(t, a, J[1]);
    unit(J[1]);
    cross(t, J[1], J[2]);
    unit(J[2]);
  }
}

bool inside(Shape s, const double* u) {
  constexpr double t = 1e-6, o = 1 + 1e-6;
  switch (s) {
    case kPoint: return std::fabs(u[0]) <= t && std::fabs(u[1]) <= t && std::fabs(u[2]) <= t;
    case kLine: return u[0] >= -o && u[0] <= o && std::fabs(u[1]) <= t && std::fabs(u[2]) <= t;
    case kTriangle: return u[0] >= -t && u[1] >= -t && u[0] <= o - u[1] && std::fabs(u[2]) <= t;
    case kQuadrangle:
      return u[0] >= -o && u[1] >= -o && u[0] <= o && u[1] <= o && std::fabs(u[2]) <= t;
    case kTetrahedron: return u[0] >= -t && u[1] >= -t && u[2] >= -t && u[0] <= o - u[1] - u[2];
    case kHexahedron:
      return u[0] >= -o && u[1] >= -o && u[2] >= -o && u[0] <= o && u[1] <= o && u[2] <= o;
    case kPrism: return u[2] <= o && u[2] >= -o && u[0] >= -t && u[1] >= -t && u[0] <= o - u[1];
    case kPyramid:
      return u[0] >= u[2] - o && u[0] <= o - u[2] && u[1] >= u[2] - o && u[1] <= o - u[2] &&
             u[2] >= -t && u[2] <= o;
    default: return false;
  }
}

}  // namespace

bool locate(const ElementGeometry& g, const double p[3], double uvw[3], double* N) {
  int nn = shapeNodes(g.shape, false), dim = shapeDim(g.shape);
  double dN[8][3], J[3][3];
  uvw[0] = uvw[1] = uvw[2] = 0;
  for (int iter = 1; iter < 20; ++iter) {
    shape(g.shape, uvw[0], uvw[1], uvw[2], N, dN);
    jacobian(g, nn, dN, J);
    completeJacobian(dim, J);
    double x[3] = {0, 0, 0};
    for (int i = 0; i < nn; ++i)
      x[0] += N[i] * g.x[i], x[1] += N[i] * g.y[i], x[2] += N[i] * g.z[i];
    // M's columns are the Jacobian's: p - x = M du.
    double M[3][3], r[3] = {p[0] - x[0], p[1] - x[1], p[2] - x[2]}, du[3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M[i][j] = J[j][i];
    if (dim == 0 || !solve3(M, r, du)) {
      for (int k = 0; k < 3; ++k) du[k] = dim == 0 ? r[k] : 0;
      if (dim == 0) {
        uvw[0] = du[0], uvw[1] = du[1], uvw[2] = du[2];
        break;
      }
    }
    for (int k = 0; k < 3; ++k) uvw[k] += du[k];
    if (std::sqrt(du[0] * du[0] + du[1] * du[1] + du[2] * du[2]) <= 1e-6) break;
  }
  shape(g.shape, uvw[0], uvw[1], uvw[2], N, dN);
  return inside(g.shape, uvw);
}

namespace {

// Gmsh's reference coordinates of node `node` of a first-order element (getNode).
void referenceNode(Shape s, int node, double uvw[3]) {
  static constexpr double kRefLine[2][3] = {{-1, 0, 0}, {1, 0, 0}};
  static constexpr double kRefTri[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  static constexpr double kRefQuad[4][3] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  static constexpr double kRefTet[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  static constexpr double kRefHex[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                           {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  static constexpr double kRefPri[6][3] = {{0, 0, -1}, {1, 0, -1}, {0, 1, -1},
                                           {0, 0, 1},  {1, 0, 1},  {0, 1, 1}};
  static constexpr double kRefPyr[5][3] = {
      {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1}};
  const double(*table)[3] = s == kLine          ? kRefLine
                            : s == kTriangle    ? kRefTri
                            : s == kQuadrangle  ? kRefQuad
                            : s == kTetrahedron ? kRefTet
                            : s == kHexahedron  ? kRefHex
                            : s == kPrism       ? kRefPri
                            : s == kPyramid     ? kRefPyr
                                                : nullptr;
  uvw[0] = uvw[1] = uvw[2] = 0;
  if (table && node < shapeNodes(s, false))
    for (int k = 0; k < 3; ++k) uvw[k] = table[node][k];
}

}  // namespace

void shapeFunctions(Shape s, const double uvw[3], double* N, double (*dN)[3]) {
  shape(s, uvw[0], uvw[1], uvw[2], N, dN);
}

bool nodeJacobian(const ElementGeometry& g, int node, double dN[8][3], double inv[3][3]) {
  int nn = shapeNodes(g.shape, false), dim = shapeDim(g.shape);
  double uvw[3], N[8], J[3][3];
  referenceNode(g.shape, node, uvw);
  shape(g.shape, uvw[0], uvw[1], uvw[2], N, dN);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) inv[i][j] = i == j ? 1 : 0;
  if (dim == 0) return true;
  jacobian(g, nn, dN, J);
  // The missing rows as Gmsh's: the normal (edge 01 x edge 02, not unit) of a surface
  // element; for a line, a normal in the plane of its two largest axes, then their cross.
  double a[3] = {g.x[1] - g.x[0], g.y[1] - g.y[0], g.z[1] - g.z[0]};
  if (dim == 2) {
    double b[3] = {g.x[2] - g.x[0], g.y[2] - g.y[0], g.z[2] - g.z[0]};
    cross(a, b, J[2]);
  } else if (dim == 1) {
    double ax = std::fabs(a[0]), ay = std::fabs(a[1]), az = std::fabs(a[2]);
    bool inXY = (ax >= ay && ax >= az) || (ay >= ax && ay >= az);
    J[1][0] = inXY ? a[1] : 0, J[1][1] = inXY ? -a[0] : a[2], J[1][2] = inXY ? 0 : -a[1];
    cross(a, J[1], J[2]);
  }
  double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
               J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
               J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
  if (det == 0) {
    for (int i = 0; i < 3; ++i) inv[i][0] = inv[i][1] = inv[i][2] = 0;
    return false;
  }
  // The adjugate over the determinant.
  double r = 1 / det;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      inv[i][j] = (J[r0][c0] * J[r1][c1] - J[r0][c1] * J[r1][c0]) * r;
    }
  return true;
}

double integrateScalar(const ElementGeometry& g, const double* val) {
  int dim = shapeDim(g.shape);
  return integrate(g, [&](const double* N, double J[3][3], int nn) {
    double v = 0, det = 1, n[3];
    for (int i = 0; i < nn; ++i) v += N[i] * val[i];
    if (dim == 1) det = std::sqrt(J[0][0] * J[0][0] + J[0][1] * J[0][1] + J[0][2] * J[0][2]);
    if (dim == 2) {
      cross(J[0], J[1], n);
      det = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    }
    if (dim == 3) {
      cross(J[1], J[2], n);
      det = std::fabs(J[0][0] * n[0] + J[0][1] * n[1] + J[0][2] * n[2]);
    }
    return v * det;
  });
}

double integrateVector(const ElementGeometry& g, const double* val) {
  if (g.shape != kLine && g.shape != kTriangle && g.shape != kQuadrangle) return 0;
  return integrate(g, [&](const double* N, double J[3][3], int nn) {
    double v[3] = {0, 0, 0}, t[3];
    for (int i = 0; i < nn; ++i)
      for (int k = 0; k < 3; ++k) v[k] += N[i] * val[3 * i + k];
    if (g.shape == kLine)
      for (int k = 0; k < 3; ++k) t[k] = J[0][k];
    else
      cross(J[0], J[1], t);  // |J0 x J1| dA = the area element, so v . n dA
    return v[0] * t[0] + v[1] * t[1] + v[2] * t[2];
  });
}

}  // namespace geovm::post
