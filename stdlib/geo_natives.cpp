// The geometry natives: the built-in kernel's commands of manual §2.2 (points, curves,
// loops, surfaces, volumes, physical groups, transformations, Duplicata, Extrude,
// Boundary, Delete, Coherence, Hide/Show, SetFactory), the entity queries (Point{1},
// Curve{:}, Physical Surface{2}, BoundingBox..., Mass...) and newp/newl/... . Each reads
// its arguments through stdlib/command_args.h and makes one call of geo::Model (the
// session's model). The meshing-attribute commands are in mesh_attribute_natives.cpp.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "stdlib/model_binding.h"
#include "stdlib/post_binding.h"

namespace geovm::stdlib {

using vm::Value;
using Args = std::span<Value>;

namespace {

const char* entityWord(int dim) {
  return dim == 0 ? "point" : dim == 1 ? "curve" : dim == 2 ? "surface" : "volume";
}

// ---- creation ---------------------------------------------------------------------

Value Point(vm::VM& vm, Args a) {
  Session& s = builtinKernel(vm, "Point");
  CommandArgs c = decodeCommand(a);
  int tag = entityTag(c, "Point");
  std::vector<double> x = c.rhs.nums("Point");
  if (x.size() != 3 && x.size() != 4)
    throw ScriptError(fmt::format(
        "Point {} needs 3 coordinates and an optional mesh size, not {} values", tag, x.size()));
  scalePoint(s, x);
  s.model.addPoint(tag, geo::Vec3(x[0], x[1], x[2]), x.size() == 4 ? x[3] : 0.);
  return result(c, {{0, tag}});
}

Value curveCommand(vm::VM& vm, Args a, geo::CurveType type, const char* what) {
  Session& s = builtinKernel(vm, what);
  CommandArgs c = decodeCommand(a);
  int tag = entityTag(c, what);
  std::vector<int> pts = c.rhs.ints(what);
  const ClausePart* plane = c.clause("Plane");
  geo::Vec3 normal;
  if (plane) {
    std::vector<double> n = plane->args.nums(what);
    if (n.size() != 3) throw ScriptError(fmt::format("{} {}: Plane needs 3 numbers", what, tag));
    normal = geo::Vec3(n[0], n[1], n[2]);
  }
  if (type == geo::CurveType::Circle) {
    geo::GeoSettings gs = geoSettings(s);
    if (pts.size() != 3)
      throw ScriptError(
          fmt::format("Circle {} needs 3 points (start, center, end), not {}", tag, pts.size()));
    s.model.addCircleArc(tag, pts[0], pts[1], pts[2], plane ? &normal : nullptr, gs);
  } else if (type == geo::CurveType::Ellipse) {
    geo::GeoSettings gs = geoSettings(s);
    if (pts.size() == 3)
      s.model.addEllipseArc(tag, pts[0], pts[1], pts[0], pts[2], plane ? &normal : nullptr, gs);
    else if (pts.size() == 4)
      s.model.addEllipseArc(tag, pts[0], pts[1], pts[2], pts[3], plane ? &normal : nullptr, gs);
    else
      throw ScriptError(fmt::format("Ellipse {} needs 3 or 4 points, not {}", tag, pts.size()));
  } else if (type == geo::CurveType::Nurbs) {
    const ClausePart* knots = c.clause("Knots");
    if (!knots) throw ScriptError(fmt::format("Nurbs {} needs its Knots {{..}}", tag));
    s.model.addNurbs(tag, pts, knots->args.nums(what));
  } else {
    s.model.addCurve(tag, type, pts);
  }
  return result(c, {{1, tag}});
}

Value Line(vm::VM& vm, Args a) { return curveCommand(vm, a, geo::CurveType::Line, "Line"); }
Value Spline(vm::VM& vm, Args a) { return curveCommand(vm, a, geo::CurveType::Spline, "Spline"); }
Value BSpline(vm::VM& vm, Args a) {
  return curveCommand(vm, a, geo::CurveType::BSpline, "BSpline");
}
Value Bezier(vm::VM& vm, Args a) { return curveCommand(vm, a, geo::CurveType::Bezier, "Bezier"); }
Value Nurbs(vm::VM& vm, Args a) { return curveCommand(vm, a, geo::CurveType::Nurbs, "Nurbs"); }

// Compound Spline(t) = {curves} Using n; / Compound BSpline: a spline (or B-spline)
// through the curves' end points and n - 1 samples of each curve.
Value compoundSpline(vm::VM& vm, Args a, geo::CurveType type, const char* what) {
  Session& s = builtinKernel(vm, what);
  CommandArgs c = decodeCommand(a);
  const int tag = entityTag(c, what);
  const ClausePart* n = c.clause("Using");
  std::vector<int> intervals = n ? n->args.ints(what) : std::vector<int>{};
  if (intervals.size() != 1) throw ScriptError(fmt::format("{} {} needs Using n", what, tag));
  s.model.addCompoundSpline(tag, type, c.rhs.ints(what), intervals[0]);
  return result(c, {{1, tag}});
}
Value CompoundSpline(vm::VM& vm, Args a) {
  return compoundSpline(vm, a, geo::CurveType::Spline, "Compound Spline");
}
Value CompoundBSpline(vm::VM& vm, Args a) {
  return compoundSpline(vm, a, geo::CurveType::BSpline, "Compound BSpline");
}
Value Circle(vm::VM& vm, Args a) { return curveCommand(vm, a, geo::CurveType::Circle, "Circle"); }
Value Ellipse(vm::VM& vm, Args a) {
  return curveCommand(vm, a, geo::CurveType::Ellipse, "Ellipse");
}

// `Cmd(tag) = {tags};` creating one entity of dimension `dim` (-1 curve loops, -2
// surface loops) with `add(model, tag, tags)`.
template <class Add>
Value tagListCommand(vm::VM& vm, Args a, const char* what, int dim, Add add) {
  Session& s = builtinKernel(vm, what);
  CommandArgs c = decodeCommand(a);
  int tag = entityTag(c, what);
  add(s.model, tag, c.rhs.ints(what));
  return result(c, {{dim, tag}});
}

Value CurveLoop(vm::VM& vm, Args a) {
  return tagListCommand(
      vm, a, "Curve Loop", -1,
      [](geo::Model& m, int t, const std::vector<int>& l) { m.addCurveLoop(t, l); });
}

Value PlaneSurface(vm::VM& vm, Args a) {
  return tagListCommand(
      vm, a, "Plane Surface", 2,
      [](geo::Model& m, int t, const std::vector<int>& l) { m.addPlaneSurface(t, l); });
}

Value Surface(vm::VM& vm, Args a) {
  Session& s = builtinKernel(vm, "Surface");
  CommandArgs c = decodeCommand(a);
  int tag = entityTag(c, "Surface");
  int center = -1;  // none (0 is a point tag)
  if (const ClausePart* k = c.clause("In Sphere")) {
    std::vector<int> p = k->args.ints("Surface");
    if (p.size() != 1) throw ScriptError(fmt::format("Surface {}: In Sphere needs one point", tag));
    center = p[0];
  }
  if (c.hasClause("Using Point"))
    throw ScriptError(
        "Surface ... Using Point needs the OpenCASCADE kernel, which is not implemented yet");
  s.model.addSurfaceFilling(tag, c.rhs.ints("Surface"), center);
  return result(c, {{2, tag}});
}

Value SurfaceLoop(vm::VM& vm, Args a) {
  return tagListCommand(
      vm, a, "Surface Loop", -2,
      [](geo::Model& m, int t, const std::vector<int>& l) { m.addSurfaceLoop(t, l); });
}

// `Volume(t) = {loops};`. As Gmsh's SetVolumeSurfaces, a loop's surface the built-in
// model does not hold may be one of the OpenCASCADE kernel or of a merged mesh (a
// discrete surface): the volume is then bounded by it; any other is an error.
Value Volume(vm::VM& vm, Args a) {
  Session& s = builtinKernel(vm, "Volume");
  CommandArgs c = decodeCommand(a);
  int tag = entityTag(c, "Volume");
  const std::vector<int> loops = c.rhs.ints("Volume");
  for (int l : loops) {
    if (!s.model.exists(-2, l)) continue;  // addVolume reports it
    for (int sf : s.model.surfaceLoop(l).surfaces) {
      const int t = std::abs(sf);
      const mesh::MeshEntity* e = s.mesh.find(2, t);
      if (!s.model.exists(2, t) && !s.occ.hasEntity(2, t) && !(e && e->discrete))
        throw ScriptError(fmt::format("Unknown surface {} in GEO volume {}", sf, tag));
    }
  }
  s.model.addVolume(tag, loops);
  return result(c, {{3, tag}});
}

// `Euclidian Coordinates;` and `Coordinates Surface t;`: later points in 3D, or on the
// PolarSphere t again (Gmsh.y's myGmshSurface).
Value EuclidianCoordinates(vm::VM& vm, Args a) {
  Session& s = builtinKernel(vm, "Euclidian Coordinates");
  decodeCommand(a);
  s.model.setCurrentSurface(0);
  return {};
}

Value CoordinatesSurface(vm::VM& vm, Args a) {
  Session& s = builtinKernel(vm, "Coordinates Surface");
  CommandArgs c = decodeCommand(a);
  if (c.operands.size() != 1 || !c.operands.item(0).isNum())
    throw ScriptError("Coordinates Surface needs a surface tag");
  s.model.setCurrentSurface(toInt(c.operands.item(0).num(), "Coordinates Surface"));
  return {};
}

// `PolarSphere(t) = {centre, p};`: the points defined after it are (u, v) coordinates
// on that sphere. It creates no model entity (the script gets an empty list).
Value PolarSphere(vm::VM& vm, Args a) {
  Session& s = builtinKernel(vm, "PolarSphere");
  CommandArgs c = decodeCommand(a);
  int tag = entityTag(c, "PolarSphere");
  std::vector<int> pts = c.rhs.ints("PolarSphere");
  if (pts.size() != 2)
    throw ScriptError(fmt::format(
        "PolarSphere {} needs 2 points (centre, point on the sphere), not {}", tag, pts.size()));
  s.model.addPolarSphere(tag, pts[0], pts[1]);
  return result(c, {});
}

// ---- transformations -----------------------------------------------------------------

geo::Vec3 vec3(const std::vector<double>& v, const char* what) {
  if (v.size() != 3)
    throw ScriptError(fmt::format("{}: expected 3 numbers, got {}", what, v.size()));
  return geo::Vec3(v[0], v[1], v[2]);
}

// The args of Rotate/Extrude-rotate: {axis}, {point}, angle (the part's separate items).
std::vector<std::vector<double>> argItems(const CommandArgs& c, const char* what) {
  std::vector<std::vector<double>> out;
  if (c.args.flat) {
    out.push_back(c.args.nums(what));
    return out;
  }
  for (const auto& v : c.args.values)
    out.push_back(vm::flattenNumbers(std::span<const Value>(&v, 1), what));
  return out;
}

Value transformCommand(vm::VM& vm, Args a, const char* what) {
  Session& s = builtinKernel(vm, what);
  CommandArgs c = decodeCommand(a);
  geo::GeoSettings gs = geoSettings(s);
  if (c.blocks.empty()) throw ScriptError(fmt::format("{} needs a block of entities", what));
  std::vector<geo::DimTag> ents = selection(s, c.blocks[0], what);
  std::string_view p = c.phrase;
  auto items = argItems(c, what);
  if (p == "Translate") {
    if (items.size() != 1) throw ScriptError("Translate needs {dx, dy, dz}");
    s.model.translate(ents, vec3(items[0], what), gs);
  } else if (p == "Rotate") {
    if (items.size() != 3 || items[2].size() != 1)
      throw ScriptError("Rotate needs {{ax, ay, az}, {px, py, pz}, angle}");
    s.model.rotate(ents, vec3(items[0], what), vec3(items[1], what), items[2][0], gs);
  } else if (p == "Dilate") {
    if (items.size() != 2)
      throw ScriptError("Dilate needs {{cx, cy, cz}, factor} or {{cx, cy, cz}, {fx, fy, fz}}");
    geo::Vec3 f = items[1].size() == 1 ? geo::Vec3::Constant(items[1][0]) : vec3(items[1], what);
    s.model.dilate(ents, vec3(items[0], what), f, gs);
  } else if (p == "Symmetry") {
    std::vector<double> v = c.args.nums(what);
    if (v.size() == 3) v.push_back(0.);  // {a, b, c}: the plane through the origin, as Gmsh
    if (v.size() != 4) throw ScriptError("Symmetry needs {a, b, c, d} or {a, b, c}");
    s.model.symmetry(ents, v[0], v[1], v[2], v[3], gs);
  } else {  // Affine
    std::vector<double> v = c.args.nums(what);
    if (v.size() != 12 && v.size() != 16) throw ScriptError("Affine needs 12 or 16 numbers");
    geo::AffineMap m;
    for (int i = 0; i < 12; ++i) m[i] = v[i];
    s.model.transform(ents, m, gs);
  }
  return result(c, ents);
}

Value Translate(vm::VM& vm, Args a) { return transformCommand(vm, a, "Translate"); }
Value Rotate(vm::VM& vm, Args a) { return transformCommand(vm, a, "Rotate"); }
Value Dilate(vm::VM& vm, Args a) { return transformCommand(vm, a, "Dilate"); }
Value Symmetry(vm::VM& vm, Args a) { return transformCommand(vm, a, "Symmetry"); }
Value Affine(vm::VM& vm, Args a) { return transformCommand(vm, a, "Affine"); }

// Duplicata{...} used on its own: the copies.
Value Duplicata(vm::VM& vm, Args a) {
  Session& s = builtinKernel(vm, "Duplicata");
  CommandArgs c = decodeCommand(a);
  std::vector<geo::DimTag> ents;
  for (const ItemBlock& b : c.blocks) {
    auto e = selection(s, b, "Duplicata");
    ents.insert(ents.end(), e.begin(), e.end());
  }
  return result(c, s.model.copy(ents, geoSettings(s)));
}

// The most elements one layer of an extrusion may have (far beyond a real mesh; a
// larger count, or NaN, is a mistake that would only exhaust the memory).
constexpr double kMaxLayerElements = 1e7;

}  // namespace

bool extrudeLayers(const ItemBlock& block, geo::ExtrudeLayers& l) {
  bool any = false;
  for (const Item& it : block) {
    if (it.kind == "Layers") {
      std::vector<double> n, h;
      if (it.list.size() == 1) {
        n = it.list.nums("Layers");
        if (n.size() != 1) throw ScriptError("Layers needs {n} or {{n1, n2, ...}, {h1, h2, ...}}");
        // Gmsh takes |n| and, as C does, its integer part; Layers{0} (or {0.5}) leaves
        // the extrusion unstructured ("to easily disable layers", says its grammar).
        n[0] = std::fabs(n[0]);
        if (n[0] < 1) continue;
        h = {1.};
      } else if (it.list.size() == 2) {
        n = vm::flattenNumbers(it.list.values.subspan(0, 1), "Layers");
        h = vm::flattenNumbers(it.list.values.subspan(1, 1), "Layers");
      } else {
        throw ScriptError("Layers needs {n} or {{n1, n2, ...}, {h1, h2, ...}}");
      }
      if (n.size() != h.size())
        throw ScriptError(
            fmt::format("Layers: {} element counts for {} heights", n.size(), h.size()));
      l.numElements.clear();
      for (double x : n) {
        if (!(x <= kMaxLayerElements))
          throw ScriptError(fmt::format("Layers: {} elements in one layer (at most {:g})",
                                        std::isnan(x) ? "NaN" : fmt::format("{:g}", x),
                                        kMaxLayerElements));
        // The integer part, as Gmsh's (int) cast; a count of zero or below is one element
        // (Gmsh: one for n <= 0, none for 0 < n < 1, which no extrusion can mesh).
        l.numElements.push_back(x > 0 ? std::max(1, int(x)) : 1);
      }
      any = l.enabled = true;
      l.heights = h;
    } else if (it.kind == "Recombine") {
      any = l.recombine = true;
    } else if (it.kind == "QuadTriNoNewVerts" || it.kind == "QuadTriAddVerts") {
      // Gmsh's QuadToTri modes: 1 no new vertices, 3 add vertices; +1 with RecombLaterals.
      any = true;
      l.quadToTri =
          (it.kind == "QuadTriNoNewVerts" ? 1 : 3) + (it.word == "RecombLaterals" ? 1 : 0);
    } else if (it.kind == "ScaleLastLayer") {
      any = l.scaleLast = true;
    } else if (it.kind == "Using Index" || it.kind == "Using View") {
      std::vector<int> v = it.list.ints("Extrude");
      if (v.size() != 1) throw ScriptError(fmt::format("Extrude: {}[i] needs one number", it.kind));
      any = true;
      (it.kind == "Using Index" ? l.boundaryLayerIndex : l.viewIndex) = v[0];
    }
  }
  return any;
}

namespace {

// `Hole(n) = {surfaces} Using d;` among an extrusion's items: as Gmsh's
// addDiscreteSurface, an empty discrete surface n (a volume's loop may name it). Gmsh
// carves the hole out of the extruded 3D mesh only when built with ANN, which the
// reference gmsh 4.8.4 is not ("Gmsh must be compiled with ANN support to carve holes
// in meshes"); geovm does not carve either (lang/AST.md).
void addExtrusionHoles(Session& s, const ItemBlock& block) {
  for (const Item& it : block) {
    if (it.kind != "Hole") continue;
    const std::vector<double> v = it.list.nums("Hole");
    if (v.size() < 2) throw ScriptError("Hole(n) = {surfaces} Using distance;");
    const int tag = int(v[0]);
    if (!s.mesh.find(2, tag)) s.mesh.entity(2, tag).discrete = true;
    s.model.setMaxTag(2, std::max(s.model.maxTag(2), tag));  // as Gmsh's GEO tag counter
  }
}

Value Extrude(vm::VM& vm, Args a) {
  Session& s = builtinKernel(vm, "Extrude");
  CommandArgs c = decodeCommand(a);
  if (c.blocks.empty()) throw ScriptError("Extrude needs a block of entities");
  geo::ExtrudeTransform t;
  auto items = c.args.present ? argItems(c, "Extrude") : std::vector<std::vector<double>>{};
  if (!c.args.present) {
    // Extrude { ...; Layers{..}; }: a boundary layer (entities made in place).
    t.kind = geo::ExtrudeKind::BoundaryLayer;
  } else if (items.size() == 1) {
    t.kind = geo::ExtrudeKind::Translate;
    t.translation = vec3(items[0], "Extrude");
  } else if (items.size() == 3 && items[2].size() == 1) {
    t.kind = geo::ExtrudeKind::Rotate;
    t.axis = vec3(items[0], "Extrude");
    t.point = vec3(items[1], "Extrude");
    t.angle = items[2][0];
  } else if (items.size() == 4 && items[3].size() == 1) {
    t.kind = geo::ExtrudeKind::TranslateRotate;
    t.translation = vec3(items[0], "Extrude");
    t.axis = vec3(items[1], "Extrude");
    t.point = vec3(items[2], "Extrude");
    t.angle = items[3][0];
  } else {
    throw ScriptError(
        "Extrude needs {dx, dy, dz}, {{axis}, {point}, angle} or {{dx, dy, dz}, {axis}, {point}, "
        "angle}");
  }
  geo::ExtrudeLayers layers;
  bool mesh = extrudeLayers(c.blocks[0], layers);
  addExtrusionHoles(s, c.blocks[0]);
  geo::GeoSettings gs = geoSettings(s);
  // As Gmsh, an entity that does not exist gives a 0 in the result (here with a
  // warning); the others are extruded in runs, in order.
  std::vector<geo::DimTag> out, run;
  auto flush = [&] {
    if (run.empty()) return;
    std::vector<geo::DimTag> r = s.model.extrude(run, t, mesh ? &layers : nullptr, gs, s.log);
    out.insert(out.end(), r.begin(), r.end());
    run.clear();
  };
  for (const geo::DimTag& e : selection(s, c.blocks[0], "Extrude")) {
    if (s.model.exists(e.dim, std::abs(e.tag))) {
      run.push_back(e);
      continue;
    }
    flush();
    s.log.warning(vm.currentLoc(),
                  fmt::format("Extrude: unknown {} {} skipped", entityWord(e.dim), e.tag));
    out.push_back({e.dim, 0});
  }
  flush();
  return result(c, out);
}

// ---- queries and deletion ----------------------------------------------------------------

Value boundaryCommand(vm::VM& vm, Args a, bool combined, const char* what) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  std::vector<geo::DimTag> ents;
  for (const ItemBlock& b : c.blocks) {
    auto e = selection(s, b, what);
    ents.insert(ents.end(), e.begin(), e.end());
  }
  return result(c, s.model.boundary(ents, combined));
}

// pp[] = Intersect Curve {c..} Surface {s}; the new points where the curves cross the
// surface (curves that miss it give none).
Value IntersectCurve(vm::VM& vm, Args a) {
  Session& s = builtinKernel(vm, "Intersect Curve");
  CommandArgs c = decodeCommand(a);
  const ClausePart* surface = c.clause("Surface");
  std::vector<int> st = surface ? surface->args.ints("Intersect Curve") : std::vector<int>{};
  if (st.size() != 1) throw ScriptError("Intersect Curve {..} needs one surface: Surface {s}");
  std::vector<geo::DimTag> out;
  for (int t : s.model.intersectCurvesWithSurface(c.args.ints("Intersect Curve"), st[0]))
    out.push_back({0, t});
  return result(c, out);
}

// Split Curve {c} Point {p..}; (and the old `Split Curve(c) {p..};`): c, a line, spline or
// bspline, is replaced by its pieces between the listed points of its control points.
Value SplitCurve(vm::VM& vm, Args a) {
  Session& s = builtinKernel(vm, "Split Curve");
  CommandArgs c = decodeCommand(a);
  const ClausePart* points = c.clause("Point");
  const std::vector<int> ct = c.args.ints("Split Curve");
  if (ct.size() != 1 || !points)
    throw ScriptError("Split Curve needs one curve: Split Curve {c} Point {..}");
  std::vector<geo::DimTag> out;
  for (int t : s.model.splitCurve(ct[0], points->args.ints("Split Curve"), geoSettings(s)))
    out.push_back({1, t});
  return result(c, out);
}

Value Boundary(vm::VM& vm, Args a) { return boundaryCommand(vm, a, false, "Boundary"); }
Value CombinedBoundary(vm::VM& vm, Args a) {
  return boundaryCommand(vm, a, true, "CombinedBoundary");
}

Value PointsOf(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  std::vector<geo::DimTag> ents;
  for (const ItemBlock& b : c.blocks) {
    auto e = selection(s, b, "PointsOf");
    ents.insert(ents.end(), e.begin(), e.end());
  }
  std::vector<geo::DimTag> out;
  for (int p : s.model.pointsOf(ents)) out.push_back({0, p});
  return result(c, out);
}

Value Delete(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  if (c.blocks.empty() && !c.args.present) {
    s.model.clear();
    s.mesh.clear();
    s.meshedDim = -1;
    return {};
  }
  std::vector<geo::DimTag> ents;
  for (const ItemBlock& b : c.blocks) {
    auto e = selection(s, b, "Delete");
    ents.insert(ents.end(), e.begin(), e.end());
  }
  s.model.remove(ents, c.phrase == "Recursive Delete");
  return {};
}

// Delete Physicals: the groups go, their names stay in the model (Gmsh's model keeps a
// name once given and writes every one, as the mesh's name table does here).
Value DeletePhysicals(vm::VM& vm, Args a) {
  decodeCommand(a);
  Session& s = Session::of(vm);
  for (const auto& [key, g] : s.tables.physicals.all())
    if (!g.name.empty()) s.mesh.physicalNames()[key] = g.name;
  s.tables.physicals.removeAll();
  for (mesh::MeshEntity& e : s.mesh.entities()) e.physicals.clear();  // a mesh's too
  return {};
}

// Delete All; (Gmsh's ClearProject): every model and view goes for a new, empty model:
// both kernels, the mesh, the fields, physical groups and mesh attributes. Gmsh's new model
// has no OpenCASCADE kernel until SetFactory("OpenCASCADE") again: the built-in kernel
// takes the commands meanwhile. Options and variables stay.
Value DeleteAll(vm::VM& vm, Args a) {
  decodeCommand(a);
  Session& s = Session::of(vm);
  s.log.info("Clearing all models and views...");
  s.clearModel();
  while (s.views.size() > 0) removeView(s, s.views.size() - 1);
  s.buildingView.reset();
  s.log.info("Done clearing all models and views");
  return {};
}

Value DeleteModel(vm::VM& vm, Args a) {
  decodeCommand(a);
  Session& s = Session::of(vm);
  s.model.clear();
  s.mesh.clear();
  s.meshedDim = -1;
  return {};
}

// NewModel: later commands build a new, empty model (both kernels) and mesh; the views
// stay (Gmsh keeps the old model aside for them; here mesh-based views lose their mesh).
Value NewModel(vm::VM& vm, Args a) {
  Session::of(vm).occ.clear();
  return DeleteModel(vm, a);
}

// Coherence; merges every duplicate; Coherence Point {t0, t1, ..}; merges the listed
// points into the first one (then merges duplicates, as Gmsh's mergeVertices).
Value Coherence(vm::VM& vm, Args a) {
  Session& s = builtinKernel(vm, "Coherence");
  CommandArgs c = decodeCommand(a);
  if (c.blocks.empty()) {
    s.model.coherence(geoSettings(s));
    return {};
  }
  std::vector<int> tags;
  for (const geo::DimTag& e : selection(s, c.blocks[0], "Coherence")) {
    if (e.dim != 0) throw ScriptError("Coherence takes points only (Coherence Point {..};)");
    tags.push_back(e.tag);
  }
  s.model.mergePoints(tags, geoSettings(s));
  return {};
}

// SyncModel; forces Gmsh's synchronisation of the kernels' internal models into the model
// (what Gmsh otherwise does lazily: before {:} queries, Color, meshing and saving), which
// publishes the model's box (publishModelBox).
Value SyncModel(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  decodeCommand(a);
  s.model.synchronize();
  if (!s.occ.empty()) s.occ.synchronize();
  publishModelBox(s);
  return {};
}

// BoundingBox; recomputes the bounding box from the model, after synchronising it as
// Gmsh does, and publishes it as General.MinX ... General.MaxZ (Gmsh's GModel::bounds:
// the built-in points and mesh nodes, the OpenCASCADE entities' boxes; nothing when the
// model is empty). A forced box, BoundingBox {xmin, xmax, ...}, is not implemented (it
// would change the model's characteristic length, hence the geometric tolerance).
Value BoundingBoxCommand(vm::VM& vm, Args a) {
  CommandArgs c = decodeCommand(a);
  if (c.args.present)
    throw ScriptError("'BoundingBox {...}' (a forced bounding box) is not implemented yet");
  SyncModel(vm, a);  // publishes the box
  return {};
}

Value visibility(vm::VM& vm, Args a, bool visible) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  if (c.args.all || (c.operands.present && c.operands.size() == 1 && c.operands.item(0).isStr() &&
                     c.operands.item(0).str() == "*")) {
    s.tables.visibility.setAll(s.model, visible);
    return {};
  }
  std::vector<geo::DimTag> ents;
  for (const ItemBlock& b : c.blocks) {
    auto e = selection(s, b, visible ? "Show" : "Hide");
    ents.insert(ents.end(), e.begin(), e.end());
  }
  s.tables.visibility.set(ents, visible);
  return {};
}

