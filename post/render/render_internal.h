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
// Sets Cairo's source to a packed colour.
inline void setColor(cairo_t* cr, uint32_t c) {
  cairo_set_source_rgba(cr, red(c) / 255., green(c) / 255., blue(c) / 255., alpha(c) / 255.);
}

}  // namespace geovm::post::render
