// The z-buffer rasteriser for raster output: triangles filled with flat (lit) or
// interpolated colours, then their edges, the segments and the points drawn on top with
// a small depth bias (Gmsh offsets its polygons behind their edges the same way).
#include <algorithm>
#include <cmath>
#include <limits>

#include "post/render/render.h"
#include "post/render/render_internal.h"

namespace geovm::post::render {
namespace {

// Cairo's pixel (opaque, so premultiplication changes nothing) from a packed colour.
inline uint32_t argb(uint32_t c) {
  return 0xff000000u | uint32_t(red(c)) << 16 | uint32_t(green(c)) << 8 | uint32_t(blue(c));
}

inline uint32_t mix(uint32_t a, uint32_t b, uint32_t c, float wa, float wb, float wc) {
  auto ch = [&](int sh) {
    float v = wa * float(a >> sh & 255) + wb * float(b >> sh & 255) + wc * float(c >> sh & 255);
    return uint32_t(std::clamp(int(v + 0.5f), 0, 255)) << sh;
  };
  return 0xff000000u | ch(16) | ch(8) | ch(0);
}

class ZBuffer {
 public:
  ZBuffer(Image& img) : img_(img), w_(img.width), h_(img.height) {
    depth_.assign(size_t(w_) * size_t(h_), -std::numeric_limits<float>::infinity());
  }

  // Fills triangle abc (pixels x, y and depth z), colours already in Cairo's layout.
  void triangle(const float* a, const float* b, const float* c, uint32_t ca, uint32_t cb,
                uint32_t cc) {
    float area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (area == 0 || !std::isfinite(area)) return;
    int x0 = std::max(0, int(std::floor(std::min({a[0], b[0], c[0]}))));
    int x1 = std::min(w_ - 1, int(std::ceil(std::max({a[0], b[0], c[0]}))));
    int y0 = std::max(0, int(std::floor(std::min({a[1], b[1], c[1]}))));
    int y1 = std::min(h_ - 1, int(std::ceil(std::max({a[1], b[1], c[1]}))));
    if (x0 > x1 || y0 > y1) return;
    const float inv = 1.f / area;
    const bool flat = ca == cb && cb == cc;
    // Barycentric weights of the pixel centre (x + 0.5, y + 0.5), stepped along x.
    auto edge = [](const float* p, const float* q, float x, float y) {
      return (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0]);
    };
    const float dwa = -(c[1] - b[1]) * inv, dwb = -(a[1] - c[1]) * inv;
    for (int y = y0; y <= y1; ++y) {
      float px = x0 + 0.5f, py = y + 0.5f;
      float wa = edge(b, c, px, py) * inv, wb = edge(c, a, px, py) * inv;
      float* zrow = &depth_[size_t(y) * size_t(w_)];
      uint32_t* crow = &img_.pixels[size_t(y) * size_t(w_)];
      for (int x = x0; x <= x1; ++x, wa += dwa, wb += dwb) {
        float wc = 1.f - wa - wb;
        if (wa < -1e-5f || wb < -1e-5f || wc < -1e-5f) continue;
        float z = wa * a[2] + wb * b[2] + wc * c[2];
        if (z < zrow[x]) continue;
        zrow[x] = z;
        crow[x] = flat ? ca : mix(ca, cb, cc, wa, wb, wc);
        if (ids_) (*ids_)[size_t(y) * size_t(w_) + size_t(x)] = id_;
      }
    }
  }

  // Records, for each pixel, the `id` of the triangle that wins it (visibility tests).
  void recordIds(std::vector<int>* ids) { ids_ = ids; }
  void setId(int id) { id_ = id; }
  std::vector<float> takeDepth() { return std::move(depth_); }
  // Whether a point (pixels, depth) is in front of what was drawn there.
  bool inFront(float x, float y, float z) const {
    int i = int(std::floor(x)), j = int(std::floor(y));
    if (i < 0 || j < 0 || i >= w_ || j >= h_) return false;
    return z >= depth_[size_t(j) * size_t(w_) + size_t(i)];
  }

