// The camera (camera.h): the model-to-eye transform and the orthographic fit of the
// bounding box, following Gmsh 4.8's order of operations (scale, translation, rotation
// about the centre of gravity).
#include "post/render/camera.h"

#include <algorithm>
#include <cmath>

namespace geovm::post::render {
namespace {

// The rotation of unit quaternion q (x, y, z, w), as rows.
void quaternionMatrix(const double* q, double r[3][3]) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  r[0][0] = 1 - 2 * (y * y + z * z), r[1][0] = 2 * (x * y - z * w), r[2][0] = 2 * (z * x + y * w);
  r[0][1] = 2 * (x * y + z * w), r[1][1] = 1 - 2 * (z * z + x * x), r[2][1] = 2 * (y * z - x * w);
  r[0][2] = 2 * (z * x - y * w), r[1][2] = 2 * (y * z + x * w), r[2][2] = 1 - 2 * (y * y + x * x);
}

// The rotation of Euler angles (degrees): about x, then y, then z, as Gmsh composes them.
void eulerMatrix(const double* deg, double r[3][3]) {
  const double k = M_PI / 180.;
  const double A = std::cos(deg[0] * k), B = std::sin(deg[0] * k);
  const double C = std::cos(deg[1] * k), D = std::sin(deg[1] * k);
  const double E = std::cos(deg[2] * k), F = std::sin(deg[2] * k);
  r[0][0] = C * E, r[0][1] = -C * F, r[0][2] = D;
  r[1][0] = B * D * E + A * F, r[1][1] = -B * D * F + A * E, r[1][2] = -B * C;
  r[2][0] = -A * D * E + B * F, r[2][1] = A * D * F + B * E, r[2][2] = A * C;
}

// Widens a box flat in one or more directions so that it can be framed (Gmsh's rule).
void widenFlatBox(double* mn, double* mx, double tol) {
  double r[3] = {mx[0] - mn[0], mx[1] - mn[1], mx[2] - mn[2]};
  bool f0 = r[0] < tol, f1 = r[1] < tol, f2 = r[2] < tol;
  auto grow = [&](int i, double by) { mn[i] -= by, mx[i] += by; };
  if (f0 && f1 && f2) {
    grow(0, 1), grow(1, 1);
  } else if (f0 && f1) {
    grow(0, r[2]), grow(1, r[2]);
  } else if (f0 && f2) {
    grow(0, r[1]);
  } else if (f1 && f2) {
    grow(1, r[0]);
  } else if (f0) {
    grow(0, std::hypot(r[1], r[2]));
  } else if (f1) {
    grow(1, std::hypot(r[0], r[2]));
  }
}

}  // namespace

Camera::Camera(const CameraSettings& s) : w_(std::max(1, s.width)), h_(std::max(1, s.height)) {
  double mn[3], mx[3], cg[3];
  for (int i = 0; i < 3; ++i) mn[i] = s.min[i], mx[i] = s.max[i];
  widenFlatBox(mn, mx, s.tolerance);
  for (int i = 0; i < 3; ++i) cg[i] = 0.5 * (mn[i] + mx[i]);

  // The window in eye coordinates: the box's x/y extent, with the picture's aspect.
  const double va = double(h_) / w_, wa = (mx[1] - mn[1]) / (mx[0] - mn[0]);
  double x0, x1, y0, y1;
  if (va > wa) {
    x0 = mn[0], x1 = mx[0];
    y0 = 0.5 * (mn[1] + mx[1] - va * (mx[0] - mn[0]));
    y1 = 0.5 * (mn[1] + mx[1] + va * (mx[0] - mn[0]));
  } else {
    x0 = 0.5 * (mn[0] + mx[0] - (mx[1] - mn[1]) / va);
    x1 = 0.5 * (mn[0] + mx[0] + (mx[1] - mn[1]) / va);
    y0 = mn[1], y1 = mx[1];
  }
  const double bx = s.borderFactor * (x1 - x0), by = s.borderFactor * (y1 - y0);
  x0 -= bx + cg[0], x1 += bx - cg[0], y0 -= by + cg[1], y1 += by - cg[1];
  vx0_ = x0, vy0_ = y1;
  sx_ = w_ / (x1 - x0), sy_ = h_ / (y1 - y0);
  px_ = (x1 - x0) / w_;

  if (!s.orthographic) {
    // Gmsh's frustum: the near plane at 0.75 ClipFactor zmax (zmax at least the box's
    // diagonal), the model recentred on its centre of gravity.
    double zmax = std::max(std::fabs(mn[2]), std::fabs(mx[2]));
    zmax = std::max(
        zmax, std::sqrt((mx[0] - mn[0]) * (mx[0] - mn[0]) + (mx[1] - mn[1]) * (mx[1] - mn[1]) +
                        (mx[2] - mn[2]) * (mx[2] - mn[2])));
    persp_ = true, near_ = 0.75 * s.clipFactor * zmax, cg_[0] = cg[0], cg_[1] = cg[1];
  }
  if (s.trackball)
    quaternionMatrix(s.quaternion, rot_);
  else
    eulerMatrix(s.rotation, rot_);
  // eye = S (t + R (p - c)): c the rotation centre (Gmsh moves by -cg, then back to c).
  const double* c = s.rotationCenterCg ? cg : s.rotationCenter;
  for (int i = 0; i < 3; ++i) {
    double off = s.translation[i] - (s.rotationCenterCg ? 0. : cg[i] - c[i]);
    for (int j = 0; j < 3; ++j) {
      m_[i][j] = s.scale[i] * rot_[i][j];
      off -= rot_[i][j] * c[j];
    }
    m_[i][3] = s.scale[i] * off;
  }
}

void Camera::project(const double* p, double& x, double& y, double& z) const {
  double e[3];
  for (int i = 0; i < 3; ++i) e[i] = m_[i][0] * p[0] + m_[i][1] * p[1] + m_[i][2] * p[2] + m_[i][3];
  if (persp_ && near_ - e[2] > 0) {
    const double f = near_ / (near_ - e[2]);
    e[0] = (e[0] - cg_[0]) * f + cg_[0], e[1] = (e[1] - cg_[1]) * f + cg_[1];
  }
  x = (e[0] - vx0_) * sx_;
  y = (vy0_ - e[1]) * sy_;
  z = e[2];
}

void Camera::project(const float* p, float out[3]) const {
  double d[3] = {p[0], p[1], p[2]}, x, y, z;
  project(d, x, y, z);
  out[0] = float(x), out[1] = float(y), out[2] = float(z);
}

void Camera::rotate(const double* v, double* out) const {
  for (int i = 0; i < 3; ++i) out[i] = m_[i][0] * v[0] + m_[i][1] * v[1] + m_[i][2] * v[2];
}

}  // namespace geovm::post::render
