// Tests of post/render: the camera against Gmsh 4.8.4's default view (drawContext's
// fit of the bounding box with DisplayBorderFactor 0.2), pixels of small scenes in PNGs
// read back with Cairo (background, a face's colour at its centroid, an edge pixel, the
// colour-bar ends), the lighting formula, and the structure of SVGs (one path per face,
// back to front). Gmsh cannot print in batch mode, so the expected values are worked out
// from its drawing rules (the colours are its defaults: Mesh.Color.*, the jet map).
#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mesh/mesh_data.h"
#include "post/render/axes.h"
#include "post/render/camera.h"
#include "post/render/mesh_scene.h"
#include "post/render/render.h"
#include "post/render/view_scene.h"

using namespace geovm::post::render;

namespace {

CameraSettings unitSquare(int w, int h) {
  CameraSettings c;
  c.min[0] = c.min[1] = c.min[2] = 0;
  c.max[0] = c.max[1] = 1, c.max[2] = 0;
  c.width = w, c.height = h;
  return c;
}

Tri flatTri(float z, uint32_t c, float x0, float y0, float x1, float y1, float x2, float y2) {
  Tri t;
  float p[3][3] = {{x0, y0, z}, {x1, y1, z}, {x2, y2, z}};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) t.p[i][k] = p[i][k];
  t.c[0] = t.c[1] = t.c[2] = c;
  t.lit = false;
  return t;
}

// The pixel (x, y) of a Cairo ARGB32 surface as a packed colour.
uint32_t pixelAt(cairo_surface_t* s, int x, int y) {
  cairo_surface_flush(s);
  const unsigned char* d = cairo_image_surface_get_data(s);
  uint32_t v;
  std::memcpy(&v, d + y * cairo_image_surface_get_stride(s) + 4 * x, 4);
  return pack(int(v >> 16 & 255), int(v >> 8 & 255), int(v & 255));
}

uint32_t pixelAt(const Image& img, int x, int y) {
  uint32_t v = img.pixels[size_t(y) * size_t(img.width) + size_t(x)];
  return pack(int(v >> 16 & 255), int(v >> 8 & 255), int(v & 255));
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("geovm_render_" + name)).string();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

// The unit square in an 800x600 picture: Gmsh's window is the box widened to the
// picture's aspect (va = 0.75 < wa = 1: x from 0.5 - 1/0.75/2), then 20% more on each
// side; the centre of gravity is the picture's centre.
TEST(Camera, GmshDefaultFit) {
  Camera cam(unitSquare(800, 600));
  double x, y, z, c[3] = {0.5, 0.5, 0}, o[3] = {0, 0, 0};
  cam.project(c, x, y, z);
  EXPECT_NEAR(x, 400, 1e-9);
  EXPECT_NEAR(y, 300, 1e-9);
  // Height 1 + 2 * 0.2 = 1.4 model units over 600 pixels.
  cam.project(o, x, y, z);
  EXPECT_NEAR(y, 300 + 0.5 * 600 / 1.4, 1e-9);
  EXPECT_NEAR(x, 400 - 0.5 * 600 / 1.4, 1e-9);
  EXPECT_NEAR(cam.pixelSize(), 1.4 / 600, 1e-12);
}

// Euler angles as Gmsh composes them: RotationZ = 90 turns +x into +y on the screen
// (up, so a smaller pixel y).
TEST(Camera, EulerRotation) {
  CameraSettings s = unitSquare(600, 600);
  s.trackball = false;
  s.rotation[2] = 90;
  Camera cam(s);
  double x, y, z, p[3] = {1, 0.5, 0};
  cam.project(p, x, y, z);
  EXPECT_NEAR(x, 300, 1e-6);
  EXPECT_LT(y, 300);
  // The trackball quaternion (0, 0, -sin 45°, cos 45°) is the same turn (Gmsh's
  // build_rotmatrix gives the transpose of the usual quaternion matrix).
  CameraSettings q = unitSquare(600, 600);
  q.quaternion[2] = -std::sin(M_PI / 4), q.quaternion[3] = std::cos(M_PI / 4);
  double x2, y2, z2;
  Camera(q).project(p, x2, y2, z2);
  EXPECT_NEAR(x2, x, 1e-6);
  EXPECT_NEAR(y2, y, 1e-6);
}

// OpenGL's lighting with Gmsh's Light0 (0.65, 0.65, 1): a face toward the viewer gets
// 0.2 + 25/255 + n.L of its colour plus 0.4 (n.h)^40 of white.
TEST(Lighting, FaceTowardTheViewer) {
  Lighting l;
  double n[3] = {0, 0, 1};
  const double L = 1 / std::sqrt(0.65 * 0.65 * 2 + 1);
  const double h = (1 + L) / std::sqrt(2 * 0.65 * 0.65 * L * L + (1 + L) * (1 + L));
  const double f = 0.2 + 25 / 255. + L, spec = 255 * 0.4 * std::pow(h, 40);
  uint32_t c = shade(pack(100, 50, 20), n, l);
  EXPECT_EQ(red(c), int(std::lround(100 * f + spec)));
  EXPECT_EQ(green(c), int(std::lround(50 * f + spec)));
  EXPECT_EQ(blue(c), int(std::lround(20 * f + spec)));
  // Two-sided: the back of the face is lit the same.
  double back[3] = {0, 0, -1};
  EXPECT_EQ(shade(pack(100, 50, 20), back, l), c);
}

