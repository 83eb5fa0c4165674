// Pictures of the session (print.h): the one place where the General.*, Geometry.*,
// Mesh.*, View.* and Print.* display options meet the renderer's settings structs.
#include "stdlib/print.h"

#include <fmt/format.h>

#include "common/source_loc.h"
#include "post/render/axes.h"
#include "post/render/mesh_scene.h"
#include "post/render/quality_scene.h"
#include "post/render/render.h"
#include "post/render/view_scene.h"
#include "stdlib/session.h"

namespace geovm::stdlib {
namespace {

namespace r = post::render;

double num(const Session& s, const std::string& name) { return s.options.number(name); }
uint32_t col(const Session& s, const std::string& name) { return s.options.color(name); }
double viewNum(const Session& s, int view, const char* name) {
  return s.options.get(s.options.find(name), view).num();
}

const char* const kCarousel[20] = {"Zero",    "One",     "Two",       "Three",    "Four",
                                   "Five",    "Six",     "Seven",     "Eight",    "Nine",
                                   "Ten",     "Eleven",  "Twelve",    "Thirteen", "Fourteen",
                                   "Fifteen", "Sixteen", "Seventeen", "Eighteen", "Nineteen"};

r::CameraSettings cameraSettings(const Session& s, const r::Scene& sc, int w, int h) {
  r::CameraSettings c;
  for (int i = 0; i < 3; ++i) {
    c.min[i] = sc.empty() ? -1 : sc.min[i];
    c.max[i] = sc.empty() ? 1 : sc.max[i];
  }
  static const char* const axes = "XYZ";
  c.trackball = num(s, "General.Trackball") != 0;
  for (int i = 0; i < 4; ++i)
    c.quaternion[i] = num(s, fmt::format("General.TrackballQuaternion{}", i));
  for (int i = 0; i < 3; ++i) {
    c.rotation[i] = num(s, fmt::format("General.Rotation{}", axes[i]));
    c.scale[i] = num(s, fmt::format("General.Scale{}", axes[i]));
    c.translation[i] = num(s, fmt::format("General.Translation{}", axes[i]));
    c.rotationCenter[i] = num(s, fmt::format("General.RotationCenter{}", axes[i]));
  }
  c.rotationCenterCg = num(s, "General.RotationCenterGravity") != 0;
  c.borderFactor = num(s, "General.DisplayBorderFactor");
  c.orthographic = num(s, "General.Orthographic") != 0;
  c.clipFactor = num(s, "General.ClipFactor");
  c.tolerance = num(s, "Geometry.Tolerance");
  c.width = w, c.height = h;
  return c;
}

r::RenderSettings renderSettings(const Session& s, r::ImageFormat f) {
  r::RenderSettings o;
  o.format = f;
  o.light.count = 0;
  for (int i = 0; i < 6; ++i) {
    if (num(s, fmt::format("General.Light{}", i)) == 0) continue;
    double* d = o.light.dir[o.light.count++];
    d[0] = num(s, fmt::format("General.Light{}X", i));
    d[1] = num(s, fmt::format("General.Light{}Y", i));
    d[2] = num(s, fmt::format("General.Light{}Z", i));
  }
  o.light.ambient = r::red(col(s, "General.Color.AmbientLight")) / 255.;
  o.light.diffuse = r::red(col(s, "General.Color.DiffuseLight")) / 255.;
  o.light.specular = r::red(col(s, "General.Color.SpecularLight")) / 255.;
  o.light.shininess = num(s, "General.Shininess");
  o.light.exponent = num(s, "General.ShininessExponent");
  o.light.twoSide = num(s, "Mesh.LightTwoSide") != 0;
  o.background = col(s, "General.Color.Background");
  o.gradient = col(s, "General.Color.BackgroundGradient");
  o.gradientType = int(num(s, "General.BackgroundGradient"));
  o.drawBackground = num(s, "Print.Background") != 0;
  o.drawText = num(s, "Print.Text") != 0;
  o.edgeWidth = float(num(s, "Mesh.LineWidth"));
  o.smallAxes = num(s, "General.SmallAxes") != 0;
  o.smallAxesX = num(s, "General.SmallAxesPositionX");
  o.smallAxesY = num(s, "General.SmallAxesPositionY");
  o.smallAxesSize = num(s, "General.SmallAxesSize");
  o.smallAxesColor = col(s, "General.Color.SmallAxes");
  o.lineWidth = float(num(s, "General.LineWidth"));
  o.jpegQuality = int(num(s, "Print.JpegQuality"));
  return o;
}

r::HiddenFn hiddenFn(const Session& s) {
  return [&s](int dim, int tag) { return s.tables.visibility.hidden(dim, tag); };
}

r::ColorFn colorFn(const Session& s) {
  if (s.entityColors.empty()) return nullptr;
  return [&s](int dim, int tag, uint32_t& c) {
    auto it = s.entityColors.find({dim, std::abs(tag)});
    if (it == s.entityColors.end()) return false;
    c = it->second;
    return true;
  };
}

// The planes General.Clip0..5 (A x + B y + C z + D >= 0 kept) whose bits are set.
std::vector<std::array<double, 4>> clipPlanes(const Session& s, int bits) {
  std::vector<std::array<double, 4>> planes;
  for (int i = 0; i < 6; ++i)
    if (bits >> i & 1) {
      std::array<double, 4> p;
      for (int k = 0; k < 4; ++k)
        p[size_t(k)] = num(s, fmt::format("General.Clip{}{}", i, "ABCD"[k]));
      planes.push_back(p);
    }
  return planes;
}

r::MeshDrawSettings meshSettings(const Session& s) {
  r::MeshDrawSettings m;
  m.nodes = num(s, "Mesh.Nodes") != 0;
  m.lines = num(s, "Mesh.Lines") != 0;
  m.surfaceFaces = num(s, "Mesh.SurfaceFaces") != 0;
  m.surfaceEdges = num(s, "Mesh.SurfaceEdges") != 0;
  m.volumeFaces = num(s, "Mesh.VolumeFaces") != 0;
  m.volumeEdges = num(s, "Mesh.VolumeEdges") != 0;
  m.colorCarousel = int(num(s, "Mesh.ColorCarousel"));
  for (int i = 0; i < 20; ++i) m.carousel[i] = col(s, std::string("Mesh.Color.") + kCarousel[i]);
  m.nodeColor = col(s, "Mesh.Color.Nodes");
  m.lineColor = col(s, "Mesh.Color.Lines");
  static const char* const types[8] = {"Nodes",      "Lines",    "Triangles", "Quadrangles",
                                       "Tetrahedra", "Pyramids", "Prisms",    "Hexahedra"};
  // mesh::Family order: Point, Line, Triangle, Quadrangle, Tetrahedron, Pyramid, Prism, Hexahedron.
  for (int i = 0; i < 8; ++i) m.typeColor[i] = col(s, std::string("Mesh.Color.") + types[i]);
  m.foreground = col(s, "General.Color.Foreground");
  m.light = num(s, "Mesh.Light") != 0;
  m.nodeSize = float(num(s, "Mesh.NodeSize"));
  m.lineWidth = float(num(s, "Mesh.LineWidth"));
  const int clip = int(num(s, "Mesh.Clip"));
  for (int i = 0; i < 6; ++i)
    if (clip >> i & 1) {
      std::array<double, 4> p;
      for (int k = 0; k < 4; ++k)
        p[size_t(k)] = num(s, fmt::format("General.Clip{}{}", i, "ABCD"[k]));
      m.clip.push_back(p);
    }
  m.hidden = hiddenFn(s);
  m.entityColor = colorFn(s);
  return m;
}

r::GeometryDrawSettings geometrySettings(const Session& s) {
  r::GeometryDrawSettings g;
  g.points = num(s, "Geometry.Points") != 0;
  g.curves = num(s, "Geometry.Curves") != 0;
  g.surfaces = num(s, "Geometry.Surfaces") != 0;
  g.pointColor = col(s, "Geometry.Color.Points");
  g.curveColor = col(s, "Geometry.Color.Curves");
  g.surfaceColor = col(s, "Geometry.Color.Surfaces");
  g.pointSize = float(num(s, "Geometry.PointSize"));
  g.curveWidth = float(num(s, "Geometry.CurveWidth"));
  g.light = num(s, "Geometry.Light") != 0;
  g.curveSamples = std::max(2, int(num(s, "Geometry.NumSubEdges")));
  g.hidden = hiddenFn(s);
  g.entityColor = colorFn(s);
  return g;
}

r::ViewDrawSettings viewSettings(const Session& s, int i) {
  r::ViewDrawSettings v;
  v.intervalsType = int(viewNum(s, i, "View.IntervalsType"));
  v.nbIso = int(viewNum(s, i, "View.NbIso"));
  v.rangeType = int(viewNum(s, i, "View.RangeType"));
  v.customMin = viewNum(s, i, "View.CustomMin");
  v.customMax = viewNum(s, i, "View.CustomMax");
  v.saturate = viewNum(s, i, "View.SaturateValues") != 0;
  v.timeStep = int(viewNum(s, i, "View.TimeStep"));
  v.colorTable = s.views[i].colorTable;
  if (v.colorTable.empty()) {  // the colour map and its View.Colormap* options
    r::ColormapParams m;
    m.number = int(viewNum(s, i, "View.ColormapNumber"));
    m.alpha = viewNum(s, i, "View.ColormapAlpha");
    m.alphaPower = viewNum(s, i, "View.ColormapAlphaPower");
    m.beta = viewNum(s, i, "View.ColormapBeta");
    m.bias = viewNum(s, i, "View.ColormapBias");
    m.curvature = viewNum(s, i, "View.ColormapCurvature");
    m.rotation = int(viewNum(s, i, "View.ColormapRotation"));
    m.swap = viewNum(s, i, "View.ColormapSwap") != 0;
    m.invert = viewNum(s, i, "View.ColormapInvert") != 0;
    v.colorTable = r::colorMap(m);
  }
  v.showScale = viewNum(s, i, "View.ShowScale") != 0;
  v.format = s.options.get(s.options.find("View.Format"), i).str();
  v.light = viewNum(s, i, "View.Light") != 0;
  v.lineWidth = float(viewNum(s, i, "View.LineWidth"));
  v.pointSize = float(viewNum(s, i, "View.PointSize"));
  v.arrowSizeMax = viewNum(s, i, "View.ArrowSizeMax");
  v.arrowSizeMin = viewNum(s, i, "View.ArrowSizeMin");
  v.vectorType = int(viewNum(s, i, "View.VectorType"));
  v.glyphLocation = int(viewNum(s, i, "View.GlyphLocation"));
  v.displacementFactor = viewNum(s, i, "View.DisplacementFactor");
  v.drawStrings = viewNum(s, i, "View.DrawStrings") != 0;
  v.text2dColor = s.options.get(s.options.find("View.Color.Text2D"), i).num();
  v.text3dColor = s.options.get(s.options.find("View.Color.Text3D"), i).num();
  v.textColor = col(s, "General.Color.Text");
  v.showTime = int(viewNum(s, i, "View.ShowTime"));
  v.axesFormatX = s.options.get(s.options.find("View.AxesFormatX"), i).str();
  v.clip = clipPlanes(s, int(viewNum(s, i, "View.Clip")));
  for (int k = 0; k < 3; ++k) {
    v.offset[k] = viewNum(s, i, fmt::format("View.Offset{}", "XYZ"[k]).c_str());
    v.raise[k] = viewNum(s, i, fmt::format("View.Raise{}", "XYZ"[k]).c_str());
  }
  return v;
}

// The visible views' data as list data (mesh-based views converted on the mesh).
// The axes of General.Axes (prefix "General.", view -1) or of view i's View.Axes: mode,
// tics, formats, labels, Mikado and the box (AxesAutoPosition: `auto` [x0 x1 y0 y1 z0 z1],
// the model's box or the view's, else AxesMin/Max) with its values.
r::AxesSettings axesSettings(const Session& s, int view, const double* autoBox) {
  const std::string p = view < 0 ? "General." : "View.";
  auto n = [&](const std::string& name) {
    return view < 0 ? num(s, p + name) : viewNum(s, view, (p + name).c_str());
  };
  auto str = [&](const std::string& name) {
    return s.options.get(s.options.find(p + name), view).str();
  };
  r::AxesSettings a;
  a.mode = int(n("Axes"));
  a.mikado = int(n("AxesMikado"));
  const char* const xyz[3] = {"X", "Y", "Z"};
  for (int k = 0; k < 3; ++k) {
    a.tics[k] = n(std::string("AxesTics") + xyz[k]);
    a.format[k] = str(std::string("AxesFormat") + xyz[k]);
    a.label[k] = str(std::string("AxesLabel") + xyz[k]);
    a.box[2 * k] = n(std::string("AxesMin") + xyz[k]);
    a.box[2 * k + 1] = n(std::string("AxesMax") + xyz[k]);
  }
  if (n("AxesAutoPosition") != 0) std::copy(autoBox, autoBox + 6, a.box);
  std::copy(a.box, a.box + 6, a.values);
  if (view < 0 && n("AxesForceValue") != 0)
    for (int k = 0; k < 3; ++k) {
      a.values[2 * k] = n(std::string("AxesValueMin") + xyz[k]);
      a.values[2 * k + 1] = n(std::string("AxesValueMax") + xyz[k]);
    }
  a.color = view < 0 ? col(s, "General.Color.Axes")
                     : uint32_t(s.options.get(s.options.find("View.Color.Axes"), view).num());
  a.lineWidth = float(num(s, "General.LineWidth"));
  const double font = num(s, "General.FontSize");
  a.fontSize = font > 0 ? font : num(s, "General.GraphicsFontSize");
  return a;
}

std::vector<std::pair<int, std::shared_ptr<post::ListData>>> visibleViews(const Session& s) {
  std::vector<std::pair<int, std::shared_ptr<post::ListData>>> out;
  for (int i = 0; i < s.views.size(); ++i) {
    if (viewNum(s, i, "View.Visible") == 0) continue;
    const post::View& v = s.views[i];
    if (post::ListData* l = v.list())
      out.push_back({i, std::shared_ptr<post::ListData>(v.data, l)});
    else if (v.model())
      out.push_back({i, v.model()->toList(s.mesh)});
  }
  return out;
}

// View i as a 2D plot: at View.PositionX/Y with View.Width/Height, or placed as Gmsh's
// automatic graphs (the whole window for one, two stacked, a 2 x 2 grid beyond).
void addPlotView(const Session& s, r::Scene& scene, int i, const post::ListData& data,
                 const r::ViewDrawSettings& v, int type, int index, int count, int w, int h) {
  double x, y, pw, ph;
  if (viewNum(s, i, "View.AutoPosition") == 0) {
    x = viewNum(s, i, "View.PositionX"), y = viewNum(s, i, "View.PositionY");
    pw = viewNum(s, i, "View.Width"), ph = viewNum(s, i, "View.Height");
    if (x < 0) x += w;
    if (y < 0) y += h;
  } else {
    const double mx = 25, my = 5, ysep = 23, xsep = 80;
    x = mx + xsep, y = my + 3 * ysep;
    pw = w - 2 * mx - 2 * xsep, ph = h - 2 * my - 7 * ysep;
    if (count >= 2) {
      ph = (h - 3 * my - 12 * ysep) / 2;
      if (count > 2) pw = (w - 3 * mx - 4 * xsep) / 2, x += (index % 2) * (pw + mx + 2 * xsep);
      y += ((count > 2 ? index / 2 : index) % 2) * (ph + my + 5 * ysep);
    }
  }
  r::addPlot(scene, data, s.views[i].name(), v, type, x, y, pw, ph);
}

}  // namespace

bool isPicturePath(const std::string& path) {
  r::ImageFormat f;
  return r::imageFormatFromPath(path, f);
}

bool isUnsupportedPicturePath(const std::string& path) { return r::isUnsupportedImagePath(path); }

void checkPicturePath(const std::string& path) {
  r::ImageFormat format;
  if (r::imageFormatFromPath(path, format)) return;
  if (r::isUnsupportedImagePath(path))
    throw ScriptError(
        fmt::format("Print \"{}\": this picture format is not supported (geovm prints PNG, JPEG, "
                    "SVG, PDF and EPS)",
                    path));
  throw ScriptError(fmt::format(
      "Print \"{}\": unknown format (pictures: .png, .jpg, .svg, .pdf, .eps; or a mesh format)",
      path));
}

void printPicture(Session& s, const std::string& path, const std::string& formatName) {
  r::ImageFormat format;
  if (formatName.empty()) {
    checkPicturePath(path);
    r::imageFormatFromPath(path, format);
  } else if (!r::imageFormatFromPath("." + formatName, format)) {
    throw ScriptError(fmt::format("unknown picture format '{}'", formatName));
  }
  int w = int(num(s, "Print.Width")), h = int(num(s, "Print.Height"));
  if (w <= 0) w = int(num(s, "General.GraphicsWidth"));
  if (h <= 0) h = int(num(s, "General.GraphicsHeight"));
  if (w <= 0 || h <= 0 || w > 20000 || h > 20000)
    throw ScriptError(fmt::format("Print \"{}\": bad picture size {}x{}", path, w, h));

  // The box first (everything there is, shown or not, as Gmsh frames its scene).
  r::Scene box;
  r::GeometryDrawSettings none;
  none.points = none.curves = none.surfaces = false;
  r::addGeometry(box, s.model, none);
  r::addGeometry(box, s.occ, none);
  for (const mesh::MeshEntity& e : s.mesh.entities())
    for (size_t i = 0; i < e.numNodes(); ++i) box.extend(&e.xyz[3 * i]);
  auto views = visibleViews(s);
  for (const auto& [i, data] : views) r::extendByView(box, *data);
  const r::Camera cam(cameraSettings(s, box, w, h));

  r::Scene scene;
  const bool quality = num(s, "Print.Quality") != 0;
  if (quality) {
    r::addQualityMesh(scene, s.mesh, meshSettings(s), w, h);
  } else {
    r::GeometryDrawSettings g = geometrySettings(s);
    r::addGeometry(scene, s.model, g);
    r::addGeometry(scene, s.occ, g);
    r::addMesh(scene, s.mesh, meshSettings(s));
    int bars = 0, plots = 0;
    for (const auto& [i, data] : views) {
      if (viewNum(s, i, "View.Type") != 1)
        ++plots;
      else if (viewNum(s, i, "View.ShowScale") != 0 && data->numElements() > 0)
        ++bars;
    }
    int bar = 0, plot = 0;
    for (const auto& [i, data] : views) {
      r::ViewDrawSettings v = viewSettings(s, i);
      if (int type = int(viewNum(s, i, "View.Type")); type != 1) {
        addPlotView(s, scene, i, *data, v, type, plot++, plots, w, h);
        continue;
      }
      r::addView(scene, *data, s.views[i].name(), v, cam.pixelSize(), bar, bars, w, h);
      if (v.showScale && data->numElements() > 0) ++bar;
      if (!data->bbox.empty()) {  // View.Axes around the view's box
        const auto& b = data->bbox;
        const double vb[6] = {b.min[0], b.max[0], b.min[1], b.max[1], b.min[2], b.max[2]};
        r::addAxes(scene, cam, axesSettings(s, i, vb));
      }
    }
  }
  if (!box.empty()) {  // General.Axes around the model's box
    const double mb[6] = {box.min[0], box.max[0], box.min[1], box.max[1], box.min[2], box.max[2]};
    r::addAxes(scene, cam, axesSettings(s, -1, mb));
  }
  s.log.info(fmt::format("Writing '{}'...", path));
  r::renderToFile(scene, cam, renderSettings(s, format), path);
  s.log.info(fmt::format("Done writing '{}'", path));
}

}  // namespace geovm::stdlib