Value Hide(vm::VM& vm, Args a) { return visibility(vm, a, false); }
Value Show(vm::VM& vm, Args a) { return visibility(vm, a, true); }

// Recursive Hide/Show {..}: the entities and, as Gmsh, their boundaries down to the
// points (of the kernel holding the model).
Value recursiveVisibility(vm::VM& vm, Args a, bool visible) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  const char* what = visible ? "Recursive Show" : "Recursive Hide";
  std::vector<geo::DimTag> ents;
  for (const ItemBlock& b : c.blocks) {
    auto e = selection(s, b, what);
    ents.insert(ents.end(), e.begin(), e.end());
  }
  const geo::Kernel& k = attributeKernel(s);
  for (size_t i = 0; i < ents.size(); ++i)  // grows with the boundaries met
    for (const geo::DimTag& d : geo::entityBoundary(k, ents[i])) {
      geo::DimTag u{d.dim, std::abs(d.tag)};
      if (std::find(ents.begin(), ents.end(), u) == ents.end()) ents.push_back(u);
    }
  s.tables.visibility.set(ents, visible);
  return {};
}
Value RecursiveHide(vm::VM& vm, Args a) { return recursiveVisibility(vm, a, false); }
Value RecursiveShow(vm::VM& vm, Args a) { return recursiveVisibility(vm, a, true); }