// A red triangle over the white background, black edges on top; the nearer of two
// overlapping triangles wins in the z-buffer whatever the drawing order.
TEST(Raster, PixelsOfASmallScene) {
  Scene sc;
  Tri t = flatTri(0, pack(255, 0, 0), 0, 0, 1, 0, 0, 1);
  t.edges = 7, t.edgeColor = pack(0, 0, 0);
  sc.tris.push_back(t);
  sc.tris.push_back(flatTri(0.5f, pack(0, 0, 255), 0.6f, 0.6f, 1, 0.6f, 1, 1));
  sc.tris.push_back(flatTri(-0.5f, pack(0, 255, 0), 0.6f, 0.6f, 1, 0.6f, 1, 1));
  Camera cam(unitSquare(280, 280));
  RenderSettings rs;
  Image img = rasterize(sc, cam, rs);
  auto at = [&](double mx, double my) {
    double p[3] = {mx, my, 0}, x, y, z;
    cam.project(p, x, y, z);
    return pixelAt(img, int(x), int(y));
  };
  EXPECT_EQ(pixelAt(img, 2, 2), pack(255, 255, 255));  // background
  EXPECT_EQ(at(1 / 3., 1 / 3.), pack(255, 0, 0));      // the centroid
  EXPECT_EQ(at(0.5, 0), pack(0, 0, 0));                // an edge (bottom side)
  EXPECT_EQ(at(0.5, 0.5), pack(0, 0, 0));              // the hypotenuse
  EXPECT_EQ(at(0.85, 0.75), pack(0, 0, 255));          // the nearer one (z = 0.5)
}

// Through the file: the PNG written and read back by Cairo, with Print.Background's
// gradient (Gmsh's: Background at the bottom, BackgroundGradient at the top).
TEST(Raster, PngFileWithGradient) {
  Scene sc;
  sc.tris.push_back(flatTri(0, pack(0, 255, 132), 0, 0, 1, 0, 0, 1));
  Camera cam(unitSquare(200, 100));
  RenderSettings rs;
  rs.drawBackground = true;
  const std::string path = tempPath("gradient.png");
  renderToFile(sc, cam, rs, path);
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(s), 200);
  EXPECT_EQ(cairo_image_surface_get_height(s), 100);
  uint32_t top = pixelAt(s, 1, 0), bottom = pixelAt(s, 1, 99);
  EXPECT_NEAR(red(top), 208, 2);
  EXPECT_NEAR(green(top), 215, 2);
  EXPECT_EQ(blue(top), 255);
  EXPECT_NEAR(red(bottom), 255, 2);
  double c[3] = {1 / 3., 1 / 3., 0}, x, y, z;
  cam.project(c, x, y, z);
  EXPECT_EQ(pixelAt(s, int(x), int(y)), pack(0, 255, 132));
  cairo_surface_destroy(s);
  std::remove(path.c_str());
}

