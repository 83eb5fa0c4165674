// Writing pictures (render.h): the format from the file name, the background, and the
// Cairo surfaces (image for PNG, SVG, PDF, PostScript in EPS mode) written through a
// temporary file renamed at the end.
#include "post/render/render.h"

#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo-svg.h>

#include <fmt/format.h>
#include <jpeglib.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "common/atomic_file.h"
#include "common/source_loc.h"
#include "post/render/render_internal.h"

namespace geovm::post::render {
namespace {

std::string lowerExtension(const std::string& path) {
  size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot + 1);
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

cairo_status_t writeToFile(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<AtomicFile*>(closure)->write(data, length);
  return CAIRO_STATUS_SUCCESS;
}

uint32_t lerp(uint32_t a, uint32_t b, double t) {
  auto ch = [&](int x, int y) { return int(std::lround(x + (y - x) * t)); };
  return pack(ch(red(a), red(b)), ch(green(a), green(b)), ch(blue(a), blue(b)));
}

// Writes the picture as a JPEG (baseline, RGB) of `quality` 0-100 into `out`.
void writeJpeg(const Image& img, int quality, AtomicFile& out) {
  jpeg_compress_struct c;
  jpeg_error_mgr err;
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  unsigned char* buf = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &buf, &size);
  c.image_width = JDIMENSION(img.width), c.image_height = JDIMENSION(img.height);
  c.input_components = 3, c.in_color_space = JCS_RGB;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, std::clamp(quality, 0, 100), TRUE);
  jpeg_start_compress(&c, TRUE);
  std::vector<unsigned char> row(size_t(img.width) * 3);
  while (c.next_scanline < c.image_height) {
    const uint32_t* px = &img.pixels[size_t(c.next_scanline) * size_t(img.width)];
    for (int x = 0; x < img.width; ++x) {
      row[3 * size_t(x)] = (unsigned char)(px[x] >> 16),
              row[3 * size_t(x) + 1] = (unsigned char)(px[x] >> 8);
      row[3 * size_t(x) + 2] = (unsigned char)px[x];
    }
    JSAMPROW r = row.data();
    jpeg_write_scanlines(&c, &r, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  out.write(buf, size);
  std::free(buf);
}

void check(cairo_status_t st, const std::string& path) {
  if (st != CAIRO_STATUS_SUCCESS)
    throw ScriptError(fmt::format("Print \"{}\": {}", path, cairo_status_to_string(st)));
}

}  // namespace

bool imageFormatFromPath(const std::string& path, ImageFormat& f) {
  const std::string e = lowerExtension(path);
  if (e == "png") return f = ImageFormat::Png, true;
  if (e == "svg") return f = ImageFormat::Svg, true;
  if (e == "pdf") return f = ImageFormat::Pdf, true;
  if (e == "eps" || e == "ps") return f = ImageFormat::Eps, true;
  if (e == "jpg" || e == "jpeg") return f = ImageFormat::Jpeg, true;
  return false;
}

bool isUnsupportedImagePath(const std::string& path) {
  static const char* const kOthers[] = {"gif", "jpg", "jpeg", "mpg",  "mpeg", "ppm", "yuv",
                                        "tex", "pgf", "svgz", "epsz", "psz",  "pdfz"};
  const std::string e = lowerExtension(path);
  return std::any_of(std::begin(kOthers), std::end(kOthers), [&](const char* o) { return e == o; });
}

// Gmsh's gradient: Background at the bottom (vertical) or the right (horizontal), the
// gradient colour at the other side, or at the centre for the radial one.
void fillBackground(Image& img, const RenderSettings& s) {
  const int w = img.width, h = img.height;
  auto px = [](uint32_t c) {
    return 0xff000000u | uint32_t(red(c)) << 16 | uint32_t(green(c)) << 8 | uint32_t(blue(c));
  };
  if (!s.drawBackground || s.gradientType == 0) {
    std::fill(img.pixels.begin(), img.pixels.end(), px(s.background));
    return;
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double t;
      if (s.gradientType == 1)
        t = 1 - (y + 0.5) / h;
      else if (s.gradientType == 2)
        t = 1 - (x + 0.5) / w;
      else
        t = 1 -
            std::min(1., std::hypot(x + 0.5 - w / 2., y + 0.5 - h / 2.) / (0.5 * std::max(w, h)));
      img.pixels[size_t(y) * size_t(w) + size_t(x)] = px(lerp(s.background, s.gradient, t));
    }
}

void drawBackground(cairo_t* cr, int w, int h, const RenderSettings& s) {
  cairo_pattern_t* p = nullptr;
  if (s.drawBackground && s.gradientType == 1)
    p = cairo_pattern_create_linear(0, h, 0, 0);
  else if (s.drawBackground && s.gradientType == 2)
    p = cairo_pattern_create_linear(w, 0, 0, 0);
  else if (s.drawBackground && s.gradientType == 3)
    p = cairo_pattern_create_radial(w / 2., h / 2., 0, w / 2., h / 2., 0.5 * std::max(w, h));
  if (!p) {
    setColor(cr, s.background);
  } else {
    uint32_t a = s.gradientType == 3 ? s.gradient : s.background;
    uint32_t b = s.gradientType == 3 ? s.background : s.gradient;
    cairo_pattern_add_color_stop_rgb(p, 0, red(a) / 255., green(a) / 255., blue(a) / 255.);
    cairo_pattern_add_color_stop_rgb(p, 1, red(b) / 255., green(b) / 255., blue(b) / 255.);
    cairo_set_source(cr, p);
  }
  cairo_rectangle(cr, 0, 0, w, h);
  cairo_fill(cr);
  if (p) cairo_pattern_destroy(p);
}

void faceNormal(const Tri& t, const Camera& cam, double* n) {
  double u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i) u[i] = t.p[1][i] - t.p[0][i], v[i] = t.p[2][i] - t.p[0][i];
  w[0] = u[1] * v[2] - u[2] * v[1];
  w[1] = u[2] * v[0] - u[0] * v[2];
  w[2] = u[0] * v[1] - u[1] * v[0];
  cam.rotate(w, n);
}