  // A square brush of `width` pixels at (x, y), depth-tested.
  void plot(int x, int y, float z, uint32_t c, int width) {
    int lo = -(width - 1) / 2, hi = width / 2;
    for (int j = y + lo; j <= y + hi; ++j) {
      if (j < 0 || j >= h_) continue;
      for (int i = x + lo; i <= x + hi; ++i) {
        if (i < 0 || i >= w_) continue;
        size_t k = size_t(j) * size_t(w_) + size_t(i);
        if (z < depth_[k]) continue;
        depth_[k] = z, img_.pixels[k] = c;
      }
    }
  }

  // The segment ab (pixels and depth) by steps of one pixel along its longer side, a
  // width x width square at each step; a wide line steps by half its width (the squares
  // still overlap), so its cost grows as the width, not its square. `dotted`: one pixel
  // of four, as OpenGL's stipple 0x1111.
  void line(const float* a, const float* b, uint32_t ca, uint32_t cb, int width, float bias,
            bool dotted = false) {
    float dx = b[0] - a[0], dy = b[1] - a[1];
    if (!std::isfinite(dx) || !std::isfinite(dy)) return;
    // Cull lines entirely outside the picture.
    if (std::max(a[0], b[0]) < -width || std::min(a[0], b[0]) > w_ + width ||
        std::max(a[1], b[1]) < -width || std::min(a[1], b[1]) > h_ + width)
      return;
    // Clip to the picture (with a margin of the width), so that a segment running far
    // outside it costs its visible length only (Liang-Barsky on the parameter t).
    float t0 = 0, t1 = 1;
    const float lo[2] = {float(-width), float(-width)},
                hi[2] = {float(w_ + width), float(h_ + width)};
    const float d[2] = {dx, dy};
    for (int c = 0; c < 2; ++c) {
      if (d[c] == 0) continue;
      float ta = (lo[c] - a[c]) / d[c], tb = (hi[c] - a[c]) / d[c];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    }
    if (t0 > t1) return;
    float pa[3] = {a[0], a[1], a[2]}, pb[3] = {b[0], b[1], b[2]};
    if (t0 > 0 || t1 < 1) {
      for (int c = 0; c < 3; ++c) {
        const float e = b[c] - a[c];
        pa[c] = a[c] + t0 * e, pb[c] = a[c] + t1 * e;
      }
      if (ca != cb) {
        const uint32_t qa = mix(ca, cb, cb, 1 - t0, t0, 0), qb = mix(ca, cb, cb, 1 - t1, t1, 0);
        ca = qa, cb = qb;
      }
      a = pa, b = pb, dx = b[0] - a[0], dy = b[1] - a[1];
    }
    int n = int(std::ceil(std::max(std::fabs(dx), std::fabs(dy))));
    n = std::max(n, 1);
    const bool flat = ca == cb;
    const int stride = dotted ? 1 : std::max(1, width / 2);
    for (int k = 0; k <= n; k = k < n && k + stride > n ? n : k + stride) {
      if (dotted && k % 4) continue;
      float t = float(k) / float(n);
      int x = int(std::floor(a[0] + t * dx)), y = int(std::floor(a[1] + t * dy));
      float z = a[2] + t * (b[2] - a[2]) + bias;
      plot(x, y, z, flat ? ca : mix(ca, cb, cb, 1 - t, t, 0), width);
    }
  }

 private:
  Image& img_;
  int w_, h_;
  std::vector<float> depth_;
  std::vector<int>* ids_ = nullptr;
  int id_ = 0;
};

// A line width or point size in pixels, as OpenGL clamps glLineWidth/glPointSize to its
// range (1 to 255 with Mesa): `Mesh.LineWidth = 1e9;` drew squares of 1e9 pixels per
// plotted pixel before, and never finished.
int pixelWidth(double w) {
  if (!(w >= 1)) return 1;
  return int(std::lround(std::min(w, 255.0)));
}

}  // namespace