Value SetFactory(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  if (c.tags.size() != 1 || !c.tags.item(0).isStr())
    throw ScriptError("SetFactory needs a kernel name");
  const std::string& k = c.tags.item(0).str();
  if (k == "Built-in" || k == "Geo" || k == "built-in")
    s.occFactory = false;
  else if (k == "OpenCASCADE" || k == "OCC")
    s.occFactory = true;
  else
    throw ScriptError(fmt::format("Unknown geometry kernel '{}' (Built-in or OpenCASCADE)", k));
  return {};
}

// `Color c { Surface{1}; }`: the entities' colour in pictures (stdlib/print.h), a name
// (Red) or {r, g, b<, a>}; it synchronises Gmsh's model as coloring does there
// (geo::Model::synchronize).
Value Color(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  s.model.synchronize();
  publishModelBox(s);
  uint32_t packed = 0;
  bool known = true;
  if (c.operands.size() == 1 && c.operands.item(0).isStr()) {
    known = findColorName(c.operands.item(0).str(), packed);
    if (!known) s.log.warningf("Color: unknown color '{}'", c.operands.item(0).str());
  } else {
    std::vector<double> v = c.operands.nums("Color");
    if (v.size() == 1)
      packed = uint32_t(v[0]);  // a packed colour (an option's value)
    else if (v.size() == 3 || v.size() == 4)
      packed = packColor(int(v[0]), int(v[1]), int(v[2]), v.size() == 4 ? int(v[3]) : 255);
    else
      known = false, s.log.warning("Color: expected a name or {r, g, b<, a>}");
  }
  for (const ItemBlock& b : c.blocks)
    for (const geo::DimTag& e : selection(s, b, "Color")) {
      if (!s.model.exists(e.dim, std::abs(e.tag)) && !s.occ.hasEntity(e.dim, std::abs(e.tag)))
        s.log.warningf("Color: unknown {} {}", entityWord(e.dim), e.tag);
      if (known) s.entityColors[{e.dim, std::abs(e.tag)}] = packed;
    }
  return {};
}