// A continuous view of one triangle (values 0, 1, 1): the scale bar at the bottom
// centre (Gmsh's single horizontal scale: half the width, 16 pixels high, 20 above the
// bottom) shows the first colour of the jet map at its left end and the last at its right.
TEST(Raster, ColorBarEnds) {
  geovm::post::ListData d;
  double coords[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, values[3] = {0, 1, 1};
  d.addElement(3 * geovm::post::kTriangle, false, coords, values);
  d.finalize();
  Scene sc;
  extendByView(sc, d);
  CameraSettings cs = unitSquare(400, 300);
  Camera cam(cs);
  ViewDrawSettings vs;
  vs.light = false;
  addView(sc, d, "v", vs, cam.pixelSize(), 0, 1, 400, 300);
  ASSERT_EQ(sc.bars.size(), 1u);
  EXPECT_EQ(sc.bars[0].x, 100);
  EXPECT_EQ(sc.bars[0].w, 200);
  EXPECT_EQ(sc.bars[0].y, 300 - 20 - 16);
  const std::string path = tempPath("bar.png");
  renderToFile(sc, cam, RenderSettings(), path);
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  const std::vector<uint32_t> jet = colorMap(2);
  // Gmsh's jet (ColorTable.cpp, map 2, 255 colours) starts at (0, 0, 0.5625 * 255) and
  // ends at (0.46875 * 255, 0, 0).
  EXPECT_EQ(jet.front(), pack(0, 0, 143));
  EXPECT_EQ(jet.back(), pack(119, 0, 0));
  // The bar's ends (its bands are 200/255 pixel wide: the end pixels mix two or three).
  uint32_t left = pixelAt(s, 100, 300 - 28), right = pixelAt(s, 299, 300 - 28);
  EXPECT_EQ(red(left), 0);
  EXPECT_EQ(green(left), 0);
  EXPECT_NEAR(blue(left), 143, 6);
  EXPECT_NEAR(red(right), 119, 6);
  EXPECT_EQ(green(right), 0);
  EXPECT_EQ(blue(right), 0);
  // Outside the bar, the background.
  EXPECT_EQ(pixelAt(s, 99, 300 - 28), pack(255, 255, 255));
  // Near the corner of value 0: the corner colours interpolated in RGB, as OpenGL's
  // Gouraud shading does (mostly the first colour).
  double o[3] = {0.01, 0.01, 0}, x, y, z;
  cam.project(o, x, y, z);
  uint32_t corner = pixelAt(s, int(x), int(y));
  EXPECT_LT(red(corner), 10);
  EXPECT_EQ(green(corner), 0);
  EXPECT_NEAR(blue(corner), 143, 8);
  cairo_surface_destroy(s);
  std::remove(path.c_str());
}

// The mesh with Gmsh's defaults: edges only (Mesh.SurfaceFaces 0), in the carousel
// colour of their surface (Mesh.ColorCarousel 1: surface 1 is Mesh.Color.One).
TEST(MeshScene, DefaultsDrawCarouselEdges) {
  geovm::mesh::Mesh m;
  auto& e = m.entity(2, 1);
  e.addNode(1, 0, 0, 0), e.addNode(2, 1, 0, 0), e.addNode(3, 1, 1, 0), e.addNode(4, 0, 1, 0);
  auto& b = e.block(2);
  b.tags = {1, 2};
  b.nodes = {1, 2, 3, 1, 3, 4};
  MeshDrawSettings s;
  for (int i = 0; i < 20; ++i) s.carousel[i] = pack(i, 0, 0);
  s.carousel[1] = pack(0, 255, 132);
  Scene sc;
  addMesh(sc, m, s);
  ASSERT_EQ(sc.tris.size(), 2u);
  EXPECT_FALSE(sc.tris[0].filled);
  EXPECT_EQ(sc.tris[0].edges, 7);
  EXPECT_EQ(sc.tris[0].edgeColor, pack(0, 255, 132));
  // With faces: filled in the entity colour, edges in Mesh.Color.Lines (black).
  s.surfaceFaces = true;
  Scene sf;
  addMesh(sf, m, s);
  EXPECT_TRUE(sf.tris[0].filled);
  EXPECT_EQ(sf.tris[0].c[0], pack(0, 255, 132));
  EXPECT_EQ(sf.tris[0].edgeColor, pack(0, 0, 0));
  // By physical group (ColorCarousel 2): the entity's last group, here 3.
  e.physicals = {7, 3};
  s.colorCarousel = 2;
  Scene sp;
  addMesh(sp, m, s);
  EXPECT_EQ(sp.tris[0].c[0], pack(3, 0, 0));
  // A clipping plane x >= 0.5 keeps no triangle (both have a corner at x = 0).
  s.clip.push_back({1, 0, 0, -0.5});
  Scene sc2;
  addMesh(sc2, m, s);
  EXPECT_TRUE(sc2.tris.empty());
}

// SVG: one path per visible face, quadrangles as one path, drawn back to front (the
// farthest face's colour comes first in the file); hidden faces are left out.
TEST(Vector, SvgPathsBackToFront) {
  Scene sc;
  sc.tris.push_back(flatTri(0.5f, pack(0, 0, 255), 0, 0, 1, 0, 0, 1));           // near
  sc.tris.push_back(flatTri(-0.5f, pack(255, 0, 0), 0, 0, 1, 0, 1, 1));          // far
  sc.tris.push_back(flatTri(0.0f, pack(0, 255, 0), 0.2f, 0.2f, 1, 0.2f, 1, 1));  // middle
  // A quadrangle, partly under the near triangle.
  Tri q0 = flatTri(0.1f, pack(255, 255, 0), 0.5f, 0.25f, 1, 0.25f, 1, 0.75f);
  Tri q1 = flatTri(0.1f, pack(255, 255, 0), 0.5f, 0.25f, 1, 0.75f, 0.5f, 0.75f);
  q0.group = q1.group = 3;
  sc.tris.push_back(q0);
  sc.tris.push_back(q1);
  // A face hidden whole under the far one: left out.
  sc.tris.push_back(flatTri(-0.9f, pack(128, 128, 128), 0.6f, 0.1f, 0.9f, 0.1f, 0.9f, 0.4f));
  Camera cam(unitSquare(100, 100));
  RenderSettings rs;
  rs.format = ImageFormat::Svg;
  const std::string path = tempPath("order.svg");
  renderToFile(sc, cam, rs, path);
  const std::string svg = readFile(path);
  std::remove(path.c_str());
  // The background (a rectangle), then the four faces, in pixels.
  EXPECT_NE(svg.find("width=\"100px\""), std::string::npos);
  size_t paths = 0;
  for (size_t p = svg.find("<path"); p != std::string::npos; p = svg.find("<path", p + 1)) ++paths;
  EXPECT_EQ(paths, 4u);
  size_t red = svg.find("fill:rgb(100%,0%,0%)"), green = svg.find("fill:rgb(0%,100%,0%)");
  size_t yellow = svg.find("fill:rgb(100%,100%,0%)"), blue = svg.find("fill:rgb(0%,0%,100%)");
  ASSERT_NE(red, std::string::npos);
  ASSERT_NE(blue, std::string::npos);
  EXPECT_LT(red, green);
  EXPECT_LT(green, yellow);
  EXPECT_LT(yellow, blue);
  EXPECT_EQ(svg.find("fill:rgb(50.196078%,50.196078%,50.196078%)"), std::string::npos);
  EXPECT_EQ(svg.find("50.196078%"), std::string::npos);
}

// Formats from the extension; Gmsh's other picture formats are known, to be refused.
TEST(Render, Formats) {
  ImageFormat f;
  EXPECT_TRUE(imageFormatFromPath("a/b.PNG", f));
  EXPECT_EQ(f, ImageFormat::Png);
  EXPECT_TRUE(imageFormatFromPath("x.eps", f));
  EXPECT_EQ(f, ImageFormat::Eps);
  EXPECT_FALSE(imageFormatFromPath("x.msh", f));
  EXPECT_FALSE(imageFormatFromPath("dir.png/x", f));
  EXPECT_TRUE(isUnsupportedImagePath("t8-1.gif"));
  EXPECT_TRUE(imageFormatFromPath("t8-1.jpg", f));
  EXPECT_EQ(f, ImageFormat::Jpeg);
  EXPECT_TRUE(isUnsupportedImagePath("t8-1.mpg"));
  EXPECT_FALSE(isUnsupportedImagePath("t8-1.msh"));
}

// End to end through geovm: Print with Print.Width/Height, the background colour, a
// meshed square's faces in the colour of surface 1 (Mesh.Color.One) at the picture's
// centre (the box's centre of gravity), and Print.Background's gradient off by default.
TEST(Render, PrintFromAScript) {
  const std::string dir = tempPath("script");
  std::filesystem::create_directories(dir);
  const std::string geo = dir + "/square.geo";
  std::ofstream(geo) << "Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0};\n"
                        "Point(4) = {0, 1, 0};\n"
                        "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
                        "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                        "Mesh 2;\n"
                        "Mesh.SurfaceFaces = 1; Mesh.SurfaceEdges = 0; Mesh.Light = 0;\n"
                        "Geometry.Points = 0; Geometry.Curves = 0; General.SmallAxes = 0;\n"
                        "General.Color.Background = {255, 0, 0};\n"
                        "Print.Width = 320; Print.Height = 240;\n"
                        "Print \"out.png\";\n";
  const std::string cmd = std::string(GEOVM_BIN) + " " + geo + " -0 > " + dir + "/log.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readFile(dir + "/log.txt");
  cairo_surface_t* s = cairo_image_surface_create_from_png((dir + "/out.png").c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(s), 320);
  EXPECT_EQ(cairo_image_surface_get_height(s), 240);
  EXPECT_EQ(pixelAt(s, 0, 0), pack(255, 0, 0));
  EXPECT_EQ(pixelAt(s, 0, 239), pack(255, 0, 0));
  EXPECT_EQ(pixelAt(s, 160, 120), pack(0, 255, 132));
  cairo_surface_destroy(s);
  // `Color {r, g, b} { Surface{1}; }` overrides the carousel.
  std::ofstream(geo, std::ios::app) << "Color {10, 20, 30} { Surface{1}; }\nPrint \"out2.png\";\n";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readFile(dir + "/log.txt");
  s = cairo_image_surface_create_from_png((dir + "/out2.png").c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(pixelAt(s, 160, 120), pack(10, 20, 30));
  cairo_surface_destroy(s);
  std::filesystem::remove_all(dir);
}

// Two faces that cross (depths z = x - 0.5 and z = 0.5 - x over the same square): the
// second is split along the crossing, its far piece drawn before the first face and its
// near piece after it; the split side is not stroked.
TEST(Vector, CrossingFacesAreSplit) {
  Scene sc;
  Tri a, b;
  float pa[3][3] = {{0, 0, -0.5f}, {1, 0, 0.5f}, {0, 1, -0.5f}};
  float pb[3][3] = {{0, 0, 0.5f}, {1, 0, -0.5f}, {0, 1, 0.5f}};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) a.p[i][k] = pa[i][k], b.p[i][k] = pb[i][k];
  for (int i = 0; i < 3; ++i) a.c[i] = pack(255, 0, 0), b.c[i] = pack(0, 0, 255);
  a.lit = b.lit = false;
  sc.tris = {a, b};
  CameraSettings cs = unitSquare(100, 100);
  cs.max[2] = 0.5, cs.min[2] = -0.5;
  Camera cam(cs);
  RenderSettings rs;
  rs.format = ImageFormat::Svg;
  const std::string path = tempPath("crossing.svg");
  renderToFile(sc, cam, rs, path);
  const std::string svg = readFile(path);
  std::remove(path.c_str());
  std::vector<char> order;
  for (size_t p = svg.find("<path"); p != std::string::npos; p = svg.find("<path", p + 1))
    order.push_back(svg.compare(svg.find("fill:", p), 20, "fill:rgb(100%,0%,0%)") == 0 ? 'a' : 'b');
  EXPECT_EQ(std::string(order.begin(), order.end()), "bab");
}

// Above 4,000 visible faces crossing faces are split too (the BSP's splits are bounded
// by a budget instead): the pair above beside 4,400 small faces of another colour.
TEST(Vector, CrossingFacesAreSplitInLargeScenes) {
  Scene sc;
  Tri a, b;
  float pa[3][3] = {{0, 0, -0.5f}, {1, 0, 0.5f}, {0, 1, -0.5f}};
  float pb[3][3] = {{0, 0, 0.5f}, {1, 0, -0.5f}, {0, 1, 0.5f}};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) a.p[i][k] = pa[i][k], b.p[i][k] = pb[i][k];
  for (int i = 0; i < 3; ++i) a.c[i] = pack(255, 0, 0), b.c[i] = pack(0, 0, 255);
  a.lit = b.lit = false;
  sc.tris = {a, b};
  const float h = 0.01f;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) {
      const float x = float(i) * h, y = float(j) * h;
      if (x + y > 1.02f) sc.tris.push_back(flatTri(0, pack(0, 255, 0), x, y, x + h, y, x, y + h));
    }
  ASSERT_GT(sc.tris.size(), 4400u);
  CameraSettings cs = unitSquare(400, 400);
  cs.max[2] = 0.5, cs.min[2] = -0.5;
  Camera cam(cs);
  RenderSettings rs;
  rs.format = ImageFormat::Svg;
  const std::string path = tempPath("crossing_large.svg");
  renderToFile(sc, cam, rs, path);
  const std::string svg = readFile(path);
  std::remove(path.c_str());
  std::string order;
  size_t paths = 0;
  for (size_t p = svg.find("<path"); p != std::string::npos; p = svg.find("<path", p + 1)) {
    ++paths;
    if (svg.compare(svg.find("fill:", p), 20, "fill:rgb(100%,0%,0%)") == 0) order += 'a';
    if (svg.compare(svg.find("fill:", p), 20, "fill:rgb(0%,0%,100%)") == 0) order += 'b';
  }
  EXPECT_GT(paths, 4000u);
  EXPECT_EQ(order, "bab");
}