uint32_t shade(uint32_t c, const double* n, const Lighting& l) {
  double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len == 0 || l.count == 0) return c;
  double u[3] = {n[0] / len, n[1] / len, n[2] / len};
  if (l.twoSide && u[2] < 0) u[0] = -u[0], u[1] = -u[1], u[2] = -u[2];
  // OpenGL's default scene ambient (0.2) plus each light's ambient, diffuse, specular.
  double diff = 0.2, spec = 0;
  for (int i = 0; i < l.count; ++i) {
    const double* d = l.dir[i];
    double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (dl == 0) continue;
    double L[3] = {d[0] / dl, d[1] / dl, d[2] / dl};
    double nl = u[0] * L[0] + u[1] * L[1] + u[2] * L[2];
    diff += l.ambient;
    if (nl <= 0) continue;
    diff += l.diffuse * nl;
    double h[3] = {L[0], L[1], L[2] + 1};  // the viewer is at infinity along +z
    double hl = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    double nh = (u[0] * h[0] + u[1] * h[1] + u[2] * h[2]) / hl;
    if (nh > 0) spec += l.specular * l.shininess * std::pow(nh, l.exponent);
  }
  auto ch = [&](int v) { return std::clamp(int(v * diff + 255 * spec + 0.5), 0, 255); };
  return pack(ch(red(c)), ch(green(c)), ch(blue(c)), alpha(c));
}

Visibility::Visibility(const Scene& scene, const Camera& cam) {
  tris_.assign(scene.tris.size(), 0);
  segs_.assign(scene.segs.size(), 1);
  dots_.assign(scene.dots.size(), 1);
  bool anyFilled = false;
  for (const Tri& t : scene.tris) anyFilled = anyFilled || t.filled;
  if (!anyFilled) {  // nothing hides anything
    std::fill(tris_.begin(), tris_.end(), 1);
    return;
  }
  Image img;
  img.width = cam.width(), img.height = cam.height();
  img.pixels.resize(size_t(img.width) * size_t(img.height));
  ZBuffer zb(img);
  std::vector<int> ids(img.pixels.size(), -1);
  zb.recordIds(&ids);
  float zmin = std::numeric_limits<float>::infinity(), zmax = -zmin;
  for (size_t i = 0; i < scene.tris.size(); ++i) {
    const Tri& t = scene.tris[i];
    float q[3][3];
    for (int k = 0; k < 3; ++k) {
      cam.project(t.p[k], q[k]);
      zmin = std::min(zmin, q[k][2]), zmax = std::max(zmax, q[k][2]);
    }
    if (!t.filled) {
      tris_[i] = 1;  // outlines only: kept (Gmsh draws every edge)
      continue;
    }
    zb.setId(int(i));
    zb.triangle(q[0], q[1], q[2], 0, 0, 0);
    // A face thinner than a pixel may win none: its corners decide then.
  }
  for (int id : ids)
    if (id >= 0) tris_[size_t(id)] = 1;
  const float bias = zmax > zmin ? 4e-3f * (zmax - zmin) : 1e-6f;
  // Segments and points: kept when a sample is in front of the faces.
  for (size_t i = 0; i < scene.segs.size(); ++i) {
    float a[3], b[3];
    cam.project(scene.segs[i].p[0], a), cam.project(scene.segs[i].p[1], b);
    bool seen = false;
    for (int k = 0; k <= 8 && !seen; ++k) {
      float t = k / 8.f;
      seen = zb.inFront(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
                        a[2] + t * (b[2] - a[2]) + bias);
    }
    segs_[i] = seen;
  }
  for (size_t i = 0; i < scene.dots.size(); ++i) {
    float a[3];
    cam.project(scene.dots[i].p, a);
    dots_[i] = zb.inFront(a[0], a[1], a[2] + bias);
  }
  depth_ = zb.takeDepth();
  w_ = img.width, h_ = img.height, bias_ = bias;
}