// ---- physical groups ----------------------------------------------------------------------

Value physicalCommand(vm::VM& vm, Args a, int dim) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  static const char* words[] = {"Physical Point", "Physical Curve", "Physical Surface",
                                "Physical Volume"};
  const char* what = words[dim];
  if (c.tags.size() < 1 || c.tags.size() > 2)
    throw ScriptError(fmt::format("{} needs a tag or a name", what));
  std::string name;
  int tag;
  if (c.tags.item(0).isStr()) {
    name = c.tags.item(0).str();
    tag = c.tags.size() == 2 ? int(vm::toNumber(c.tags.item(1), what))
                             : s.tables.physicals.tagForName(dim, name);
  } else {
    if (c.tags.size() == 2)
      throw ScriptError(fmt::format("{}: the name comes first: ({}\"name\", tag)", what, ""));
    tag = int(vm::toNumber(c.tags.item(0), what));
  }
  std::vector<int> ents;
  if (c.rhs.all)
    ents = allTags(s, dim);
  else
    ents = c.rhs.ints(what);
  geo::PhysicalOp op = c.op == 2   ? geo::PhysicalOp::Add
                       : c.op == 3 ? geo::PhysicalOp::Remove
                                   : geo::PhysicalOp::Set;
  s.tables.physicals.set(dim, tag, ents, op, name);
  return result(c, {});
}

