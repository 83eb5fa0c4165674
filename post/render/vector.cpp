// Vector output (SVG, PDF, EPS): every face, segment and point becomes one Cairo path,
// drawn back to front (painter's order by mean depth). A face is one path, filled when
// faces are shown and stroked where its edges are; a quadrangle's two triangles (one
// group) are one path. What a z-buffer of the faces shows hidden is left out
// (Visibility, raster.cpp); faces that cross are not split yet: their order is that of
// their mean depths.
#include <algorithm>
#include <cmath>

#include "post/render/render_internal.h"

namespace geovm::post::render {
namespace {

struct Item {
  float key;
  int kind;  // 0 face (first triangle index), 1 segment, 2 point
  size_t index;
  int count;  // triangles in the face (1 or 2)
};

uint32_t average(const uint32_t* c) {
  return pack((red(c[0]) + red(c[1]) + red(c[2])) / 3,
              (green(c[0]) + green(c[1]) + green(c[2])) / 3,
              (blue(c[0]) + blue(c[1]) + blue(c[2])) / 3, alpha(c[0]));
}

// Draws face `it` (one triangle, or two of one group sharing their first corner).
void drawFace(cairo_t* cr, const Scene& scene, const Camera& cam, const RenderSettings& s,
              const Item& it) {
  const Tri& t = scene.tris[it.index];
  float q[4][3];
  int n = 3;
  for (int k = 0; k < 3; ++k) cam.project(t.p[k], q[k]);
  uint8_t edges = t.edges;  // bit k: edge (k, k+1) of the polygon
  if (it.count == 2) {
    const Tri& u = scene.tris[it.index + 1];
    cam.project(u.p[2], q[3]);
    n = 4;
    // First triangle (0 1 2), second (0 2 3): the outline's edges 0-1, 1-2, 2-3, 3-0.
    edges = uint8_t((t.edges & 3) | (u.edges & 6) << 1);
  }
  cairo_move_to(cr, q[0][0], q[0][1]);
  for (int k = 1; k < n; ++k) cairo_line_to(cr, q[k][0], q[k][1]);
  cairo_close_path(cr);
  if (t.filled) {
    uint32_t c = average(t.c);
    if (t.lit) {
      double nn[3];
      faceNormal(t, cam, nn);
      c = shade(c, nn, s.light);
    }
    setColor(cr, c);
    const int all = (1 << n) - 1;
    if ((edges & all) == all) {
      cairo_fill_preserve(cr);
      setColor(cr, t.edgeColor);
      cairo_stroke(cr);
      return;
    }
    // Without outline, a hairline of the fill colour hides the seams between faces.
    cairo_fill_preserve(cr);
    cairo_set_line_width(cr, 0.5);
    cairo_stroke(cr);
    cairo_set_line_width(cr, s.edgeWidth);
  } else if ((edges & ((1 << n) - 1)) == (1 << n) - 1) {
    setColor(cr, t.edgeColor);
    cairo_stroke(cr);
    return;
  } else {
    cairo_new_path(cr);
  }
  if (!edges) return;
  setColor(cr, t.edgeColor);
  for (int k = 0; k < n; ++k)
    if (edges >> k & 1) {
      cairo_move_to(cr, q[k][0], q[k][1]);
      cairo_line_to(cr, q[(k + 1) % n][0], q[(k + 1) % n][1]);
    }
  cairo_stroke(cr);
}

}  // namespace

void drawSorted(cairo_t* cr, const Scene& scene, const Camera& cam, const RenderSettings& s) {
  const Visibility seen(scene, cam);
  std::vector<Item> items;
  items.reserve(scene.tris.size() + scene.segs.size() + scene.dots.size());
  float zmin = 1e30f, zmax = -1e30f;
  for (size_t i = 0; i < scene.tris.size(); ++i) {
    const Tri& t = scene.tris[i];
    int count = 1;
    if (t.group >= 0 && i + 1 < scene.tris.size() && scene.tris[i + 1].group == t.group) count = 2;
    if (!seen.tri(i) && (count == 1 || !seen.tri(i + 1))) {
      i += size_t(count - 1);
      continue;
    }
    float key = 0;
    int corners = 0;
    for (int j = 0; j < count; ++j)
      for (int k = 0; k < 3; ++k, ++corners) {
        float q[3];
        cam.project(scene.tris[i + size_t(j)].p[k], q);
        key += q[2];
        zmin = std::min(zmin, q[2]), zmax = std::max(zmax, q[2]);
      }
    items.push_back({key / float(corners), 0, i, count});
    i += size_t(count - 1);
  }
  const float bias = zmax > zmin ? 2e-3f * (zmax - zmin) : 1e-6f;
  for (size_t i = 0; i < scene.segs.size(); ++i) {
    if (!seen.seg(i)) continue;
    float a[3], b[3];
    cam.project(scene.segs[i].p[0], a), cam.project(scene.segs[i].p[1], b);
    items.push_back({0.5f * (a[2] + b[2]) + 2 * bias, 1, i, 0});
  }
  for (size_t i = 0; i < scene.dots.size(); ++i) {
    if (!seen.dot(i)) continue;
    float a[3];
    cam.project(scene.dots[i].p, a);
    items.push_back({a[2] + 3 * bias, 2, i, 0});
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.key < b.key; });

  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_width(cr, s.edgeWidth);
  for (const Item& it : items) {
    if (it.kind == 0) {
      drawFace(cr, scene, cam, s, it);
    } else if (it.kind == 1) {
      const Seg& g = scene.segs[it.index];
      float a[3], b[3];
      cam.project(g.p[0], a), cam.project(g.p[1], b);
      cairo_set_line_width(cr, g.width);
      setColor(cr, g.c[0]);
      cairo_move_to(cr, a[0], a[1]);
      cairo_line_to(cr, b[0], b[1]);
      cairo_stroke(cr);
      cairo_set_line_width(cr, s.edgeWidth);
    } else {
      const Dot& d = scene.dots[it.index];
      float a[3];
      cam.project(d.p, a);
      setColor(cr, d.c);
      cairo_rectangle(cr, a[0] - d.size / 2, a[1] - d.size / 2, d.size, d.size);
      cairo_fill(cr);
    }
  }
}

}  // namespace geovm::post::render