// Vectors: an arrow of View.ArrowSizeMax pixels for the largest norm, in the last colour
// of the table, a shorter one in proportion; VectorType 5 displaces the element instead.
TEST(ViewScene, ArrowsAndDisplacement) {
  geovm::post::ListData d;
  double p0[3] = {0, 0, 0}, v0[3] = {2, 0, 0}, p1[3] = {1, 1, 0}, v1[3] = {0, 1, 0};
  d.addElement(3 * geovm::post::kPoint + 1, false, p0, v0);
  d.addElement(3 * geovm::post::kPoint + 1, false, p1, v1);
  d.finalize();
  Scene sc;
  ViewDrawSettings vs;
  const double pixel = 0.01;
  addView(sc, d, "vectors", vs, pixel, 0, 1, 400, 300);
  ASSERT_EQ(sc.segs.size(), 2u);
  EXPECT_NEAR(sc.segs[0].p[1][0] - sc.segs[0].p[0][0], 60 * pixel, 1e-6);
  EXPECT_NEAR(sc.segs[1].p[1][1] - sc.segs[1].p[0][1], 30 * pixel, 1e-6);
  const std::vector<uint32_t> jet = colorMap(2);
  EXPECT_EQ(sc.segs[0].c[0], jet.back());
  EXPECT_EQ(sc.tris.size(), 2u);  // the heads
  // Displacement of a triangle by its node vectors (factor 2).
  geovm::post::ListData t;
  double xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, vals[9] = {0, 0, 0, 0.5, 0, 0, 0, 1, 0};
  t.addElement(3 * geovm::post::kTriangle + 1, false, xyz, vals);
  t.finalize();
  Scene st;
  vs.vectorType = 5, vs.displacementFactor = 2;
  addView(st, t, "displacement", vs, pixel, 0, 1, 400, 300);
  ASSERT_EQ(st.tris.size(), 1u);
  EXPECT_FLOAT_EQ(st.tris[0].p[1][0], 2);  // 1 + 2 * 0.5
  EXPECT_FLOAT_EQ(st.tris[0].p[2][1], 3);  // 1 + 2 * 1
  EXPECT_EQ(st.tris[0].c[0], jet.front());
  EXPECT_EQ(st.tris[0].c[2], jet.back());
}