Value PhysicalPoint(vm::VM& vm, Args a) { return physicalCommand(vm, a, 0); }
Value PhysicalCurve(vm::VM& vm, Args a) { return physicalCommand(vm, a, 1); }
Value PhysicalSurface(vm::VM& vm, Args a) { return physicalCommand(vm, a, 2); }
Value PhysicalVolume(vm::VM& vm, Args a) { return physicalCommand(vm, a, 3); }

// ---- new tags --------------------------------------------------------------------------------

Value newTagOf(vm::VM& vm, geo::TagKind k) {
  Session& s = Session::of(vm);
  return double(s.model.newTag(k, geoSettings(s)));
}
Value newp(vm::VM& vm, Args) { return newTagOf(vm, geo::TagKind::Point); }
Value newl(vm::VM& vm, Args) { return newTagOf(vm, geo::TagKind::Curve); }
Value newll(vm::VM& vm, Args) { return newTagOf(vm, geo::TagKind::CurveLoop); }
Value news(vm::VM& vm, Args) { return newTagOf(vm, geo::TagKind::Surface); }
Value newsl(vm::VM& vm, Args) { return newTagOf(vm, geo::TagKind::SurfaceLoop); }
Value newv(vm::VM& vm, Args) { return newTagOf(vm, geo::TagKind::Volume); }
Value newreg(vm::VM& vm, Args) { return newTagOf(vm, geo::TagKind::Region); }

