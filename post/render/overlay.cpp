// The 2D overlay drawn by Cairo over the 3D part: texts (Gmsh's nine alignments),
// colour bars with their values and title (as Gmsh's horizontal scales), histograms.
#include <algorithm>
#include <cmath>

#include "post/render/render_internal.h"

namespace geovm::post::render {
namespace {

void setFont(cairo_t* cr, double size) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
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

}  // namespace

void drawOverlay(cairo_t* cr, const Scene& scene, const Camera& cam, const RenderSettings& s) {
  for (const ColorBar& b : scene.bars) colorBar(cr, b);
  for (const Histogram& g : scene.histograms) histogram(cr, g);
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