bool Visibility::inFront(float x, float y, float z) const {
  int i = int(std::floor(x)), j = int(std::floor(y));
  if (i < 0 || j < 0 || i >= w_ || j >= h_) return true;  // off the picture: Cairo clips it
  return z + bias_ >= depth_[size_t(j) * size_t(w_) + size_t(i)];
}

std::vector<std::pair<float, float>> Visibility::visibleRuns(const float* a, const float* b) const {
  if (depth_.empty()) return {{0.f, 1.f}};
  const int n = std::clamp(int(std::max(std::fabs(b[0] - a[0]), std::fabs(b[1] - a[1]))), 1, 4096);
  std::vector<std::pair<float, float>> runs;
  float start = -1;
  for (int k = 0; k <= n; ++k) {
    float t = float(k) / float(n);
    bool in = inFront(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]));
    if (in && start < 0) start = t;
    if (!in && start >= 0) runs.push_back({start, float(k - 1) / float(n)}), start = -1;
  }
  if (start >= 0) runs.push_back({start, 1.f});
  return runs;
}

Image rasterize(const Scene& scene, const Camera& cam, const RenderSettings& s) {
  Image img;
  img.width = cam.width(), img.height = cam.height();
  img.pixels.resize(size_t(img.width) * size_t(img.height));
  fillBackground(img, s);
  ZBuffer zb(img);

  // Depth bias for what lies on the faces: a small fraction of the scene's depth.
  float zmin = std::numeric_limits<float>::infinity(), zmax = -zmin;
  std::vector<float> proj(scene.tris.size() * 9);
  for (size_t i = 0; i < scene.tris.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      float* q = &proj[9 * i + 3 * size_t(k)];
      cam.project(scene.tris[i].p[k], q);
      zmin = std::min(zmin, q[2]), zmax = std::max(zmax, q[2]);
    }
  const float bias = zmax > zmin ? 2e-3f * (zmax - zmin) : 1e-6f;

  for (size_t i = 0; i < scene.tris.size(); ++i) {
    const Tri& t = scene.tris[i];
    if (!t.filled) continue;
    const float* q = &proj[9 * i];
    uint32_t c[3] = {t.c[0], t.c[1], t.c[2]};
    if (t.lit) {
      double n[3];
      faceNormal(t, cam, n);
      for (int k = 0; k < 3; ++k) c[k] = shade(c[k], n, s.light);
    }
    zb.triangle(q, q + 3, q + 6, argb(c[0]), argb(c[1]), argb(c[2]));
  }
  const int ew = pixelWidth(s.edgeWidth);
  for (size_t i = 0; i < scene.tris.size(); ++i) {
    const Tri& t = scene.tris[i];
    if (!t.edges) continue;
    const float* q = &proj[9 * i];
    uint32_t ec = argb(t.edgeColor);
    for (int k = 0; k < 3; ++k)
      if (t.edges >> k & 1) zb.line(q + 3 * k, q + 3 * ((k + 1) % 3), ec, ec, ew, bias);
  }
  for (const Seg& g : scene.segs) {
    float a[3], b[3];
    cam.project(g.p[0], a), cam.project(g.p[1], b);
    zb.line(a, b, argb(g.c[0]), argb(g.c[1]), pixelWidth(g.width), 2 * bias, g.dotted);
  }
  for (const Dot& d : scene.dots) {
    float a[3];
    cam.project(d.p, a);
    zb.plot(int(std::floor(a[0])), int(std::floor(a[1])), a[2] + 3 * bias, argb(d.c),
            pixelWidth(d.size));
  }
  return img;
}

}  // namespace geovm::post::render
