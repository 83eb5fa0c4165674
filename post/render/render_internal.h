// Pieces shared by the raster and vector back ends (not part of the module's API).
#pragma once
#include <cairo.h>

#include "post/render/render.h"

namespace geovm::post::render {

// The background of Print.Background / General.BackgroundGradient into an image.
void fillBackground(Image& img, const RenderSettings& s);
// The same, drawn by Cairo (vector output).
void drawBackground(cairo_t* cr, int w, int h, const RenderSettings& s);
// The eye-space normal of a triangle (not normalised).
void faceNormal(const Tri& t, const Camera& cam, double* n);
// Texts, colour bars and histograms on top of the picture.
void drawOverlay(cairo_t* cr, const Scene& scene, const Camera& cam, const RenderSettings& s);
// The 3D part by Cairo, primitives sorted back to front (vector.cpp).
void drawSorted(cairo_t* cr, const Scene& scene, const Camera& cam, const RenderSettings& s);
// Which primitives of a scene show in the picture (vector output leaves the hidden ones
// out): the triangles that win at least one pixel of a z-buffer of the filled faces
// (outline-only triangles are always kept), the segments and points in front of them.
class Visibility {
 public:
  Visibility(const Scene& scene, const Camera& cam);
  bool tri(size_t i) const { return tris_[i] != 0; }
  bool seg(size_t i) const { return segs_[i] != 0; }
  bool dot(size_t i) const { return dots_[i] != 0; }
  // The pieces [t0, t1] of segment ab (pixels, depth) in front of the faces.
  std::vector<std::pair<float, float>> visibleRuns(const float* a, const float* b) const;

 private:
  bool inFront(float x, float y, float z) const;
  std::vector<char> tris_, segs_, dots_;
  std::vector<float> depth_;  // of the filled faces; empty when there are none
  int w_ = 0, h_ = 0;
  float bias_ = 0;
};

// Sets Cairo's source to a packed colour.
inline void setColor(cairo_t* cr, uint32_t c) {
  cairo_set_source_rgba(cr, red(c) / 255., green(c) / 255., blue(c) / 255., alpha(c) / 255.);
}

}  // namespace geovm::post::render