void renderToFile(const Scene& scene, const Camera& cam, const RenderSettings& s,
                  const std::string& path) {
  AtomicFile out;
  if (!out.open(path))
    throw ScriptError(fmt::format("Print \"{}\": cannot write: {}", path, out.error()));
  const int w = cam.width(), h = cam.height();
  if (s.format == ImageFormat::Png || s.format == ImageFormat::Jpeg) {
    Image img = rasterize(scene, cam, s);
    cairo_surface_t* surf = cairo_image_surface_create_for_data(
        reinterpret_cast<unsigned char*>(img.pixels.data()), CAIRO_FORMAT_ARGB32, w, h, 4 * w);
    cairo_t* cr = cairo_create(surf);
    if (s.drawText) drawOverlay(cr, scene, cam, s);
    cairo_destroy(cr);
    cairo_surface_flush(surf);
    cairo_status_t st = CAIRO_STATUS_SUCCESS;
    if (s.format == ImageFormat::Png)
      st = cairo_surface_write_to_png_stream(surf, writeToFile, &out);
    else
      writeJpeg(img, s.jpegQuality, out);
    cairo_surface_destroy(surf);
    check(st, path);
  } else {
    cairo_surface_t* surf = s.format == ImageFormat::Svg
                                ? cairo_svg_surface_create_for_stream(writeToFile, &out, w, h)
                            : s.format == ImageFormat::Pdf
                                ? cairo_pdf_surface_create_for_stream(writeToFile, &out, w, h)
                                : cairo_ps_surface_create_for_stream(writeToFile, &out, w, h);
    if (s.format == ImageFormat::Eps) cairo_ps_surface_set_eps(surf, 1);
    if (s.format == ImageFormat::Svg) cairo_svg_surface_set_document_unit(surf, CAIRO_SVG_UNIT_PX);
    cairo_t* cr = cairo_create(surf);
    drawBackground(cr, w, h, s);
    drawSorted(cr, scene, cam, s);
    if (s.drawText) drawOverlay(cr, scene, cam, s);
    cairo_show_page(cr);
    cairo_destroy(cr);
    cairo_surface_finish(surf);
    cairo_status_t st = cairo_surface_status(surf);
    cairo_surface_destroy(surf);
    check(st, path);
  }
  if (!out.commit())
    throw ScriptError(fmt::format("Print \"{}\": cannot write: {}", path, out.error()));
}

}  // namespace geovm::post::render