// The command line: -format svg writes an SVG whatever the -o name; JPEG is written by
// libjpeg; a GIF output is refused before any script runs (no meshing), with the formats
// geovm prints.
TEST(Render, CommandLinePictures) {
  const std::string dir = tempPath("cli");
  std::filesystem::create_directories(dir);
  const std::string square =
      "\"Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {0,1,0}; Line(1) = {1,2}; "
      "Line(2) = {2,3}; Line(3) = {3,1}; Curve Loop(1) = {1,2,3}; Plane Surface(1) = {1};\"";
  const std::string bin = std::string(GEOVM_BIN) + " -string " + square + " -2 ";
  ASSERT_EQ(
      std::system((bin + "-format svg -o " + dir + "/out.txt > " + dir + "/log 2>&1").c_str()), 0)
      << readFile(dir + "/log");
  EXPECT_EQ(readFile(dir + "/out.txt").rfind("<?xml", 0), 0u);
  // JPEG through libjpeg: the SOI marker.
  ASSERT_EQ(std::system((bin + "-o " + dir + "/out.jpg > " + dir + "/log 2>&1").c_str()), 0)
      << readFile(dir + "/log");
  EXPECT_EQ(readFile(dir + "/out.jpg").substr(0, 3), "\xff\xd8\xff");
  EXPECT_NE(std::system((bin + "-o " + dir + "/out.gif > " + dir + "/log 2>&1").c_str()), 0);
  const std::string log = readFile(dir + "/log");
  EXPECT_NE(
      log.find("this picture format is not supported (geovm prints PNG, JPEG, SVG, PDF and EPS)"),
      std::string::npos)
      << log;
  EXPECT_EQ(log.find("Done meshing"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.gif"));
  std::filesystem::remove_all(dir);
}

// View.Clip: elements with a corner behind a selected plane are not drawn.
TEST(ViewScene, ClippingPlanes) {
  geovm::post::ListData d;
  double a[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, b[9] = {2, 0, 0, 3, 0, 0, 2, 1, 0}, v[3] = {0, 1, 2};
  d.addElement(3 * geovm::post::kTriangle, false, a, v);
  d.addElement(3 * geovm::post::kTriangle, false, b, v);
  d.finalize();
  ViewDrawSettings vs;
  vs.clip.push_back({1, 0, 0, -1.5});  // x >= 1.5
  Scene sc;
  addView(sc, d, "clipped", vs, 0.01, 0, 1, 400, 300);
  ASSERT_EQ(sc.tris.size(), 1u);
  EXPECT_FLOAT_EQ(sc.tris[0].p[0][0], 2);
}

// Every colour map of Gmsh 4.8.4 (View.ColormapNumber 0-24) and the View.Colormap*
// options: the first, middle and last colours. Gmsh cannot print in batch mode nor save
// a default colour table, so the expected values were computed by a separate
// transcription of Gmsh 4.8.4's ColorTable_Recompute (Post/ColorTable.cpp) with C's
// integer truncation, not by this code.
TEST(Colormap, EveryGmshMap) {
  struct Rgb {
    int r, g, b;
  };
  const Rgb expected[25][3] = {{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}},
                               {{17, 9, 238}, {128, 255, 128}, {238, 9, 17}},
                               {{0, 0, 143}, {143, 255, 119}, {119, 0, 0}},
                               {{0, 0, 255}, {127, 255, 0}, {255, 0, 0}},
                               {{0, 0, 255}, {0, 255, 0}, {255, 0, 0}},
                               {{0, 0, 0}, {0, 255, 0}, {255, 254, 254}},
                               {{0, 12, 92}, {228, 122, 23}, {241, 247, 255}},
                               {{0, 0, 0}, {255, 85, 0}, {255, 255, 255}},
                               {{0, 0, 0}, {208, 170, 147}, {255, 255, 255}},
                               {{0, 0, 0}, {127, 127, 127}, {255, 255, 255}},
                               {{0, 0, 127}, {255, 254, 255}, {127, 0, 0}},
                               {{255, 0, 0}, {0, 254, 255}, {255, 255, 255}},
                               {{255, 0, 0}, {0, 255, 127}, {255, 0, 254}},
                               {{0, 0, 0}, {111, 122, 143}, {255, 255, 255}},
                               {{255, 0, 255}, {255, 127, 127}, {255, 255, 0}},
                               {{0, 127, 102}, {127, 191, 102}, {255, 255, 102}},
                               {{255, 0, 0}, {255, 127, 0}, {255, 255, 0}},
                               {{0, 0, 255}, {0, 127, 191}, {0, 255, 127}},
                               {{0, 255, 255}, {127, 127, 255}, {255, 0, 255}},
                               {{0, 0, 0}, {159, 99, 63}, {255, 199, 126}},
                               {{0, 0, 3}, {182, 54, 121}, {251, 252, 191}},
                               {{0, 0, 3}, {187, 55, 84}, {252, 254, 164}},
                               {{12, 7, 134}, {203, 71, 119}, {239, 248, 33}},
                               {{68, 1, 84}, {32, 144, 140}, {253, 231, 36}},
                               {{48, 18, 59}, {164, 252, 59}, {122, 4, 2}}};
  for (int n = 0; n < 25; ++n) {
    ColormapParams p;
    p.number = n;
    const std::vector<uint32_t> t = colorMap(p);
    ASSERT_EQ(t.size(), n >= 20 ? 256u : 255u) << "map " << n;
    const size_t at[3] = {0, t.size() / 2, t.size() - 1};
    for (int k = 0; k < 3; ++k) {
      const Rgb& e = expected[n][k];
      EXPECT_EQ(t[at[k]], pack(e.r, e.g, e.b)) << "map " << n << " colour " << at[k];
    }
  }
  // The options (same transcription): curvature (rainbow, grey, vis5d), bias, rotation,
  // swap, gamma (Beta), inversion and opacity (Alpha, AlphaPower).
  auto colour = [](ColormapParams p, size_t i) { return colorMap(p)[i]; };
  ColormapParams rainbow;
  rainbow.number = 4, rainbow.curvature = 0.25;
  EXPECT_EQ(colour(rainbow, 100), pack(0, 200, 255));
  EXPECT_EQ(colour(rainbow, 200), pack(255, 108, 0));
  ColormapParams jet;
  jet.bias = 0.2, jet.rotation = 20, jet.swap = true;
  EXPECT_EQ(colour(jet, 0), pack(255, 148, 0));
  EXPECT_EQ(colour(jet, 254), pack(255, 144, 0));
  ColormapParams hot;
  hot.number = 7, hot.beta = 0.5, hot.invert = true, hot.alpha = 0.5, hot.alphaPower = 2;
  EXPECT_EQ(colour(hot, 0), pack(255, 255, 255, 0));
  EXPECT_EQ(colour(hot, 200), pack(0, 0, 157, 79));
  ColormapParams grey;
  grey.number = 9, grey.beta = -0.5, grey.curvature = 0.2;
  EXPECT_EQ(colour(grey, 254), pack(163, 163, 163));
  EXPECT_EQ(colour(grey, 100), pack(25, 25, 25));
  ColormapParams vis5d;
  vis5d.number = 1, vis5d.curvature = 1, vis5d.bias = -0.3;
  EXPECT_EQ(colour(vis5d, 0), pack(14, 2, 241));
  EXPECT_EQ(colour(vis5d, 254), pack(247, 1, 8));
}

// The colour bar of a view in each map: in a 1200-pixel picture the bar (half the width)
// has bands 600/255 pixels wide, so its end pixels are the map's first and last colours.
TEST(Raster, ColorBarEndsEveryMap) {
  geovm::post::ListData d;
  double coords[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, values[3] = {0, 1, 1};
  d.addElement(3 * geovm::post::kTriangle, false, coords, values);
  d.finalize();
  for (int n = 0; n < 25; ++n) {
    Scene sc;
    extendByView(sc, d);
    Camera cam(unitSquare(1200, 300));
    ViewDrawSettings vs;
    vs.light = false;
    ColormapParams p;
    p.number = n;
    vs.colorTable = colorMap(p);
    addView(sc, d, "v", vs, cam.pixelSize(), 0, 1, 1200, 300);
    ASSERT_EQ(sc.bars.size(), 1u);
    EXPECT_EQ(sc.bars[0].x, 300);
    EXPECT_EQ(sc.bars[0].w, 600);
    const std::string path = tempPath("bar_map.png");
    renderToFile(sc, cam, RenderSettings(), path);
    cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
    ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    const uint32_t first = vs.colorTable.front() | 0xff000000u;
    const uint32_t last = vs.colorTable.back() | 0xff000000u;
    EXPECT_EQ(pixelAt(s, 300, 300 - 28), first) << "map " << n;
    EXPECT_EQ(pixelAt(s, 899, 300 - 28), last) << "map " << n;
    cairo_surface_destroy(s);
    std::remove(path.c_str());
  }
}

// Gmsh's drawAxes in a 400x300 picture of the unit square (z flat): mode 1 draws the
// three axes (the z one of zero length) with tics 10 pixels long along -y and -x, their
// values, fewer tics when the widest label ("-3.14e+04" in the format) would overlap;
// mode 2 the twelve edges of the box; 3 the box and the dotted grid; 5 a ruler.
TEST(Axes, ModesTicsAndLabels) {
  Camera cam(unitSquare(400, 300));
  AxesSettings a;
  a.box[5] = 0;  // z from 0 to 0
  a.values[5] = 0;
  a.label[0] = "x";
  // the tics drawn along x: as many as fit, from Gmsh's rule
  double p0[3] = {0, 0, 0}, p1[3] = {1, 0, 0}, x0, y0, x1, y1, z;
  cam.project(p0, x0, y0, z);
  cam.project(p1, x1, y1, z);
  const double widest = textWidth("-3.14e+04", 15), screen = std::hypot(x1 - x0, y1 - y0);
  const int n = 4 * widest > screen ? int(screen / widest) + 1 : 5;
  ASSERT_GE(n, 2);
  a.mode = 1;
  Scene s1;
  addAxes(s1, cam, a);
  EXPECT_EQ(s1.segs.size(), size_t(2 * n + 3));  // tics on x and y, three axes
  EXPECT_EQ(s1.labels.size(), size_t(2 * n + 1));
  EXPECT_EQ(s1.labels[0].text, "x");
  EXPECT_TRUE(s1.labels[0].world);
  EXPECT_EQ(s1.labels[1].text, "0");
  EXPECT_EQ(s1.labels[size_t(n)].text, "1");
  // the first tic goes down from the origin, 10 pixels
  float a0[3], b0[3];
  cam.project(s1.segs[0].p[0], a0), cam.project(s1.segs[0].p[1], b0);
  EXPECT_NEAR(b0[1] - a0[1], 10, 0.01);
  EXPECT_NEAR(b0[0] - a0[0], 0, 0.01);
  // the x tic values are centred under their tics, below them
  EXPECT_NEAR(s1.labels[1].x, x0 - textWidth("0", 15) / 2, 0.01);
  EXPECT_GT(s1.labels[1].y, y0 + 12.5);
  a.mode = 2;
  Scene s2;
  addAxes(s2, cam, a);
  EXPECT_EQ(s2.segs.size(), size_t(2 * n + 12));
  a.mode = 3;
  Scene s3;
  addAxes(s3, cam, a);
  size_t dotted = 0;
  for (const Seg& g : s3.segs) dotted += g.dotted;
  // the grid between the tics on the faces xy (2 (n - 2)), yz and xz (n - 2 each, of
  // zero width in z), and the far xy face again
  EXPECT_EQ(dotted, size_t(6 * (n - 2)));
  a.mode = 5;  // the ruler: tics of lengths from 0 along the box's diagonal
  Scene s5;
  addAxes(s5, cam, a);
  EXPECT_EQ(s5.labels[1].text, "0");
  // Mikado: bands alternating the colour and white, 3.5 pixels wide
  a.mode = 1, a.mikado = 1;
  Scene sm;
  addAxes(sm, cam, a);
  bool white = false;
  for (const Seg& g : sm.segs) white |= g.width == 3.5f && g.c[0] == pack(255, 255, 255);
  EXPECT_TRUE(white);
  // In a PNG: the x axis's pixels have the axes' colour; the grid is dotted in SVG.
  a.mikado = 0, a.mode = 3, a.color = pack(255, 0, 0);
  Scene sp;
  addAxes(sp, cam, a);
  Image img = rasterize(sp, cam, RenderSettings());
  const int mx = int(std::floor((x0 + x1) / 2)), my = int(std::floor(y0));
  EXPECT_EQ(pixelAt(img, mx, my), pack(255, 0, 0));
  RenderSettings rs;
  rs.format = ImageFormat::Svg;
  const std::string path = tempPath("axes.svg");
  renderToFile(sp, cam, rs, path);
  const std::string svg = readFile(path);
  std::remove(path.c_str());
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
}

// Mesh.ColorCarousel 3: each element in the carousel colour of its partition (its
// partitioned entity's), the new boundary elements between parts (of partition 0) in
// colour 0, the nodes in the foreground colour (Gmsh's getColorByEntity).
TEST(MeshScene, CarouselByPartition) {
  geovm::mesh::Mesh m;
  for (int part = 1; part <= 2; ++part) {
    auto& e = m.entity(2, 10 + part);
    e.partitions = {part};
    e.parentDim = 2, e.parentTag = 1;
    const double x = part - 1.;
    const geovm::mesh::Tag n0 = geovm::mesh::Tag(3 * part);
    e.addNode(n0, x, 0, 0), e.addNode(n0 + 1, x + 1, 0, 0), e.addNode(n0 + 2, x, 1, 0);
    auto& b = e.block(2);
    b.tags = {geovm::mesh::Tag(part)};
    b.nodes = {n0, n0 + 1, n0 + 2};
  }
  auto& between = m.entity(1, 20);
  between.partitions = {1, 2};
  auto& l = between.block(1);
  l.tags = {7};
  l.nodes = {4, 5};
  MeshDrawSettings s;
  for (int i = 0; i < 20; ++i) s.carousel[i] = pack(i, 10, 0);
  s.colorCarousel = 3;
  s.surfaceFaces = true;
  s.lines = true;
  Scene sc;
  addMesh(sc, m, s);
  ASSERT_EQ(sc.tris.size(), 2u);
  EXPECT_EQ(sc.tris[0].c[0], pack(1, 10, 0));
  EXPECT_EQ(sc.tris[1].c[0], pack(2, 10, 0));
  ASSERT_EQ(sc.segs.size(), 1u);
  EXPECT_EQ(sc.segs[0].c[0], pack(0, 10, 0));
  s.surfaceFaces = false;
  s.nodes = true;
  Scene sn;
  addMesh(sn, m, s);
  ASSERT_FALSE(sn.dots.empty());
  EXPECT_EQ(sn.dots[0].c, s.foreground);
}

// 3D view elements as Gmsh draws them: cut into tetrahedra (a hexahedron into 6); in
// IntervalsType 1 each tetrahedron gives the iso-surface pieces (a triangle where one
// corner is apart, a quadrangle where two and two), in the iso-value's colour, lit;
// continuous views draw the tetrahedra's faces.
TEST(ViewScene, VolumeIsoSurfaces) {
  using geovm::post::ListData;
  // one tetrahedron, values 0 0 0 1: iso-values 0, 0.5 and 1 (3 iso)
  ListData d;
  double tet[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, tv[4] = {0, 0, 0, 1};
  d.addElement(3 * geovm::post::kTetrahedron, false, tet, tv);
  d.finalize();
  ViewDrawSettings vs;
  vs.intervalsType = 1, vs.nbIso = 3, vs.showScale = false;
  vs.colorTable = colorMap(2);
  Scene sc;
  addView(sc, d, "v", vs, 0.01, 0, 1, 400, 300);
  // 0: no corner below; 0.5: the triangle through the middles of the edges to corner 3;
  // 1: a point (three corners below, the fourth at the value)
  ASSERT_EQ(sc.tris.size(), 2u);
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(sc.tris[0].p[k][2], 0.5f);
  EXPECT_EQ(sc.tris[0].c[0], vs.colorTable[127]);
  EXPECT_TRUE(sc.tris[0].lit);
  EXPECT_TRUE(sc.segs.empty());  // no iso-lines on the faces
  // values 0 0 1 1 at 0.5: a quadrangle (two triangles)
  ListData q;
  double qv[4] = {0, 0, 1, 1};
  q.addElement(3 * geovm::post::kTetrahedron, false, tet, qv);
  q.finalize();
  vs.nbIso = 1;
  Scene sq;
  addView(sq, q, "v", vs, 0.01, 0, 1, 400, 300);
  ASSERT_EQ(sq.tris.size(), 2u);
  for (const Tri& t : sq.tris)
    for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(t.p[k][1] + t.p[k][2], 0.5f);
  // a hexahedron, continuous: the faces of its six tetrahedra
  ListData h;
  double hex[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  double hv[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  h.addElement(3 * geovm::post::kHexahedron, false, hex, hv);
  h.finalize();
  vs.intervalsType = 2;
  Scene sh;
  addView(sh, h, "v", vs, 0.01, 0, 1, 400, 300);
  EXPECT_EQ(sh.tris.size(), 24u);
  // and iso-surfaces of the hexahedron: value 3.5 cuts every tetrahedron round 1-7
  vs.intervalsType = 1, vs.nbIso = 1;
  Scene si;
  addView(si, h, "v", vs, 0.01, 0, 1, 400, 300);
  EXPECT_GE(si.tris.size(), 6u);
  for (const Tri& t : si.tris) EXPECT_EQ(t.c[0], vs.colorTable[127]);
}
