// The model as a .geo script (`-0`, `-o x.geo_unrolled`, `Save "x.geo_unrolled"`), as
// Gmsh 4.8.4's GModel::writeGEO writes it: the mesh sizes of the points as cl__N
// parameters, then the points, curves (each with its Transfinite/Reverse line), surfaces
// (curve loop, surface, embedded entities, Transfinite/Recombine/Reverse), volumes, the
// physical groups (named, or labelled with a variable whose value is the tag, as Gmsh
// does with its parser's symbols) and the size fields with all their options.
//
// Gmsh's quirks are kept so that the files are byte-identical: a surface's curves are
// written as one loop (holes included), all of a volume's surfaces as one shell, a Beta
// transfinite coefficient follows the number of points without a space, and a Distance
// field is named "DistanceField". The OpenCASCADE kernel's entities are written as
// Gmsh's OCC entities write themselves: lines, arcs of less than Pi, every other curve
// as a spline through Geometry.NumSubEdges - 1 of its points, faces as loops of their curves.
#include "stdlib/geo_unrolled.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <string_view>

#include "common/atomic_file.h"
#include "common/source_loc.h"

namespace geovm::stdlib {
namespace {

// printf's %.16g and %g, as Gmsh prints coordinates and transfinite coefficients.
std::string g16(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.16g", v);
  return buf;
}
std::string g6(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Gmsh's prescribed mesh size of a point: its size, MAX_LC when it has none.
double pointSize(const geo::Point& p) { return p.lc > 0 ? p.lc : 1e22; }

// A point of Gmsh's model: its position and prescribed mesh size.
struct UnrolledPoint {
  geo::Vec3 x;
  double lc;
};

// The points of Gmsh's model by tag: the built-in kernel's, those only Gmsh's model still
// holds (geometry/stale_points.cpp) and the OpenCASCADE kernel's (the built-in one's kept
// when both have a tag, as Gmsh's model keeps the entity added first).
std::map<int, UnrolledPoint> modelPoints(const Session& s) {
  const geo::Model& m = s.model;
  std::map<int, UnrolledPoint> pts;
  for (const auto& [t, p] : m.stalePoints()) pts[t] = {p.x, pointSize(p)};
  for (int t : m.tags(0)) pts[t] = {m.point(t).x, pointSize(m.point(t))};
  for (int t : s.occ.tags(0)) {
    const double lc = s.occ.pointSize(t);
    pts.emplace(t, UnrolledPoint{s.occ.point(t), lc > 0 ? lc : 1e22});
  }
  return pts;
}

void writePoints(std::string& out, const Session& s) {
  const auto pts = modelPoints(s);
  std::map<double, std::string> params;
  for (const auto& [t, p] : pts) {
    if (params.count(p.lc)) continue;
    std::string name = fmt::format("cl__{}", params.size() + 1);
    out += fmt::format("{} = {};\n", name, g16(p.lc));
    params.emplace(p.lc, std::move(name));
  }
  for (const auto& [t, p] : pts)
    out += fmt::format("Point({}) = {{{}, {}, {}, {}}};\n", t, g16(p.x.x()), g16(p.x.y()),
                       g16(p.x.z()), params.at(p.lc));
}

// A Nurbs curve: its points, knots and degree on three lines (no transfinite line, as Gmsh).
void writeNurbs(std::string& out, const geo::Curve& c) {
  out += fmt::format("Nurbs({}) = {{", c.tag);
  for (size_t i = 0; i < c.ctrl.size(); ++i) {
    out += fmt::format("{}{}", i ? ", " : "", c.ctrl[i]);
    if (i % 8 == 7 && i + 1 != c.ctrl.size()) out += "\n";
  }
  out += "}\n  Knots {";
  for (size_t j = 0; j < c.knots.size(); ++j) {
    out += (j ? ", " : "") + g16(c.knots[j]);
    if (j % 5 == 4 && j + 1 != c.knots.size()) out += "\n        ";
  }
  out += fmt::format("}}\n  Order {};\n", int(c.knots.size() - c.ctrl.size()) - 1);
}

// A curve's Transfinite and Reverse lines (a Beta coefficient printed straight after the
// number of points, as Gmsh).
void writeCurveAttributes(std::string& out, int tag, const geo::CurveAttributes& a) {
  if (const auto& t = a.transfinite) {
    out += fmt::format("Transfinite Line {{{}}} = {}", t->distribution > 0 ? tag : -tag,
                       std::max(t->numPoints, 2));  // at least 2, as Gmsh stores it
    const int kind = std::abs(t->distribution);
    if (kind == 1) out += " Using Progression ";
    if (kind == 2) out += " Using Bump ";
    out += g6(t->coef) + ";\n";
  }
  if (a.reverseMesh) out += fmt::format("Reverse Line {{{}}};\n", tag);
}

// A curve, then its Transfinite and Reverse lines (gmshEdge::writeGEO's layout: a newline
// after every 8th point; a Beta coefficient printed straight after the number of points).
void writeCurve(std::string& out, const geo::Curve& c, const geo::CurveAttributes& a, Log& log) {
  static const char* const kNames[] = {"Line",    "Circle", "Ellipse", "Spline",
                                       "BSpline", "Bezier", "Nurbs"};
  if (c.boundaryLayer) {  // Gmsh has no script form for them ("Unknown curve type 211")
    log.warningf("Curve {} (made by a boundary-layer extrusion) is not written, as Gmsh", c.tag);
    return;
  }
  if (c.type == geo::CurveType::Nurbs) return writeNurbs(out, c);
  out += fmt::format("{}({}) = ", kNames[int(c.type)], c.tag);
  std::vector<int> ctrl = c.ctrl;
  if (c.type == geo::CurveType::Ellipse && ctrl.size() == 3)  // the major point is the start
    ctrl.insert(ctrl.begin() + 2, ctrl[0]);
  for (size_t i = 0; i < ctrl.size(); ++i) {
    out += fmt::format("{}{}", i ? ", " : "{", ctrl[i]);
    if (i % 8 == 7) out += "\n";
  }
  out += "};\n";
  writeCurveAttributes(out, c.tag, a);
}

// An OpenCASCADE curve as Gmsh's OCCEdge::writeGEO writes it: a line by its end points,
// a circle arc of less than Pi by its centre (a new point), any other curve (a longer
// arc, a spline, a degenerated edge) as a spline through Geometry.NumSubEdges (40) - 1
// points evenly spaced in its parameter.
void writeOccCurve(std::string& out, const Session& s, int tag) {
  const geo::occ::Kernel& k = s.occ;
  const auto [b, e] = k.curveEndPoints(tag);
  const std::string type = k.curveTypeName(tag);
  const geo::ParamRange r = k.curveRange(tag);
  std::unique_ptr<geo::CurveShape> shape;
  if (k.curveForm(tag) != geo::CurveForm::Degenerate) shape = k.curveShape(tag);
  if (type == "Line") {
    out += fmt::format("Line({}) = {{{}, {}}};\n", tag, b, e);
  } else if (type == "Circle" && shape && r.max - r.min < M_PI) {
    // The centre of a circle parametrised by its angle: P(t) + P''(t).
    const double t = 0.5 * (r.min + r.max);
    const geo::Vec3 c = shape->point(t) + shape->d2(t);
    out += fmt::format("p{0} = newp;\nPoint(p{0} + 1) = {{{1}, {2}, {3}}};\n", tag, g16(c.x()),
                       g16(c.y()), g16(c.z()));
    out += fmt::format("Circle({0}) = {{{1}, p{0} + 1, {2}}};\n", tag, b, e);
  } else {
    // Geometry.NumSubEdges times GEdge's one segment
    const int kSegments = std::max(1, int(s.options.number("Geometry.NumSubEdges")));
    out += fmt::format("p{} = newp;\n", tag);
    for (int i = 1; i < kSegments; ++i) {
      const geo::Vec3 x = shape ? shape->point(r.min + double(i) / kSegments * (r.max - r.min))
                                : k.point(b);  // a pole
      out += fmt::format("Point(p{} + {}) = {{{}, {}, {}}};\n", tag, i, g16(x.x()), g16(x.y()),
                         g16(x.z()));
    }
    out += fmt::format("Spline({}) = {{{}", tag, b);
    for (int i = 1; i < kSegments; ++i) out += fmt::format(", p{} + {}", tag, i);
    out += fmt::format(", {}}};\n", e);
  }
  writeCurveAttributes(out, tag, s.tables.mesh.curve(tag));
}

// `X {e} In Surface|Volume {host};` for what is embedded in host, points sorted by tag (a
// set in Gmsh), the others in the order given.
void writeEmbedded(std::string& out, const Session& s, int hostDim, int host) {
  static const char* const kNames[] = {"Point", "Line", "Surface"};
  const char* hostName = hostDim == 2 ? "Surface" : "Volume";
  std::vector<geo::DimTag> emb;
  for (const auto& e : s.tables.mesh.embeddedIn(hostDim, host)) emb.push_back({e.dim, e.tag});
  if (!s.model.exists(hostDim, host) && s.occ.has(hostDim, host)) {  // OCC's internal ones
    const auto in = s.occ.internalEntities(hostDim, host);
    emb.insert(emb.end(), in.begin(), in.end());
  }
  for (int dim = hostDim - 1; dim >= 0; --dim) {
    std::vector<int> tags;
    for (const auto& e : emb)
      if (e.dim == dim && std::find(tags.begin(), tags.end(), std::abs(e.tag)) == tags.end())
        tags.push_back(std::abs(e.tag));
    if (dim == 0) std::sort(tags.begin(), tags.end());
    for (int t : tags)
      out += fmt::format("{} {{{}}} In {} {{{}}};\n", kNames[dim], t, hostName, host);
  }
}

// " = {c1,c2,..}" for transfinite corners (no spaces, as Gmsh), nothing when automatic.
std::string corners(const std::vector<int>& c) {
  if (c.empty()) return "";
  std::string s = " = {";
  for (size_t i = 0; i < c.size(); ++i) s += fmt::format("{}{}", i ? "," : "", c[i]);
  return s + "}";
}

// A surface's curves as one loop and its surface line (Plane Surface when `plane`), then
// its embedded entities and mesh attributes (GFace::writeGEO's layout).
void writeSurfaceLines(std::string& out, const Session& s, int tag, const std::vector<int>& curves,
                       bool plane, Log& log) {
  if (!curves.empty()) {
    out += fmt::format("Curve Loop({}) = ", tag);
    for (size_t i = 0; i < curves.size(); ++i)
      out += fmt::format("{}{}", i ? ", " : "{", curves[i]);
    out += "};\n";
    if (plane)
      out += fmt::format("Plane Surface({0}) = {{{0}}};\n", tag);
    else if (curves.size() == 3 || curves.size() == 4)
      out += fmt::format("Surface({0}) = {{{0}}};\n", tag);
    else  // Gmsh's error, a warning here: the rest of the file is written all the same
      log.warningf("Skipping surface {} in export", tag);
  }
  writeEmbedded(out, s, 2, tag);
  const geo::SurfaceAttributes& a = s.tables.mesh.surface(tag);
  if (a.transfinite)
    out += fmt::format("Transfinite Surface {{{}}}{};\n", tag, corners(a.transfinite->corners));
  if (a.recombine) out += fmt::format("Recombine Surface {{{}}};\n", tag);
  if (a.reverseMesh) out += fmt::format("Reverse Surface {{{}}};\n", tag);
}

void writeSurface(std::string& out, const Session& s, const geo::Surface& f, Log& log) {
  // A plane surface on a PolarSphere is a parametric one for Gmsh, not a Plane, and one
  // made by a boundary-layer extrusion is of its own kind.
  const bool plane = f.type == geo::SurfaceType::Plane && !f.boundaryLayer &&
                     s.model.surfaceGeom(f.tag).kind != geo::SurfaceGeom::Kind::OnSphere;
  writeSurfaceLines(out, s, f.tag, f.curves, plane, log);
}

// An OpenCASCADE face: the curves of all its wires, signed, as one loop, in the order of
// Gmsh's model (its GEdgeLoops: the kernel's oriented boundary).
void writeOccSurface(std::string& out, const Session& s, int tag, Log& log) {
  std::vector<int> curves;
  for (const geo::DimTag& c : s.occ.boundary({{2, tag}}, false, true, false))
    curves.push_back(c.tag);
  writeSurfaceLines(out, s, tag, curves, s.occ.surfaceTypeName(tag) == "Plane", log);
}

// A volume's surfaces (unsigned) as one shell, then its embedded entities and attributes.
void writeVolumeLines(std::string& out, const Session& s, int tag,
                      const std::vector<int>& surfaces) {
  if (!surfaces.empty()) {
    out += fmt::format("Surface Loop({}) = ", tag);
    for (size_t i = 0; i < surfaces.size(); ++i)
      out += fmt::format("{}{}", i ? ", " : "{", std::abs(surfaces[i]));
    out += fmt::format("}};\nVolume({0}) = {{{0}}};\n", tag);
  }
  writeEmbedded(out, s, 3, tag);
  const geo::VolumeAttributes& a = s.tables.mesh.volume(tag);
  if (a.transfinite)
    out += fmt::format("Transfinite Volume {{{}}}{};\n", tag, corners(*a.transfinite));
}

// An OpenCASCADE solid: the faces of its shells in the kernel's order, as Gmsh's model.
void writeOccVolume(std::string& out, const Session& s, int tag) {
  std::vector<int> surfaces;
  for (const geo::DimTag& f : s.occ.boundary({{3, tag}}, false, false, false))
    surfaces.push_back(f.tag);
  writeVolumeLines(out, s, tag, surfaces);
}

// Gmsh's "old-style" labels: for every value of every numeric variable (names in
// alphabetical order, later names winning), the variable's name by the value's integer
// part.
std::map<int, std::string> variableLabels(const Session& s) {
  std::map<std::string, const vm::Value*> vars;
  for (size_t i = 0; i < s.vm.globalCount(); ++i) {
    const vm::Global& g = s.vm.global(uint32_t(i));
    if (g.value.isNumeric()) vars[g.name] = &g.value;
  }
  std::map<int, std::string> labels;
  for (const auto& [name, v] : vars)
    for (double x : v->toNumVector())
      if (std::isfinite(x) && std::abs(x) < 2e9) labels[int(x)] = name;
  return labels;
}

// The physical groups, dimension by dimension, tag by tag, with their entities that exist
// in the model sorted by tag.
void writePhysicals(std::string& out, const Session& s) {
  static const char* const kNames[] = {"Physical Point", "Physical Line", "Physical Surface",
                                       "Physical Volume"};
  const auto labels = variableLabels(s);
  for (const auto& [key, g] : s.tables.physicals.all()) {
    std::set<int> ents;
    for (int e : g.entities)
      if (s.model.exists(g.dim, std::abs(e)) || s.occ.has(g.dim, std::abs(e)) ||
          (g.dim == 0 && s.model.stalePoints().count(std::abs(e))))
        ents.insert(std::abs(e));
    if (ents.empty()) continue;  // Gmsh's model has no group without entities
    std::string name;
    if (!g.name.empty())
      name = fmt::format("\"{}\"", g.name);
    else if (auto it = labels.find(g.tag); it != labels.end()) {
      out += fmt::format("{} = {};\n", it->second, g.tag);
      name = it->second;
    } else
      name = std::to_string(g.tag);
    out += fmt::format("{}({}) = {{", kNames[g.dim], name);
    bool first = true;
    for (int e : ents) out += fmt::format("{}{}", first ? "" : ", ", e), first = false;
    out += "};\n";
  }
}

// An option's value as Gmsh's FieldOption::getTextRepresentation prints it.
std::string fieldValueText(const mesh::FieldOptionSpec& o, const mesh::FieldValue& v) {
  using T = mesh::FieldOptionType;
  if (const auto* d = std::get_if<double>(&v)) {
    if (o.type == T::Number) return g16(*d);
    return fmt::format("{}", o.type == T::Boolean ? int(*d != 0) : int(*d));
  }
  if (const auto* l = std::get_if<std::vector<double>>(&v)) {
    std::string s = "{";
    for (size_t i = 0; i < l->size(); ++i)
      s +=
          (i ? ", " : "") + (o.type == T::NumberList ? g16((*l)[i]) : std::to_string(int((*l)[i])));
    return s + "}";
  }
  const std::string& str = std::get<std::string>(v);
  return o.type == T::Path ? str : "\"" + str + "\"";
}

// Options of Gmsh 4.12's fields that 4.8.4's do not have (not written, as 4.8.4 could not
// read them back): Sampling is 4.12's NumPointsPerCurve.
bool newerOption(std::string_view name) {
  return name == "Sampling" || name == "UseClosest" || name == "IncludeBoundary" ||
         name == "IncludeEmbedded";
}

// `Field[n] = Type;` and every option (deprecated spellings included, names in Gmsh's
// sorted order), then `Background Field`.
void writeFields(std::string& out, const Session& s) {
  for (const auto& [tag, def] : s.fields) {
    if (!def.type) continue;
    const std::string type = def.type->name;
    out += fmt::format("Field[{}] = {};\n", tag, type == "Distance" ? "DistanceField" : type);
    std::map<std::string, const mesh::FieldOptionSpec*> opts;
    for (const auto& o : def.type->options)
      if (!newerOption(o.name)) opts[o.name] = &o;
    for (const auto& [name, o] : opts) {
      const mesh::FieldOptionSpec* canon = o;
      if (o->canonical)
        for (const auto& c : def.type->options)
          if (std::string(c.name) == o->canonical) canon = &c;
      out += fmt::format("Field[{}].{} = {};\n", tag, name,
                         fieldValueText(*canon, def.get(canon->name, tag)));
    }
  }
  if (s.backgroundField > 0) out += fmt::format("Background Field = {};\n", s.backgroundField);
}

}  // namespace

std::string geoUnrolledText(const Session& s, Log& log) {
  const geo::Model& m = s.model;
  // Both kernels' entities by tag, dimension by dimension, the built-in one's first when
  // both have a tag (the entity Gmsh's model keeps).
  auto tags = [&](int dim) {
    std::set<int> t;
    for (int x : m.tags(dim)) t.insert(x);
    for (int x : s.occ.tags(dim)) t.insert(x);
    return t;
  };
  std::string out;
  writePoints(out, s);
  for (int t : tags(1))
    m.exists(1, t) ? writeCurve(out, m.curve(t), s.tables.mesh.curve(t), log)
                   : writeOccCurve(out, s, t);
  for (int t : tags(2))
    m.exists(2, t) ? writeSurface(out, s, m.surface(t), log) : writeOccSurface(out, s, t, log);
  for (int t : tags(3))
    m.exists(3, t) ? writeVolumeLines(out, s, t, m.volume(t).surfaces) : writeOccVolume(out, s, t);
  writePhysicals(out, s);
  writeFields(out, s);
  return out;
}

void writeGeoUnrolled(const Session& s, const std::string& path, Log& log) {
  const std::string text = geoUnrolledText(s, log);
  AtomicFile f;
  if (!f.open(path)) throw ScriptError(f.error());
  f.write(text);
  if (!f.commit()) throw ScriptError(f.error());
}

}  // namespace geovm::stdlib
