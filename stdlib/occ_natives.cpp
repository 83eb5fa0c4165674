// The OpenCASCADE commands (manual §2.2 with SetFactory("OpenCASCADE")): each native
// here takes over a command name of geo_natives.cpp and, without the OpenCASCADE
// factory, calls the built-in kernel's native; with it, it reads its arguments and
// makes one call of the session's geo::occ::Kernel. Also: the commands only this
// kernel has (Box, Sphere, Booleans, Fillet, ShapeFromFile...), SetFactory's tag
// counters, newp/newl/..., the entity queries on OCC entities, and Merge of CAD files.
#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <map>
#include <string>

#include "common/paths.h"
#include "stdlib/model_binding.h"

namespace geovm::stdlib {

using vm::Value;
using Args = std::span<Value>;
using geo::DimTag;
using geo::Vec3;

namespace {

// The built-in kernel's native of a command name.
vm::NativeFn builtin(const char* name) {
  static const std::map<std::string, vm::NativeFn> table = [] {
    std::map<std::string, vm::NativeFn> m;
    for (const vm::NativeReg& r : geoNatives()) m[r.name] = r.fn;
    for (const vm::NativeReg& r : geoQueryNatives()) m[r.name] = r.fn;
    return m;
  }();
  auto it = table.find(name);
  return it == table.end() ? nullptr : it->second;
}

geo::occ::OccSettings occSettings(const Session& s) {
  const Options& o = s.options;
  geo::occ::OccSettings g;
  g.tolerance = o.number("Geometry.Tolerance");
  g.toleranceBoolean = o.number("Geometry.ToleranceBoolean");
  g.autoFix = o.number("Geometry.OCCAutoFix") != 0;
  g.preserveNumbering = o.number("Geometry.OCCBooleanPreserveNumbering") != 0;
  g.unionUnify = o.number("Geometry.OCCUnionUnify") != 0;
  g.parallel = o.number("Geometry.OCCParallel") != 0;
  g.extrudeReturnLateral = o.number("Geometry.ExtrudeReturnLateralEntities") != 0;
  g.thruSectionsDegree = int(o.number("Geometry.OCCThruSectionsDegree"));
  g.scaling = o.number("Geometry.OCCScaling");
  g.targetUnit = o.string("Geometry.OCCTargetUnit");
  g.importLabels = o.number("Geometry.OCCImportLabels") != 0;
  g.fixDegenerated = o.number("Geometry.OCCFixDegenerated") != 0;
  g.fixSmallEdges = o.number("Geometry.OCCFixSmallEdges") != 0;
  g.fixSmallFaces = o.number("Geometry.OCCFixSmallFaces") != 0;
  g.sewFaces = o.number("Geometry.OCCSewFaces") != 0;
  g.makeSolids = o.number("Geometry.OCCMakeSolids") != 0;
  return g;
}

// Calls the built-in native `name` unless SetFactory("OpenCASCADE") is in effect.
#define BUILTIN_UNLESS_OCC(name)                                \
  if (!Session::of(vm).occFactory) return builtin(name)(vm, a); \
  Session& s = Session::of(vm);                                 \
  CommandArgs c = decodeCommand(a)

int tagOrNew(const CommandArgs& c, const char* what) { return entityTag(c, what); }

Vec3 v3(const std::vector<double>& p, size_t i) { return Vec3(p[i], p[i + 1], p[i + 2]); }

void arity(const std::vector<double>& p, size_t lo, size_t hi, const char* what) {
  if (p.size() < lo || p.size() > hi)
    throw ScriptError(
        lo == hi ? fmt::format("{} needs {} parameters, not {}", what, lo, p.size())
                 : fmt::format("{} needs {} to {} parameters, not {}", what, lo, hi, p.size()));
}

std::vector<DimTag> blockEntities(Session& s, const CommandArgs& c, size_t i, const char* what) {
  if (c.blocks.size() <= i) throw ScriptError(fmt::format("{} needs a block of entities", what));
  return selection(s, c.blocks[i], what);
}

// ---- elementary entities ------------------------------------------------------------

Value Point(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Point");
  int tag = tagOrNew(c, "Point");
  std::vector<double> x = c.rhs.nums("Point");
  arity(x, 3, 4, "Point");
  scalePoint(s, x);
  s.occ.addPoint(tag, v3(x, 0), x.size() == 4 ? x[3] : 0.);
  return result(c, {{0, tag}});
}

std::vector<int> asTags(const std::vector<double>& v) {
  std::vector<int> t;
  for (double d : v) t.push_back(toInt(d, "Tag"));
  return t;
}

Value Line(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Line");
  int tag = s.occ.addLine(tagOrNew(c, "Line"), c.rhs.ints("Line"));
  return result(c, {{1, tag}});
}

Value Circle(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Circle");
  int tag = tagOrNew(c, "Circle");
  std::vector<double> p = c.rhs.nums("Circle");
  if (p.size() == 3) {
    std::vector<int> t = asTags(p);
    tag = s.occ.addCircleArc(tag, t[0], t[1], t[2]);
  } else {
    arity(p, 4, 6, "Circle (3 points, or x, y, z, r[, angle1, angle2])");
    double a1 = p.size() == 6 ? p[4] : 0., a2 = p.size() == 6   ? p[5]
                                                : p.size() == 5 ? p[4]
                                                                : 2 * M_PI;
    tag = s.occ.addCircle(tag, v3(p, 0), p[3], a1, a2);
  }
  return result(c, {{1, tag}});
}

Value Ellipse(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Ellipse");
  int tag = tagOrNew(c, "Ellipse");
  std::vector<double> p = c.rhs.nums("Ellipse");
  // Three or four numbers are point tags; more are coordinates and radii.
  std::vector<int> t = p.size() <= 4 ? asTags(p) : std::vector<int>{};
  if (p.size() == 3) {
    tag = s.occ.addEllipseArc(tag, t[0], t[1], t[0], t[2], s.log);
  } else if (p.size() == 4) {
    tag = s.occ.addEllipseArc(tag, t[0], t[1], t[2], t[3], s.log);
  } else {
    arity(p, 5, 7, "Ellipse (4 points, or x, y, z, rx, ry[, angle1, angle2])");
    double a1 = p.size() == 7 ? p[5] : 0., a2 = p.size() == 7   ? p[6]
                                                : p.size() == 6 ? p[5]
                                                                : 2 * M_PI;
    tag = s.occ.addEllipse(tag, v3(p, 0), p[3], p[4], a1, a2);
  }
  return result(c, {{1, tag}});
}

Value Spline(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Spline");
  return result(
      c, {{1, s.occ.addSpline(tagOrNew(c, "Spline"), c.rhs.ints("Spline"), occSettings(s))}});
}

Value BSpline(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.BSpline");
  return result(
      c, {{1, s.occ.addBSpline(tagOrNew(c, "BSpline"), c.rhs.ints("BSpline"), occSettings(s))}});
}

// `Nurbs(t) = {points} Knots {..} Order d;`: the knot sequence's repeated values become
// multiplicities (within 1e-12, as Gmsh); the order is the degree with this kernel.
Value Nurbs(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Nurbs");
  const ClausePart* k = c.clause("Knots");
  const ClausePart* o = c.clause("Order");
  if (!k || !o) throw ScriptError("Nurbs needs its Knots {..} and Order");
  std::vector<double> knots;
  std::vector<int> mults;
  for (double x : k->args.nums("Nurbs")) {
    if (!knots.empty() && std::fabs(x - knots.back()) <= 1e-12)
      ++mults.back();
    else
      knots.push_back(x), mults.push_back(1);
  }
  const std::vector<double> order = o->args.nums("Nurbs");
  if (order.size() != 1) throw ScriptError("Nurbs: the Order is one number");
  return result(c, {{1, s.occ.addBSpline(tagOrNew(c, "Nurbs"), c.rhs.ints("Nurbs"), int(order[0]),
                                         {}, knots, mults, occSettings(s))}});
}

Value Bezier(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Bezier");
  return result(c, {{1, s.occ.addBezier(tagOrNew(c, "Bezier"), c.rhs.ints("Bezier"))}});
}

Value Wire(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  if (!s.occFactory) throw ScriptError("Wire needs SetFactory(\"OpenCASCADE\") (as in Gmsh)");
  CommandArgs c = decodeCommand(a);
  return result(c, {{-1, s.occ.addWire(tagOrNew(c, "Wire"), c.rhs.ints("Wire"), false)}});
}

Value CurveLoop(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Curve Loop");
  return result(c,
                {{-1, s.occ.addWire(tagOrNew(c, "Curve Loop"), c.rhs.ints("Curve Loop"), true)}});
}

Value PlaneSurface(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Plane Surface");
  return result(c, {{2, s.occ.addPlaneSurface(tagOrNew(c, "Plane Surface"),
                                              c.rhs.ints("Plane Surface"), occSettings(s))}});
}

// `Surface(t) = {loop} [Using Point{..}]`: a filling through the loop (and points);
// `In Sphere{p}` gives a point constraint with this kernel, as in Gmsh.
Value Surface(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Surface");
  int tag = tagOrNew(c, "Surface");
  std::vector<int> wires = c.rhs.ints("Surface");
  if (wires.size() != 1)
    throw ScriptError("Surface: an OpenCASCADE surface filling needs a single curve loop");
  std::vector<int> points;
  for (const char* k : {"Using Point", "In Sphere"})
    if (const ClausePart* p = c.clause(k)) points = p->args.ints("Surface");
  return result(c, {{2, s.occ.addSurfaceFilling(tag, std::abs(wires[0]), points, occSettings(s))}});
}

Value SurfaceLoop(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Surface Loop");
  int tag = s.occ.addSurfaceLoop(tagOrNew(c, "Surface Loop"), c.rhs.ints("Surface Loop"),
                                 c.hasClause("Using Sewing"), occSettings(s), s.log);
  return result(c, {{-2, tag}});
}

Value Volume(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Volume");
  return result(
      c, {{3, s.occ.addVolume(tagOrNew(c, "Volume"), c.rhs.ints("Volume"), occSettings(s))}});
}

// ---- primitives (this kernel only) -----------------------------------------------------

Session& occKernel(vm::VM& vm, const char* what) {
  Session& s = Session::of(vm);
  if (!s.occFactory)
    throw ScriptError(fmt::format("{} needs SetFactory(\"OpenCASCADE\") (as in Gmsh)", what));
  return s;
}

// `BSpline Surface(t) = {loop};` and `Bezier Surface(t) = {loop};` (this kernel only,
// as in Gmsh).
Value curvesFilling(vm::VM& vm, Args a, bool bezier) {
  const char* what = bezier ? "Bezier Surface" : "BSpline Surface";
  Session& s = occKernel(vm, what);
  CommandArgs c = decodeCommand(a);
  std::vector<int> wires = c.rhs.ints(what);
  if (wires.size() != 1) throw ScriptError(fmt::format("{} needs a single curve loop", what));
  return result(
      c,
      {{2, s.occ.addCurvesFilling(tagOrNew(c, what), std::abs(wires[0]), bezier, occSettings(s))}});
}
Value BSplineSurface(vm::VM& vm, Args a) { return curvesFilling(vm, a, false); }
Value BezierSurface(vm::VM& vm, Args a) { return curvesFilling(vm, a, true); }

// A primitive `Cmd(t) = {params};` of dimension dim made by `make(tag, params)`.
template <class Make>
Value primitive(vm::VM& vm, Args a, const char* what, int dim, size_t lo, size_t hi, Make make) {
  Session& s = occKernel(vm, what);
  CommandArgs c = decodeCommand(a);
  int tag = tagOrNew(c, what);
  std::vector<double> p = c.rhs.nums(what);
  arity(p, lo, hi, what);
  return result(c, {{dim, make(s.occ, tag, p)}});
}

Value Sphere(vm::VM& vm, Args a) {
  return primitive(
      vm, a, "Sphere", 3, 4, 7, [](geo::occ::Kernel& k, int t, const std::vector<double>& p) {
        return k.addSphere(t, v3(p, 0), p[3], p.size() > 4 ? p[4] : -M_PI / 2,
                           p.size() > 5 ? p[5] : M_PI / 2, p.size() > 6 ? p[6] : 2 * M_PI);
      });
}
Value Box(vm::VM& vm, Args a) {
  return primitive(vm, a, "Box", 3, 6, 6,
                   [](geo::occ::Kernel& k, int t, const std::vector<double>& p) {
                     return k.addBox(t, v3(p, 0), v3(p, 3));
                   });
}
Value Cylinder(vm::VM& vm, Args a) {
  return primitive(
      vm, a, "Cylinder", 3, 7, 8, [](geo::occ::Kernel& k, int t, const std::vector<double>& p) {
        return k.addCylinder(t, v3(p, 0), v3(p, 3), p[6], p.size() > 7 ? p[7] : 2 * M_PI);
      });
}
Value Torus(vm::VM& vm, Args a) {
  return primitive(vm, a, "Torus", 3, 5, 6,
                   [](geo::occ::Kernel& k, int t, const std::vector<double>& p) {
                     return k.addTorus(t, v3(p, 0), p[3], p[4], p.size() > 5 ? p[5] : 2 * M_PI);
                   });
}
Value Cone(vm::VM& vm, Args a) {
  return primitive(
      vm, a, "Cone", 3, 8, 9, [](geo::occ::Kernel& k, int t, const std::vector<double>& p) {
        return k.addCone(t, v3(p, 0), v3(p, 3), p[6], p[7], p.size() > 8 ? p[8] : 2 * M_PI);
      });
}
Value Wedge(vm::VM& vm, Args a) {
  return primitive(vm, a, "Wedge", 3, 6, 7,
                   [](geo::occ::Kernel& k, int t, const std::vector<double>& p) {
                     return k.addWedge(t, v3(p, 0), v3(p, 3), p.size() > 6 ? p[6] : 0.);
                   });
}
Value Rectangle(vm::VM& vm, Args a) {
  return primitive(vm, a, "Rectangle", 2, 5, 6,
                   [](geo::occ::Kernel& k, int t, const std::vector<double>& p) {
                     return k.addRectangle(t, v3(p, 0), p[3], p[4], p.size() > 5 ? p[5] : 0.);
                   });
}
Value Disk(vm::VM& vm, Args a) {
  return primitive(vm, a, "Disk", 2, 4, 5,
                   [](geo::occ::Kernel& k, int t, const std::vector<double>& p) {
                     return k.addDisk(t, v3(p, 0), p[3], p.size() > 4 ? p[4] : p[3]);
                   });
}

// `ThruSections(t) = {wires};` makes a volume; the value form `ThruSections{wires}`
// makes surfaces only (as Gmsh).
Value thruSections(vm::VM& vm, Args a, bool ruled) {
  const char* what = ruled ? "Ruled ThruSections" : "ThruSections";
  Session& s = occKernel(vm, what);
  CommandArgs c = decodeCommand(a);
  if (!c.tags.present)
    return result(c, s.occ.addThruSections(-1, c.args.ints(what), false, ruled, occSettings(s)));
  return result(
      c, s.occ.addThruSections(tagOrNew(c, what), c.rhs.ints(what), true, ruled, occSettings(s)));
}
Value ThruSections(vm::VM& vm, Args a) { return thruSections(vm, a, false); }
Value RuledThruSections(vm::VM& vm, Args a) { return thruSections(vm, a, true); }

// ---- transformations, copies, extrusions ------------------------------------------------

std::vector<std::vector<double>> items(const CommandArgs& c, const char* what) {
  std::vector<std::vector<double>> out;
  if (c.args.flat) {
    out.push_back(c.args.nums(what));
    return out;
  }
  for (const auto& v : c.args.values)
    out.push_back(vm::flattenNumbers(std::span<const Value>(&v, 1), what));
  return out;
}

Vec3 vec(const std::vector<double>& v, const char* what) {
  if (v.size() != 3)
    throw ScriptError(fmt::format("{}: expected 3 numbers, got {}", what, v.size()));
  return Vec3(v[0], v[1], v[2]);
}

Value transform(vm::VM& vm, Args a, const char* what) {
  BUILTIN_UNLESS_OCC(what == std::string("Translate")  ? "geo.Translate"
                     : what == std::string("Rotate")   ? "geo.Rotate"
                     : what == std::string("Dilate")   ? "geo.Dilate"
                     : what == std::string("Symmetry") ? "geo.Symmetry"
                                                       : "geo.Affine");
  std::vector<DimTag> ents = blockEntities(s, c, 0, what);
  auto it = items(c, what);
  std::string_view p = what;
  if (p == "Translate") {
    if (it.size() != 1) throw ScriptError("Translate needs {dx, dy, dz}");
    s.occ.translate(ents, vec(it[0], what));
  } else if (p == "Rotate") {
    if (it.size() != 3 || it[2].size() != 1)
      throw ScriptError("Rotate needs {{ax, ay, az}, {px, py, pz}, angle}");
    s.occ.rotate(ents, vec(it[1], what), vec(it[0], what), it[2][0]);
  } else if (p == "Dilate") {
    if (it.size() != 2)
      throw ScriptError("Dilate needs {{cx, cy, cz}, factor} or {{cx, cy, cz}, {fx, fy, fz}}");
    Vec3 o = vec(it[0], what), f = it[1].size() == 1 ? Vec3::Constant(it[1][0]) : vec(it[1], what);
    s.occ.affine(ents, {f.x(), 0, 0, o.x() * (1 - f.x()), 0, f.y(), 0, o.y() * (1 - f.y()), 0, 0,
                        f.z(), o.z() * (1 - f.z())});
  } else if (p == "Symmetry") {
    std::vector<double> v = c.args.nums(what);
    if (v.size() != 4) throw ScriptError("Symmetry needs {a, b, c, d}");
    double n = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    double f = -2.0 / (n ? n : 1e-12);
    const double A = v[0], B = v[1], C = v[2], D = v[3];
    s.occ.affine(ents, {1 + A * A * f, A * B * f, A * C * f, A * D * f, A * B * f, 1 + B * B * f,
                        B * C * f, B * D * f, A * C * f, B * C * f, 1 + C * C * f, C * D * f});
  } else {
    std::vector<double> v = c.args.nums(what);
    if (v.size() != 12 && v.size() != 16) throw ScriptError("Affine needs 12 or 16 numbers");
    geo::AffineMap m;
    for (int i = 0; i < 12; ++i) m[i] = v[i];
    s.occ.affine(ents, m);
  }
  return result(c, ents);
}

Value Translate(vm::VM& vm, Args a) { return transform(vm, a, "Translate"); }
Value Rotate(vm::VM& vm, Args a) { return transform(vm, a, "Rotate"); }
Value Dilate(vm::VM& vm, Args a) { return transform(vm, a, "Dilate"); }
Value Symmetry(vm::VM& vm, Args a) { return transform(vm, a, "Symmetry"); }
Value Affine(vm::VM& vm, Args a) { return transform(vm, a, "Affine"); }

Value Duplicata(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Duplicata");
  std::vector<DimTag> ents;
  for (const ItemBlock& b : c.blocks) {
    auto e = selection(s, b, "Duplicata");
    ents.insert(ents.end(), e.begin(), e.end());
  }
  return result(c, s.occ.copy(ents));
}

Value Extrude(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Extrude");
  std::vector<DimTag> ents = blockEntities(s, c, 0, "Extrude");
  geo::occ::OccSettings os = occSettings(s);
  // Layers/Recombine: as Gmsh, the swept shapes record them and the mesh is extruded
  // layer by layer from the sources' (the swept entities are the same without them;
  // pipes, Using Wire, record nothing, as in Gmsh).
  geo::ExtrudeLayers layers;
  bool mesh = false;
  for (const ItemBlock& b : c.blocks) mesh = extrudeLayers(b, layers) || mesh;
  const geo::ExtrudeLayers* l = mesh && layers.enabled ? &layers : nullptr;
  if (const ClausePart* w = c.clause("Using Wire")) {
    std::vector<int> t = w->args.ints("Extrude");
    if (t.size() != 1) throw ScriptError("Extrude: Using Wire needs one wire");
    return result(c, s.occ.pipe(ents, t[0], os));
  }
  if (!c.args.present)
    throw ScriptError(
        "Extrude: boundary-layer extrusions of OpenCASCADE entities are not implemented yet");
  auto it = items(c, "Extrude");
  if (it.size() == 1) return result(c, s.occ.extrude(ents, vec(it[0], "Extrude"), os, l));
  if (it.size() == 3 && it[2].size() == 1) {
    if (l && it[2][0] >= 2 * M_PI)
      s.log.warning(vm.currentLoc(), "Extruded meshes by revolution only for angle < 2*Pi");
    return result(
        c, s.occ.revolve(ents, vec(it[1], "Extrude"), vec(it[0], "Extrude"), it[2][0], os, l));
  }
  if (it.size() == 4)
    throw ScriptError(
        "Extrude: twisting extrusions are not available with OpenCASCADE (as in Gmsh)");
  throw ScriptError("Extrude needs {dx, dy, dz} or {{axis}, {point}, angle}");
}

// ---- booleans, fillets --------------------------------------------------------------------

// The Delete flag of a boolean block (`Delete;`, `Delete e;`, `Recursive Delete;`).
bool deleteFlag(const ItemBlock& b) {
  for (const Item& it : b)
    if (it.kind == "Delete" || it.kind == "Recursive Delete") {
      if (it.list.empty()) return true;
      std::vector<double> v = it.list.nums("Delete");
      return v.empty() || v[0] != 0;
    }
  return false;
}

Value booleanCommand(vm::VM& vm, Args a, geo::occ::BooleanOp op, const char* what) {
  Session& s = occKernel(vm, what);
  CommandArgs c = decodeCommand(a);
  std::vector<DimTag> objects = blockEntities(s, c, 0, what), tools;
  if (c.blocks.size() > 1) tools = selection(s, c.blocks[1], what);
  int tag = c.tags.present && c.tags.size() ? entityTag(c, what) : -1;
  bool delObj = deleteFlag(c.blocks[0]), delTool = c.blocks.size() > 1 && deleteFlag(c.blocks[1]);
  std::vector<DimTag> out =
      s.occ.booleanOp(op, tag, objects, tools, delObj, delTool, occSettings(s), s.log);
  return result(c, out);
}

Value BooleanUnion(vm::VM& vm, Args a) {
  return booleanCommand(vm, a, geo::occ::BooleanOp::Union, "BooleanUnion");
}
Value BooleanIntersection(vm::VM& vm, Args a) {
  return booleanCommand(vm, a, geo::occ::BooleanOp::Intersection, "BooleanIntersection");
}
Value BooleanDifference(vm::VM& vm, Args a) {
  return booleanCommand(vm, a, geo::occ::BooleanOp::Difference, "BooleanDifference");
}
Value BooleanFragments(vm::VM& vm, Args a) {
  return booleanCommand(vm, a, geo::occ::BooleanOp::Fragments, "BooleanFragments");
}

std::vector<double> listPart(const CommandArgs& c, size_t i, const char* what) {
  if (c.lists.size() <= i) throw ScriptError(fmt::format("{}: missing list {}", what, i + 2));
  return vm::flattenNumbers(c.lists.values.subspan(i, 1), what);
}

Value Fillet(vm::VM& vm, Args a) {
  Session& s = occKernel(vm, "Fillet");
  CommandArgs c = decodeCommand(a);
  std::vector<int> vols = c.args.ints("Fillet"), curves = asTags(listPart(c, 0, "Fillet"));
  return result(c, s.occ.fillet(vols, curves, listPart(c, 1, "Fillet"), true, occSettings(s)));
}

Value Chamfer(vm::VM& vm, Args a) {
  Session& s = occKernel(vm, "Chamfer");
  CommandArgs c = decodeCommand(a);
  std::vector<int> vols = c.args.ints("Chamfer"), curves = asTags(listPart(c, 0, "Chamfer")),
                   surfs = asTags(listPart(c, 1, "Chamfer"));
  return result(
      c, s.occ.chamfer(vols, curves, surfs, listPart(c, 2, "Chamfer"), true, occSettings(s)));
}

// `ThickSolid(t) = {solid, offset, faces to open..};`
Value ThickSolid(vm::VM& vm, Args a) {
  Session& s = occKernel(vm, "ThickSolid");
  CommandArgs c = decodeCommand(a);
  std::vector<double> p = c.rhs.nums("ThickSolid");
  if (p.size() < 2) throw ScriptError("ThickSolid needs a volume and an offset");
  std::vector<int> faces;
  for (size_t i = 2; i < p.size(); ++i) faces.push_back(int(p[i]));
  return result(
      c, s.occ.thickSolid(tagOrNew(c, "ThickSolid"), int(p[0]), faces, p[1], occSettings(s)));
}

Value ShapeFromFile(vm::VM& vm, Args a) {
  Session& s = occKernel(vm, "ShapeFromFile");
  CommandArgs c = decodeCommand(a);
  if (c.tags.size() != 1 || !c.tags.item(0).isStr())
    throw ScriptError("ShapeFromFile needs a file name");
  std::string path = vm.scriptPath(c.tags.item(0).str(), "ShapeFromFile");
  return result(c, s.occ.importShapes(path, true, occSettings(s), s.log));
}

// ---- queries, deletion, tags ---------------------------------------------------------------

std::vector<DimTag> allBlocks(Session& s, const CommandArgs& c, const char* what) {
  std::vector<DimTag> ents;
  for (const ItemBlock& b : c.blocks) {
    auto e = selection(s, b, what);
    ents.insert(ents.end(), e.begin(), e.end());
  }
  return ents;
}

// Boundary / CombinedBoundary / PointsOf on OCC entities (Gmsh computes them on its
// model, whatever the factory); the built-in kernel's otherwise.
Value boundaryCommand(vm::VM& vm, Args a, const char* name, bool combined, bool points) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  std::vector<DimTag> ents = allBlocks(s, c, name + 4);
  size_t inOcc = 0;
  for (const DimTag& e : ents) inOcc += s.occ.has(e.dim, std::abs(e.tag));
  if (inOcc == 0) return builtin(name)(vm, a);
  if (inOcc != ents.size())
    throw ScriptError(
        fmt::format("{} of entities of both kernels at once is not implemented yet", name + 4));
  synchronizeOcc(s);
  return result(c, s.occ.boundary(ents, combined, true, points));
}

Value Boundary(vm::VM& vm, Args a) { return boundaryCommand(vm, a, "geo.Boundary", false, false); }
Value CombinedBoundary(vm::VM& vm, Args a) {
  return boundaryCommand(vm, a, "geo.CombinedBoundary", true, false);
}
Value PointsOf(vm::VM& vm, Args a) { return boundaryCommand(vm, a, "geo.PointsOf", false, true); }

Value Delete(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  if (c.blocks.empty() && !c.args.present) s.occ.clear();
  if (!s.occFactory || (c.blocks.empty() && !c.args.present))
    return builtin(c.phrase == "Recursive Delete" ? "geo.Recursive Delete" : "geo.Delete")(vm, a);
  s.occ.remove(allBlocks(s, c, "Delete"), c.phrase == "Recursive Delete");
  return {};
}

Value DeleteModel(vm::VM& vm, Args a) {
  Session::of(vm).occ.clear();
  return builtin("geo.Delete Model")(vm, a);
}

Value Coherence(vm::VM& vm, Args a) {
  BUILTIN_UNLESS_OCC("geo.Coherence");
  s.occ.removeAllDuplicates(occSettings(s), s.log);
  return {};
}

// HealShapes; (Gmsh 4.12's grammar): every OpenCASCADE entity healed together by the
// Geometry.OCCFix*/OCCSewFaces/OCCMakeSolids steps and bound anew.
Value HealShapes(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  decodeCommand(a);
  if (!s.occFactory)
    throw ScriptError("HealShapes only available with OpenCASCADE geometry kernel");
  s.occ.healShapes(occSettings(s), s.log);
  return {};
}

// SetFactory: also carries the highest tags over from one kernel to the other, as Gmsh.
Value SetFactory(vm::VM& vm, Args a) {
  Value r = builtin("geo.SetFactory")(vm, a);
  Session& s = Session::of(vm);
  for (int d = -2; d <= 3; ++d) {
    int m = std::max(s.occ.maxTag(d), s.model.maxTag(d));
    if (s.occFactory)
      s.occ.setMaxTag(d, m);
    else
      s.model.setMaxTag(d, m);
  }
  return r;
}

// newp ... newv: past the highest tag of both kernels (Gmsh's NEWPOINT ...).
Value newTag(vm::VM& vm, Args a, const char* name, int dim) {
  Session& s = Session::of(vm);
  double t = vm::toNumber(builtin(name)(vm, a), name);
  // newreg (and, with Geometry.OldNewReg, all but newp): every dimension but points.
  if (dim == 99 || (dim != 0 && s.options.number("Geometry.OldNewReg") != 0))
    for (int d : {-2, -1, 1, 2, 3}) t = std::max(t, double(s.occ.maxTag(d) + 1));
  return dim == 99 ? t : std::max(t, double(s.occ.maxTag(dim) + 1));
}
Value newp(vm::VM& vm, Args a) { return newTag(vm, a, "newp", 0); }
Value newl(vm::VM& vm, Args a) { return newTag(vm, a, "newl", 1); }
Value newll(vm::VM& vm, Args a) { return newTag(vm, a, "newll", -1); }
Value news(vm::VM& vm, Args a) { return newTag(vm, a, "news", 2); }
Value newsl(vm::VM& vm, Args a) { return newTag(vm, a, "newsl", -2); }
Value newv(vm::VM& vm, Args a) { return newTag(vm, a, "newv", 3); }
Value newreg(vm::VM& vm, Args a) { return newTag(vm, a, "newreg", 99); }

Value numbers(std::vector<double> v) { return Value::makeNumList(std::move(v)); }

// An entity's box for the queries, as Gmsh's: with Geometry.OCCBoundsUseStl, from its
// faces' triangulation shrunk by the deflection (min > max on flat sides then, which
// `X In BoundingBox` compares as such and `BoundingBox X{..}` puts back in order); a
// point's own box for `BoundingBox Point{..}` (`inBox` false).
geo::BoundingBox queryBounds(const Session& s, int dim, int tag, bool inBox) {
  const Options& o = s.options;
  if (o.number("Geometry.OCCBoundsUseStl") == 0 || (dim == 0 && !inBox))
    return s.occ.boundingBox(dim, tag);
  return s.occ.stlBoundingBox(dim, tag, o.number("Mesh.StlLinearDeflection"),
                              o.number("Mesh.StlAngularDeflection"),
                              o.number("Geometry.OCCDisableStl") == 0);
}

// geo.query(phrase, all, name, list) on OCC entities; the built-in one otherwise.
Value query(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  if (s.occ.empty()) return builtin("geo.query")(vm, a);
  std::string phrase = vm::toString(a[0], "query");
  std::string_view p = phrase;
  bool all = vm::toNumber(a[1], "query") != 0;
  if (p.starts_with("Physical ") || p.starts_with("Name of ")) return builtin("geo.query")(vm, a);
  if (a[2].isStr()) all = true;  // `Surface "..."`: every tag, as {:} (Gmsh 4.8.4)
  // The list is read as tags only by the queries that take tags (a bounding box's
  // coordinates, such as -1e10, are not tags).
  const bool inBox = p.ends_with(" In BoundingBox");
  std::vector<int> tags = inBox || all ? std::vector<int>{} : asTags(a[3].toNumVector());
  int dim = p.find(' ') == std::string_view::npos ? dimOfWord(p) : -1;
  if (dim >= 0) {
    if (all) {
      std::vector<double> out;
      for (int t : allTags(s, dim)) out.push_back(t);
      return numbers(out);
    }
    if (dim != 0 || tags.empty() || !s.occ.has(0, tags[0])) return builtin("geo.query")(vm, a);
    std::vector<double> out;
    for (int t : tags) {
      Vec3 x = s.occ.point(t);
      out.insert(out.end(), {x.x(), x.y(), x.z()});
    }
    return numbers(out);
  }
  size_t sp = p.find(' ');
  std::string_view op = p.substr(0, sp),
                   word = sp == std::string_view::npos ? "" : p.substr(sp + 1);
  int qdim = dimOfWord(word);
  if (inBox) {
    std::vector<double> b = a[3].toNumVector();
    int d = dimOfWord(p.substr(0, p.find(' ')));
    if (b.size() != 6 || d < 0) return builtin("geo.query")(vm, a);
    synchronizeOcc(s);
    std::vector<double> out;
    for (int t : allTags(s, d)) {
      if (!s.occ.has(d, t)) continue;
      geo::BoundingBox e = queryBounds(s, d, t, true);
      if (e.min.x() >= b[0] && e.min.y() >= b[1] && e.min.z() >= b[2] && e.max.x() <= b[3] &&
          e.max.y() <= b[4] && e.max.z() <= b[5])
        out.push_back(t);
    }
    return numbers(out);
  }
  if (qdim < 0 || op == "Parent") return builtin("geo.query")(vm, a);  // partition entities
  if (all) tags = allTags(s, qdim);
  bool occ = !tags.empty();
  for (int t : tags) occ = occ && s.occ.has(qdim, t);
  if (!occ) return builtin("geo.query")(vm, a);
  if (op == "BoundingBox") {
    geo::BoundingBox box;
    for (int t : tags) {
      geo::BoundingBox e = queryBounds(s, qdim, t, false);
      if (e.min.x() < 1e300) box.add(e.min), box.add(e.max);  // a shrunk box stays in
    }
    if (box.empty()) return numbers({});
    return numbers({box.min.x(), box.min.y(), box.min.z(), box.max.x(), box.max.y(), box.max.z()});
  }
  if (tags.size() != 1) throw ScriptError(fmt::format("{} needs one entity", phrase));
  if (op == "Mass") return s.occ.mass(qdim, tags[0]);
  if (op == "CenterOfMass") {
    Vec3 x = s.occ.centerOfMass(qdim, tags[0]);
    return numbers({x.x(), x.y(), x.z()});
  }
  return builtin("geo.query")(vm, a);
}

const vm::NativeReg kOccNatives[] = {
    {"geo.Point", 1, -1, Point},
    {"geo.Line", 1, -1, Line},
    {"geo.Circle", 1, -1, Circle},
    {"geo.Ellipse", 1, -1, Ellipse},
    {"geo.Spline", 1, -1, Spline},
    {"geo.BSpline", 1, -1, BSpline},
    {"geo.Bezier", 1, -1, Bezier},
    {"geo.Nurbs", 1, -1, Nurbs},
    {"geo.Wire", 1, -1, Wire},
    {"geo.Curve Loop", 1, -1, CurveLoop},
    {"geo.Plane Surface", 1, -1, PlaneSurface},
    {"geo.Surface", 1, -1, Surface},
    {"geo.BSpline Surface", 1, -1, BSplineSurface},
    {"geo.Bezier Surface", 1, -1, BezierSurface},
    {"geo.Surface Loop", 1, -1, SurfaceLoop},
    {"geo.Volume", 1, -1, Volume},
    {"geo.Sphere", 1, -1, Sphere},
    {"geo.Box", 1, -1, Box},
    {"geo.Cylinder", 1, -1, Cylinder},
    {"geo.Torus", 1, -1, Torus},
    {"geo.Cone", 1, -1, Cone},
    {"geo.Wedge", 1, -1, Wedge},
    {"geo.Rectangle", 1, -1, Rectangle},
    {"geo.Disk", 1, -1, Disk},
    {"geo.ThruSections", 1, -1, ThruSections},
    {"geo.Ruled ThruSections", 1, -1, RuledThruSections},
    {"geo.Translate", 1, -1, Translate},
    {"geo.Rotate", 1, -1, Rotate},
    {"geo.Dilate", 1, -1, Dilate},
    {"geo.Symmetry", 1, -1, Symmetry},
    {"geo.Affine", 1, -1, Affine},
    {"geo.Duplicata", 1, -1, Duplicata},
    {"geo.Extrude", 1, -1, Extrude},
    {"geo.BooleanUnion", 1, -1, BooleanUnion},
    {"geo.BooleanIntersection", 1, -1, BooleanIntersection},
    {"geo.BooleanDifference", 1, -1, BooleanDifference},
    {"geo.BooleanFragments", 1, -1, BooleanFragments},
    {"geo.Fillet", 1, -1, Fillet},
    {"geo.Chamfer", 1, -1, Chamfer},
    {"geo.ThickSolid", 1, -1, ThickSolid},
    {"geo.ShapeFromFile", 1, -1, ShapeFromFile},
    {"geo.Boundary", 1, -1, Boundary},
    {"geo.CombinedBoundary", 1, -1, CombinedBoundary},
    {"geo.PointsOf", 1, -1, PointsOf},
    {"geo.Delete", 1, -1, Delete},
    {"geo.Recursive Delete", 1, -1, Delete},
    {"geo.Delete Model", 1, -1, DeleteModel},
    {"geo.Coherence", 1, -1, Coherence},
    {"geo.HealShapes", 1, -1, HealShapes},
    {"geo.SetFactory", 1, -1, SetFactory},
    {"geo.query", 4, 4, query},
    {"newp", 0, 0, newp},
    {"newl", 0, 0, newl},
    {"newc", 0, 0, newl},
    {"newll", 0, 0, newll},
    {"newcl", 0, 0, newll},
    {"news", 0, 0, news},
    {"newsl", 0, 0, newsl},
    {"newv", 0, 0, newv},
    {"newreg", 0, 0, newreg},
};

}  // namespace

std::span<const vm::NativeReg> occNatives() { return kOccNatives; }

void registerOccReaders(Session& s) {
  auto read = [](Session& s, const std::string& path) {
    s.log.infof("Reading '{}'...", path);
    s.occ.importShapes(path, false, occSettings(s), s.log);
    s.log.infof("Done reading '{}'", path);
  };
  for (const char* ext :
       {".step", ".stp", ".iges", ".igs", ".brep", ".STEP", ".STP", ".IGES", ".IGS", ".BREP"})
    s.readers[ext] = read;
}

}  // namespace geovm::stdlib
