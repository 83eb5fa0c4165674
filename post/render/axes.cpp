// Gmsh's axes, boxes, grids and ruler (see axes.h), as segments and labels of a scene.
// Tic labels are placed as Gmsh places them: beside the tic's end, centred when the tic
// is (nearly) vertical or horizontal on screen, else pushed to the side the tic points.
#include "post/render/axes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace geovm::post::render {

namespace {

// Normalises v in place; returns its former length.
double normalise(double* v) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (l > 0)
    for (int i = 0; i < 3; ++i) v[i] /= l;
  return l;
}

std::string formatted(const std::string& format, double v) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format.c_str(), v);
  return buf;
}

class AxesBuilder {
 public:
  AxesBuilder(Scene& sc, const Camera& cam, const AxesSettings& a)
      : sc_(sc), cam_(cam), a_(a), pixel_(cam.pixelSize()) {}

  void line(const double* p, const double* q, uint32_t c, float width, bool dotted) {
    Seg s;
    for (int i = 0; i < 3; ++i) s.p[0][i] = float(p[i]), s.p[1][i] = float(q[i]);
    s.c[0] = s.c[1] = c;
    s.width = width;
    s.dotted = dotted;
    sc_.segs.push_back(s);
  }

  void worldText(const std::string& text, const double* p) {
    if (text.empty()) return;
    Label l;
    l.text = text;
    l.world = true;
    for (int i = 0; i < 3; ++i) l.p[i] = float(p[i]);
    l.color = a_.color;
    l.size = a_.fontSize;
    sc_.labels.push_back(l);
  }

