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
// field is named "DistanceField". Entities of the OpenCASCADE kernel are not written
// (a clear error: Gmsh approximates them by splines).
#include "stdlib/geo_unrolled.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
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

// The points of Gmsh's model: the built-in kernel's and those only Gmsh's model still
// holds (geometry/stale_points.cpp), by tag.
std::map<int, const geo::Point*> modelPoints(const geo::Model& m) {
  std::map<int, const geo::Point*> pts;
  for (const auto& [t, p] : m.stalePoints()) pts[t] = &p;
  for (int t : m.tags(0)) pts[t] = &m.point(t);
  return pts;
}

void writePoints(std::string& out, const geo::Model& m) {
  const auto pts = modelPoints(m);
  std::map<double, std::string> params;
  for (const auto& [t, p] : pts) {
    const double lc = pointSize(*p);
    if (params.count(lc)) continue;
    std::string name = fmt::format("cl__{}", params.size() + 1);
    out += fmt::format("{} = {};\n", name, g16(lc));
    params.emplace(lc, std::move(name));
  }
  for (const auto& [t, p] : pts)
    out += fmt::format("Point({}) = {{{}, {}, {}, {}}};\n", t, g16(p->x.x()), g16(p->x.y()),
                       g16(p->x.z()), params.at(pointSize(*p)));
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
  if (const auto& t = a.transfinite) {
    out += fmt::format("Transfinite Line {{{}}} = {}", t->distribution > 0 ? c.tag : -c.tag,
                       std::max(t->numPoints, 2));  // at least 2, as Gmsh stores it
    const int kind = std::abs(t->distribution);
    if (kind == 1) out += " Using Progression ";
    if (kind == 2) out += " Using Bump ";
    out += g6(t->coef) + ";\n";
  }
  if (a.reverseMesh) out += fmt::format("Reverse Line {{{}}};\n", c.tag);
}

// `X {e} In Surface|Volume {host};` for what is embedded in host, points sorted by tag (a
// set in Gmsh), the others in the order given.
void writeEmbedded(std::string& out, const Session& s, int hostDim, int host) {
  static const char* const kNames[] = {"Point", "Line", "Surface"};
  const char* hostName = hostDim == 2 ? "Surface" : "Volume";
  const auto& emb = s.tables.mesh.embeddedIn(hostDim, host);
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

void writeSurface(std::string& out, const Session& s, const geo::Surface& f, Log& log) {
  if (!f.curves.empty()) {
    out += fmt::format("Curve Loop({}) = ", f.tag);
    for (size_t i = 0; i < f.curves.size(); ++i)
      out += fmt::format("{}{}", i ? ", " : "{", f.curves[i]);
    out += "};\n";
    // A plane surface on a PolarSphere is a parametric one for Gmsh, not a Plane, and one
    // made by a boundary-layer extrusion is of its own kind.
    if (f.type == geo::SurfaceType::Plane && !f.boundaryLayer &&
        s.model.surfaceGeom(f.tag).kind != geo::SurfaceGeom::Kind::OnSphere)
      out += fmt::format("Plane Surface({0}) = {{{0}}};\n", f.tag);
    else if (f.curves.size() == 3 || f.curves.size() == 4)
      out += fmt::format("Surface({0}) = {{{0}}};\n", f.tag);
    else  // Gmsh's error, a warning here: the rest of the file is written all the same
      log.warningf("Skipping surface {} in export", f.tag);
  }
  writeEmbedded(out, s, 2, f.tag);
  const geo::SurfaceAttributes& a = s.tables.mesh.surface(f.tag);
  if (a.transfinite)
    out += fmt::format("Transfinite Surface {{{}}}{};\n", f.tag, corners(a.transfinite->corners));
  if (a.recombine) out += fmt::format("Recombine Surface {{{}}};\n", f.tag);
  if (a.reverseMesh) out += fmt::format("Reverse Surface {{{}}};\n", f.tag);
}

void writeVolume(std::string& out, const Session& s, const geo::Volume& v) {
  if (!v.surfaces.empty()) {
    out += fmt::format("Surface Loop({}) = ", v.tag);
    for (size_t i = 0; i < v.surfaces.size(); ++i)
      out += fmt::format("{}{}", i ? ", " : "{", std::abs(v.surfaces[i]));
    out += fmt::format("}};\nVolume({0}) = {{{0}}};\n", v.tag);
  }
  writeEmbedded(out, s, 3, v.tag);
  const geo::VolumeAttributes& a = s.tables.mesh.volume(v.tag);
  if (a.transfinite)
    out += fmt::format("Transfinite Volume {{{}}}{};\n", v.tag, corners(*a.transfinite));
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
      if (s.model.exists(g.dim, std::abs(e)) ||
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
  if (!s.occ.empty())
    throw ScriptError(
        "writing OpenCASCADE entities to a .geo_unrolled file is not implemented yet (the "
        "built-in kernel's model is written; save the CAD model as .brep or .step)");
  const geo::Model& m = s.model;
  std::string out;
  writePoints(out, m);
  for (int t : m.tags(1)) writeCurve(out, m.curve(t), s.tables.mesh.curve(t), log);
  for (int t : m.tags(2)) writeSurface(out, s, m.surface(t), log);
  for (int t : m.tags(3)) writeVolume(out, s, m.volume(t));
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
