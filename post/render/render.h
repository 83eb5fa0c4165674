// Drawing a Scene (scene.h) through a Camera (camera.h) into a picture file: PNG by a
// software z-buffer (raster.cpp), SVG, PDF and EPS by Cairo from polygons sorted back
// to front (vector.cpp); the 2D overlay (texts, colour bars, histograms) is drawn by
// Cairo on top in both cases (overlay.cpp). No display, no OpenGL.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "post/render/camera.h"
#include "post/render/scene.h"

namespace geovm::post::render {

enum class ImageFormat { Png, Svg, Pdf, Eps, Jpeg };

// The image format of a file name's extension (".png", ".svg", ".pdf", ".eps", ".ps",
// ".jpg", ".jpeg");
// false when it is none of them.
bool imageFormatFromPath(const std::string& path, ImageFormat& f);
// Whether the extension names a picture format Gmsh prints and geovm does not (GIF,
// MPEG, PPM, YUV, TeX, PGF...), so that the caller can give a clear error.
bool isUnsupportedImagePath(const std::string& path);

// Gmsh's fixed-function lighting (General.Light0..5, the light colours, shininess):
// directional lights in eye coordinates, two-sided when lightTwoSide.
struct Lighting {
  int count = 1;
  double dir[6][3] = {{0.65, 0.65, 1}};
  double ambient = 25 / 255., diffuse = 1., specular = 1.;
  double shininess = 0.4, exponent = 40;
  bool twoSide = true;
};

struct RenderSettings {
  ImageFormat format = ImageFormat::Png;
  Lighting light;
  uint32_t background = 0xffffffffu;  // General.Color.Background
  uint32_t gradient = pack(208, 215, 255);
  int gradientType = 1;  // General.BackgroundGradient: 0 none, 1 vertical, 2 horizontal, 3 radial
  bool drawBackground = false;  // Print.Background: the gradient in printed pictures
  bool drawText = true;         // Print.Text: the 2D overlay
  float edgeWidth = 1;          // Mesh.LineWidth, for Tri edges
  // General.SmallAxes: the model axes' directions at SmallAxesPositionX/Y (negative:
  // from the right / bottom), SmallAxesSize pixels long, in General.Color.SmallAxes.
  bool smallAxes = false;
  double smallAxesX = -60, smallAxesY = -40, smallAxesSize = 30;
  uint32_t smallAxesColor = pack(0, 0, 0);
  float lineWidth = 1;    // General.LineWidth
  int jpegQuality = 100;  // Print.JpegQuality
};

// Renders the scene into `path` (written under a temporary name, then renamed).
// Throws ScriptError when the file cannot be written.
void renderToFile(const Scene& scene, const Camera& cam, const RenderSettings& s,
                  const std::string& path);

// ---- the pieces, for the tests and the benchmark --------------------------------
// A premultiplied ARGB32 picture (Cairo's layout: 0xAARRGGBB per pixel, row by row).
struct Image {
  int width = 0, height = 0;
  std::vector<uint32_t> pixels;
};
// The z-buffer pass alone: background, triangles, edges, segments, points.
Image rasterize(const Scene& scene, const Camera& cam, const RenderSettings& s);
// The colour of a lit face of colour c with eye-space normal n (not normalised).
uint32_t shade(uint32_t c, const double* n, const Lighting& l);

}  // namespace geovm::post::render
