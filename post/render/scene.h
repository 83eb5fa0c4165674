// What a picture is made of, independent of where it came from (mesh, geometry, views)
// and of how it is drawn (z-buffer for PNG, sorted polygons for SVG/PDF/EPS): 3D
// triangles, line segments and points in model coordinates with packed colours, and a
// 2D overlay (texts, colour bars) in pixels from the top-left corner.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace geovm::post::render {

// Colours are packed as Gmsh packs them: r | g << 8 | b << 16 | a << 24.
inline uint32_t pack(int r, int g, int b, int a = 255) {
  return uint32_t(r) | uint32_t(g) << 8 | uint32_t(b) << 16 | uint32_t(a) << 24;
}
inline int red(uint32_t c) { return int(c & 255); }
inline int green(uint32_t c) { return int(c >> 8 & 255); }
inline int blue(uint32_t c) { return int(c >> 16 & 255); }
inline int alpha(uint32_t c) { return int(c >> 24 & 255); }

// A triangle: corners, a colour per corner (equal for flat colouring) and whether the
// lights shade it. `group` ties the triangles of one polygon (a quadrangle's two
// halves) so vector output draws them as one path; -1 for a triangle alone.
struct Tri {
  float p[3][3];
  uint32_t c[3];
  bool lit = true;
  bool filled = true;  // false: only its edges are drawn
  int group = -1;
  // Edges to stroke on top (vector output: with the face path), bit i: edge (i, i+1).
  uint8_t edges = 0;
  uint32_t edgeColor = 0;
};

struct Seg {
  float p[2][3];
  uint32_t c[2];
  float width = 1;
  bool dotted = false;  // Gmsh's grid stipple (0x1111: one pixel of four)
};

struct Dot {
  float p[3];
  uint32_t c;
  float size = 3;
};

// Text anchored at a pixel (x from the left, y from the top) or at a model point.
struct Label {
  std::string text;
  double x = 0, y = 0;
  float p[3] = {0, 0, 0};
  bool world = false;  // p is a model point projected by the camera
  uint32_t color = 0xff000000u;
  double size = 15;
  int align = 0;  // Gmsh's 2D text alignment: 0 left, 1 centre, 2 right (bottom line)
};

// A colour bar: the value range, the colours from min to max, the labels under it.
struct ColorBar {
  double x = 0, y = 0, w = 0, h = 0;  // pixels, from the top-left corner
  bool horizontal = true;
  std::vector<uint32_t> colors;                       // drawn from min to max
  bool discrete = false;                              // iso-value intervals (one band per colour)
  std::vector<std::pair<double, std::string>> ticks;  // position in [0, 1], label
  std::string title;
  uint32_t textColor = 0xff000000u;
};

// A histogram drawn beside the picture (the quality picture).
struct Histogram {
  double x = 0, y = 0, w = 0, h = 0;
  std::vector<double> counts;  // bins over [lo, hi]
  std::vector<uint32_t> colors;
  double lo = 0, hi = 1;
  std::string title;
  uint32_t textColor = 0xff000000u;
};

// A 2D plot of a view (View.Type 2: values along the points, 3: over time): a framed
// graph with ticks, the curve coloured by value and its points.
struct Plot2d {
  double x = 0, y = 0, w = 0, h = 0;  // the frame, pixels from the top-left corner
  std::vector<double> xs, ys;
  std::vector<uint32_t> colors;  // per point
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  std::string title, format = "%.3g", xformat = "%.3g";
  uint32_t textColor = 0xff000000u;
  int tics = 5;
};

struct Scene {
  std::vector<Tri> tris;
  std::vector<Seg> segs;
  std::vector<Dot> dots;
  std::vector<Label> labels;
  std::vector<ColorBar> bars;
  std::vector<Histogram> histograms;
  std::vector<Plot2d> plots;
  // Extent of what was added (for the camera's fit), model coordinates.
  double min[3] = {1e300, 1e300, 1e300}, max[3] = {-1e300, -1e300, -1e300};
  bool empty() const { return min[0] > max[0]; }
  void extend(const float* p) {
    for (int i = 0; i < 3; ++i) {
      if (p[i] < min[i]) min[i] = p[i];
      if (p[i] > max[i]) max[i] = p[i];
    }
  }
  void extend(const double* p) {
    float f[3] = {float(p[0]), float(p[1]), float(p[2])};
    extend(f);
  }
};

}  // namespace geovm::post::render
