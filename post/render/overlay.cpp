// The 2D overlay drawn by Cairo over the 3D part: texts (Gmsh's nine alignments),
// colour bars with their values and title (as Gmsh's horizontal scales), histograms.
#include <algorithm>
#include <cmath>

#include "post/render/axes.h"
#include "post/render/render_internal.h"

namespace geovm::post::render {
namespace {

// Gmsh's General.GraphicsFont, Helvetica: fontconfig gives a font of its metrics (Nimbus
// Sans, Debian's fonts-urw-base35) or, where none is installed, the sans-serif font.
void setFont(cairo_t* cr, double size) {
  cairo_select_font_face(cr, "Helvetica", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

// Text with Gmsh's alignment codes: 0-2 bottom (left, centre, right), 3-5 top, 6-8
// centred vertically; (x, y) in pixels from the top-left corner.
void text(cairo_t* cr, const std::string& s, double x, double y, int align, double size) {
  if (s.empty()) return;
  setFont(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_font_extents_t f;
  cairo_font_extents(cr, &f);
  const int h = align % 3, v = align / 3;
  if (h == 1) x -= e.x_advance / 2;
  if (h == 2) x -= e.x_advance;
  if (v == 1) y += f.ascent;
  if (v == 2) y += f.ascent / 2;
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
  cairo_new_path(cr);
}

void colorBar(cairo_t* cr, const ColorBar& b) {
  const size_t n = b.colors.size();
  if (n == 0) return;
  // Bands side by side (one per colour); a continuous bar has many thin bands, drawn
  // without antialiasing so that they leave no seams.
  cairo_save(cr);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  for (size_t i = 0; i < n; ++i) {
    double t0 = double(i) / double(n), t1 = double(i + 1) / double(n);
    setColor(cr, b.colors[i] | 0xff000000u);
    if (b.horizontal)
      cairo_rectangle(cr, b.x + t0 * b.w, b.y, (t1 - t0) * b.w + 0.5, b.h);
    else
      cairo_rectangle(cr, b.x, b.y + (1 - t1) * b.h, b.w, (t1 - t0) * b.h + 0.5);
    cairo_fill(cr);
  }
  cairo_restore(cr);
  setColor(cr, b.textColor);
  const double size = 15, tic = 10;
  for (const auto& [pos, label] : b.ticks) {
    if (b.horizontal)
      text(cr, label, b.x + pos * b.w, b.y - tic, 1, size);
    else
      text(cr, label, b.x + b.w + tic, b.y + (1 - pos) * b.h, 6, size);
  }
  if (b.horizontal)
    text(cr, b.title, b.x + b.w / 2, b.y - tic - 1.4 * size * 1.2, 1, 18);
  else
    text(cr, b.title, b.x, b.y - 2 * size * 1.2, 0, 18);
}

void histogram(cairo_t* cr, const Histogram& g) {
  const size_t n = g.counts.size();
  if (n == 0) return;
  double top = *std::max_element(g.counts.begin(), g.counts.end());
  if (top <= 0) top = 1;
  const double bw = g.w / double(n);
  for (size_t i = 0; i < n; ++i) {
    double h = g.counts[i] / top * g.h;
    setColor(cr, i < g.colors.size() ? g.colors[i] | 0xff000000u : g.textColor);
    cairo_rectangle(cr, g.x + double(i) * bw, g.y + g.h - h, bw * 0.9, h);
    cairo_fill(cr);
  }
  setColor(cr, g.textColor);
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, g.x, g.y);
  cairo_line_to(cr, g.x, g.y + g.h);
  cairo_line_to(cr, g.x + g.w, g.y + g.h);
  cairo_stroke(cr);
  char lo[32], hi[32];
  std::snprintf(lo, sizeof lo, "%g", g.lo);
  std::snprintf(hi, sizeof hi, "%g", g.hi);
  text(cr, lo, g.x, g.y + g.h + 4, 3, 13);
  text(cr, hi, g.x + g.w, g.y + g.h + 4, 5, 13);
  text(cr, g.title, g.x + g.w / 2, g.y - 6, 1, 15);
}

std::string formatted(const std::string& f, double v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f.c_str(), v);
  return buf;
}

// Gmsh's 2D graph: the frame, `tics` values on each axis, the curve and its points.
void plot(cairo_t* cr, const Plot2d& p) {
  setColor(cr, p.textColor);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, p.x + 0.5, p.y + 0.5, p.w, p.h);
  cairo_stroke(cr);
  const int n = std::max(2, p.tics);
  for (int i = 0; i < n; ++i) {
    double t = double(i) / (n - 1);
    double xv = p.xmin + t * (p.xmax - p.xmin), yv = p.ymin + t * (p.ymax - p.ymin);
    double px = p.x + t * p.w, py = p.y + p.h - t * p.h;
    cairo_move_to(cr, px, p.y + p.h), cairo_line_to(cr, px, p.y + p.h - 5);
    cairo_move_to(cr, p.x, py), cairo_line_to(cr, p.x + 5, py);
    cairo_stroke(cr);
    text(cr, formatted(p.xformat, xv), px, p.y + p.h + 5, 4, 15);
    text(cr, formatted(p.format, yv), p.x - 5, py, 8, 15);
  }
  text(cr, p.title, p.x + p.w / 2, p.y - 5, 1, 15);
  auto at = [&](size_t i, double& x, double& y) {
    x = p.x + (p.xmax > p.xmin ? (p.xs[i] - p.xmin) / (p.xmax - p.xmin) : 0.5) * p.w;
    y = p.y + p.h - (p.ymax > p.ymin ? (p.ys[i] - p.ymin) / (p.ymax - p.ymin) : 0.5) * p.h;
  };
  cairo_set_line_width(cr, 1.5);
  for (size_t i = 0; i + 1 < p.xs.size(); ++i) {
    double x0, y0, x1, y1;
    at(i, x0, y0), at(i + 1, x1, y1);
    setColor(cr, p.colors[i]);
    cairo_move_to(cr, x0, y0), cairo_line_to(cr, x1, y1);
    cairo_stroke(cr);
  }
  for (size_t i = 0; i < p.xs.size(); ++i) {
    double x, y;
    at(i, x, y);
    setColor(cr, p.colors[i]);
    cairo_rectangle(cr, x - 1.5, y - 1.5, 3, 3);
    cairo_fill(cr);
  }
}

// Gmsh's small axes: three lines from the anchor along the screen images of x, y, z.
void smallAxes(cairo_t* cr, const Camera& cam, const RenderSettings& s) {
  double cx = s.smallAxesX, cy = s.smallAxesY;
  cx = cx < 0 ? cam.width() + cx : cx > 99999 ? cam.width() / 2. : cx;
  cy = cy < 0 ? cam.height() + cy : cy > 99999 ? cam.height() / 2. : cy;
  const double l = s.smallAxesSize, o = 15 / 5.;
  static const char* const names[3] = {"X", "Y", "Z"};
  setColor(cr, s.smallAxesColor);
  cairo_set_line_width(cr, s.lineWidth);
  for (int i = 0; i < 3; ++i) {
    double ax, ay;
    cam.axis(i, ax, ay);
    cairo_move_to(cr, cx, cy);
    cairo_line_to(cr, cx + l * ax, cy - l * ay);
    cairo_stroke(cr);
    text(cr, names[i], cx + l * ax + o, cy - l * ay - o, 0, 15);
  }
}

}  // namespace

// Text measures on a scratch surface, in the overlay's font.
double textWidth(const std::string& text, double size) {
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surf);
  setFont(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_destroy(cr);
  cairo_surface_destroy(surf);
  return e.x_advance;
}

double textHeight(double size) {
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surf);
  setFont(cr, size);
  cairo_font_extents_t f;
  cairo_font_extents(cr, &f);
  cairo_destroy(cr);
  cairo_surface_destroy(surf);
  return f.ascent + f.descent;
}

void drawOverlay(cairo_t* cr, const Scene& scene, const Camera& cam, const RenderSettings& s) {
  if (s.smallAxes) smallAxes(cr, cam, s);
  for (const ColorBar& b : scene.bars) colorBar(cr, b);
  for (const Histogram& g : scene.histograms) histogram(cr, g);
  for (const Plot2d& p : scene.plots) plot(cr, p);
  for (const Label& l : scene.labels) {
    double x = l.x, y = l.y;
    if (l.world) {
      double p[3] = {l.p[0], l.p[1], l.p[2]}, z;
      cam.project(p, x, y, z);
    }
    setColor(cr, l.color);
    text(cr, l.text, x, y, l.align, l.size);
  }
}

}  // namespace geovm::post::render