// clang-format off
const vm::NativeReg kGeoNatives[] = {
    {"geo.Point", 1, -1, Point},
    {"geo.Line", 1, -1, Line},
    {"geo.Spline", 1, -1, Spline},
    {"geo.BSpline", 1, -1, BSpline},
    {"geo.Bezier", 1, -1, Bezier},
    {"geo.Nurbs", 1, -1, Nurbs},
    {"geo.Compound Spline", 1, -1, CompoundSpline},
    {"geo.Compound BSpline", 1, -1, CompoundBSpline},
    {"geo.Circle", 1, -1, Circle},
    {"geo.Ellipse", 1, -1, Ellipse},
    {"geo.Curve Loop", 1, -1, CurveLoop},
    {"geo.Plane Surface", 1, -1, PlaneSurface},
    {"geo.Surface", 1, -1, Surface},
    {"geo.PolarSphere", 1, -1, PolarSphere},
    {"geo.Surface Loop", 1, -1, SurfaceLoop},
    {"geo.Volume", 1, -1, Volume},
    {"geo.Translate", 1, -1, Translate},
    {"geo.Rotate", 1, -1, Rotate},
    {"geo.Dilate", 1, -1, Dilate},
    {"geo.Symmetry", 1, -1, Symmetry},
    {"geo.Affine", 1, -1, Affine},
    {"geo.Duplicata", 1, -1, Duplicata},
    {"geo.Extrude", 1, -1, Extrude},
    {"geo.Boundary", 1, -1, Boundary},
    {"geo.Intersect Curve", 1, -1, IntersectCurve},
    {"geo.Split Curve", 1, -1, SplitCurve},
    {"geo.CombinedBoundary", 1, -1, CombinedBoundary},
    {"geo.PointsOf", 1, -1, PointsOf},
    {"geo.Delete", 1, -1, Delete},
    {"geo.Recursive Delete", 1, -1, Delete},
    {"geo.Delete Physicals", 1, -1, DeletePhysicals},
    {"geo.Delete Model", 1, -1, DeleteModel},
    {"geo.Delete All", 1, -1, DeleteAll},
    {"geo.NewModel", 1, -1, NewModel},
    {"geo.Coherence", 1, -1, Coherence},
    {"geo.Euclidian Coordinates", 1, -1, EuclidianCoordinates},
    {"geo.Coordinates Surface", 1, -1, CoordinatesSurface},
    {"geo.SyncModel", 1, -1, SyncModel},
    {"geo.BoundingBox", 1, -1, BoundingBoxCommand},
    {"geo.Hide", 1, -1, Hide},
    {"geo.Show", 1, -1, Show},
    {"geo.Recursive Hide", 1, -1, RecursiveHide},
    {"geo.Recursive Show", 1, -1, RecursiveShow},
    {"geo.SetFactory", 1, -1, SetFactory},
    {"geo.Color", 1, -1, Color},
    {"geo.Physical Point", 1, -1, PhysicalPoint},
    {"geo.Physical Curve", 1, -1, PhysicalCurve},
    {"geo.Physical Surface", 1, -1, PhysicalSurface},
    {"geo.Physical Volume", 1, -1, PhysicalVolume},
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
// clang-format on

}  // namespace

std::span<const vm::NativeReg> geoNatives() { return kGeoNatives; }

}  // namespace geovm::stdlib