  // Gmsh's drawTics: n tic marks along p1 -> p2 pointing along perp, their values from
  // v1 to v2 (component comp; comp < 0: the ruler's length from 0), the label at the
  // end. Returns the number of tics drawn (0 for none).
  int tics(int comp, double n, const std::string& format, const std::string& label,
           const double* p1, const double* p2, double* perp, const double* v1, const double* v2) {
    double t[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
    double vt[3] = {v2[0] - v1[0], v2[1] - v1[1], v2[2] - v1[2]};
    const double l = normalise(t), vl = normalise(vt);
    const double w = 10 * pixel_, w2 = 1.25 * w;  // tics 10 pixels long, labels beyond
    const double end[3] = {p2[0] + t[0] * w2, p2[1] + t[1] * w2, p2[2] + t[2] * w2};
    worldText(label, end);
    if (n < 2.) return 0;
    if (format.empty()) return int(n);
    if (normalise(perp) == 0) {
      if (comp == 0) perp[1] = -1;
      if (comp == 1) perp[0] = -1;
      if (comp == 2) perp[0] = 1;
    }
    // fewer tics when their widest label would not fit on the axis's screen length
    double a[3], b[3];
    cam_.project(p1, a[0], a[1], a[2]);
    cam_.project(p2, b[0], b[1], b[2]);
    const double screen = std::hypot(b[0] - a[0], b[1] - a[1]);
    const double widest = textWidth(formatted(format, -M_PI * 1.e4), a_.fontSize);
    if ((n - 1) * widest > screen) n = int(screen / widest) + 1;
    if (n <= 1) {
      if (comp >= 0) return 0;
      n = 2;  // a ruler keeps its two ends
    }
    const int count = int(n);
    const double step = l / (n - 1), vstep = vl / (n - 1), height = textHeight(a_.fontSize);
    for (int i = 0; i < count; ++i) {
      const double d = i * step, vd = i * vstep;
      double p[3], q[3], r[3];
      for (int k = 0; k < 3; ++k) {
        p[k] = p1[k] + t[k] * d;
        q[k] = p[k] + perp[k] * w;
        r[k] = p[k] + perp[k] * w2;
      }
      line(p, q, a_.color, a_.lineWidth, false);
      const std::string text = formatted(format, comp < 0 ? vd : v1[comp] + vt[comp] * vd);
      double wp[3], wr[3];
      cam_.project(p, wp[0], wp[1], wp[2]);
      cam_.project(r, wr[0], wr[1], wr[2]);
      const double width = textWidth(text, a_.fontSize);
      if (std::fabs(wr[0] - wp[0]) < 2.)
        wr[0] -= width / 2;
      else if (wr[0] < wp[0])
        wr[0] -= width;
      if (std::fabs(wr[1] - wp[1]) < 2.)
        wr[1] += height / 3;  // pixels grow downwards
      else if (wr[1] > wp[1])
        wr[1] += height;
      Label lb;
      lb.text = text;
      lb.x = wr[0], lb.y = wr[1];
      lb.color = a_.color;
      lb.size = a_.fontSize;
      sc_.labels.push_back(lb);
    }
    return count;
  }

  // Gmsh's drawAxis: a line, or (Mikado) bands alternating the axes' colour and white.
  void axis(double x0, double y0, double z0, double x1, double y1, double z1, int ntics) {
    const double p[3] = {x0, y0, z0}, q[3] = {x1, y1, z1};
    if (!a_.mikado) {
      line(p, q, a_.color, a_.lineWidth, false);
      return;
    }
    const int bands = std::max(1, (ntics - 1) * a_.mikado);
    for (int i = 1; i <= bands; ++i) {
      double s[3], e[3];
      for (int k = 0; k < 3; ++k) {
        s[k] = p[k] + (q[k] - p[k]) * (i - 1) / bands;
        e[k] = p[k] + (q[k] - p[k]) * i / bands;
      }
      line(s, e, i % 2 ? a_.color : pack(255, 255, 255), 3.5f, false);
    }
  }

  // Gmsh's drawGridStipple: dotted lines across the face spanned by p1 -> p2 (n1 tics)
  // and p1 -> p3 (n2 tics), between the tics (not on the face's edges).
  void grid(int n1, int n2, const double* p1, const double* p2, const double* p3) {
    double t1[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
    double t2[3] = {p3[0] - p1[0], p3[1] - p1[1], p3[2] - p1[2]};
    const double l1 = normalise(t1), l2 = normalise(t2);
    auto lines = [&](int n, const double* ta, double la, const double* tb, double lb) {
      for (int i = 1; i < n - 1; ++i) {
        const double d = double(i) / double(n - 1) * la;
        double a[3], b[3];
        for (int k = 0; k < 3; ++k) {
          a[k] = p1[k] + ta[k] * d;
          b[k] = a[k] + tb[k] * lb;
        }
        line(a, b, a_.color, a_.lineWidth, true);
      }
    };
    lines(n1, t1, l1, t2, l2);
    lines(n2, t2, l2, t1, l1);
  }

  void ruler(const double* bb, const double* vb) {
    const double o[3] = {bb[0], bb[2], bb[4]}, end[3] = {bb[1], bb[3], bb[5]};
    const double vo[3] = {vb[0], vb[2], vb[4]}, vend[3] = {vb[1], vb[3], vb[5]};
    const double dir[3] = {end[0] - o[0], end[1] - o[1], end[2] - o[2]};
    const double ax = std::fabs(dir[0]), ay = std::fabs(dir[1]), az = std::fabs(dir[2]);
    double perp[3] = {0, dir[2], -dir[1]};
    if ((ax >= ay && ax >= az) || (ay >= ax && ay >= az))
      perp[0] = dir[1], perp[1] = -dir[0], perp[2] = 0;
    tics(-1, a_.tics[0], a_.format[0], a_.label[0], o, end, perp, vo, vend);
    axis(o[0], o[1], o[2], end[0], end[1], end[2], int(a_.tics[0]));
  }

  void build() {
    const double* bb = a_.box;
    const double* vb = a_.values;
    if (a_.mode < 1 || (bb[0] == bb[1] && bb[2] == bb[3] && bb[4] == bb[5])) return;
    if (a_.mode == 5) return ruler(bb, vb);
    const double x0 = bb[0], x1 = bb[1], y0 = bb[2], y1 = bb[3], z0 = bb[4], z1 = bb[5];
    const double o[3] = {x0, y0, z0}, vo[3] = {vb[0], vb[2], vb[4]};
    const double xx[3] = {x1, y0, z0}, yy[3] = {x0, y1, z0}, zz[3] = {x0, y0, z1};
    const double vx[3] = {vb[1], vb[2], vb[4]}, vy[3] = {vb[0], vb[3], vb[4]},
                 vz[3] = {vb[0], vb[2], vb[5]};
    double dx[3] = {0., y0 != y1 ? -1. : 0., z0 != z1 ? -1. : 0.};
    double dy[3] = {x0 != x1 ? -1. : 0., 0., z0 != z1 ? -1. : 0.};
    double dz[3] = {x0 != x1 ? -1. : 0., y0 != y1 ? -1. : 0., 0.};
    const int nx = x0 != x1 ? tics(0, a_.tics[0], a_.format[0], a_.label[0], o, xx, dx, vo, vx) : 0;
    const int ny = y0 != y1 ? tics(1, a_.tics[1], a_.format[1], a_.label[1], o, yy, dy, vo, vy) : 0;
    const int nz = z0 != z1 ? tics(2, a_.tics[2], a_.format[2], a_.label[2], o, zz, dz, vo, vz) : 0;
    axis(x0, y0, z0, x1, y0, z0, nx);
    axis(x0, y0, z0, x0, y1, z0, ny);
    axis(x0, y0, z0, x0, y0, z1, nz);
    if (a_.mode > 1) {  // the open box
      axis(x0, y1, z0, x1, y1, z0, nx);
      axis(x1, y0, z0, x1, y1, z0, ny);
      axis(x1, y0, z0, x1, y0, z1, nz);
      axis(x0, y0, z1, x1, y0, z1, nx);
      axis(x0, y0, z1, x0, y1, z1, ny);
      axis(x0, y1, z0, x0, y1, z1, nz);
    }
    if (a_.mode == 2 || a_.mode == 3) {  // closed
      axis(x0, y1, z1, x1, y1, z1, nx);
      axis(x1, y0, z1, x1, y1, z1, ny);
      axis(x1, y1, z0, x1, y1, z1, nz);
    }
    if (a_.mode > 2) {
      grid(nx, ny, o, xx, yy);
      grid(ny, nz, o, yy, zz);
      grid(nx, nz, o, xx, zz);
    }
    if (a_.mode == 3) {  // the three far faces too
      const double far[3] = {x1, y1, z1}, xy[3] = {x1, y1, z0}, yz[3] = {x0, y1, z1},
                   xz[3] = {x1, y0, z1};
      if (z0 != z1) grid(nx, ny, far, yz, xz);
      if (x0 != x1) grid(ny, nz, far, xz, xy);
      if (y0 != y1) grid(nx, nz, far, yz, xy);
    }
  }

 private:
  Scene& sc_;
  const Camera& cam_;
  const AxesSettings& a_;
  double pixel_;
};

}  // namespace

void addAxes(Scene& scene, const Camera& cam, const AxesSettings& a) {
  AxesBuilder(scene, cam, a).build();
}

}  // namespace geovm::post::render
