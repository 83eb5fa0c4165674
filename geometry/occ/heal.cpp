// Shape healing of the OpenCASCADE kernel: the repairs Gmsh applies to imported CAD
// (Merge "x.step", ShapeFromFile) and to the whole model on HealShapes, each switched
// on by its option (Geometry.OCCFixDegenerated, OCCFixSmallEdges, OCCFixSmallFaces,
// OCCSewFaces, OCCMakeSolids) and done with OCCT's ShapeFix / sewing tools at
// Geometry.Tolerance, in Gmsh's order and with Gmsh's log lines (its "Healing shapes"
// report ends with the entity counts after and before).
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRepOffsetAPI_Sewing.hxx>
#include <BRep_Builder.hxx>
#include <GProp_GProps.hxx>
#include <ShapeBuild_ReShape.hxx>
#include <ShapeExtend_Status.hxx>
#include <ShapeFix_Face.hxx>
#include <ShapeFix_FixSmallFace.hxx>
#include <ShapeFix_Shape.hxx>
#include <ShapeFix_Wire.hxx>
#include <ShapeFix_Wireframe.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Trsf.hxx>

#include "common/stopwatch.h"
#include "geometry/occ/internals.h"

namespace geovm::geo::occ {

namespace {

// The distinct solids, shells, faces, wires, edges and vertices of a shape, numbered in
// the order a walk from each solid down (then from each free shell, free face, ...)
// meets them: the numbers of the log lines and the order HealShapes rebinds in.
struct ShapeIndex {
  TopTools_IndexedMapOfShape solids, shells, faces, wires, edges, vertices;

  ShapeIndex() = default;
  explicit ShapeIndex(const TopoDS_Shape& s) { add(s); }
  // The shape's solids, then its shells outside solids, faces outside shells, ...
  void add(const TopoDS_Shape& s) {
    for (int level = 0; level < 6; ++level)
      for (TopExp_Explorer e(s, kTypes[level], level ? kTypes[level - 1] : TopAbs_SHAPE); e.More();
           e.Next())
        addDown(e.Current(), level);
  }

 private:
  static constexpr TopAbs_ShapeEnum kTypes[6] = {TopAbs_SOLID, TopAbs_SHELL, TopAbs_FACE,
                                                 TopAbs_WIRE,  TopAbs_EDGE,  TopAbs_VERTEX};
  TopTools_IndexedMapOfShape* map(int level) {
    TopTools_IndexedMapOfShape* maps[6] = {&solids, &shells, &faces, &wires, &edges, &vertices};
    return maps[level];
  }
  // Adds x (of kTypes[level]) if new, then what it is made of, one level down.
  void addDown(const TopoDS_Shape& x, int level) {
    if (map(level)->Contains(x)) return;
    map(level)->Add(x);
    if (level == 5) return;
    for (TopExp_Explorer e(x, kTypes[level + 1]); e.More(); e.Next())
      addDown(e.Current(), level + 1);
  }
};

// The counts the report prints: compounds, compsolids, then the index's six.
struct ShapeCounts {
  int n[8] = {};
  double area = 0.;
  explicit ShapeCounts(const TopoDS_Shape& s) {
    for (TopExp_Explorer e(s, TopAbs_COMPOUND); e.More(); e.Next()) ++n[0];
    for (TopExp_Explorer e(s, TopAbs_COMPSOLID); e.More(); e.Next()) ++n[1];
    const ShapeIndex m(s);
    const TopTools_IndexedMapOfShape* maps[] = {&m.solids, &m.shells, &m.wires,
                                                &m.faces,  &m.edges,  &m.vertices};
    for (int i = 0; i < 6; ++i) n[2 + i] = maps[i]->Extent();
    for (TopExp_Explorer e(s, TopAbs_FACE); e.More(); e.Next()) {
      GProp_GProps p;
      BRepGProp::SurfaceProperties(e.Current(), p);
      area += p.Mass();
    }
  }
};

// Removes the edges OCCT marks as degenerated (a face's collapsed side at a pole).
void removeDegeneratedEdges(TopoDS_Shape& shape) {
  ShapeBuild_ReShape rebuild;
  for (TopExp_Explorer e(shape, TopAbs_EDGE); e.More(); e.Next())
    if (BRep_Tool::Degenerated(TopoDS::Edge(e.Current()))) rebuild.Remove(e.Current());
  shape = rebuild.Apply(shape);
}

// OCCFixDegenerated: every face's wires fixed (natural bounds added, tiny wires
// dropped), with the degenerated edges removed before and after.
void fixDegenerated(TopoDS_Shape& shape, Log& log) {
  log.info(" - Fixing degenerated edges and faces");
  removeDegeneratedEdges(shape);
  const ShapeIndex index(shape);
  ShapeBuild_ReShape rebuild;
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
    const TopoDS_Face face = TopoDS::Face(e.Current());
    ShapeFix_Face fix(face);
    fix.FixAddNaturalBoundMode() = Standard_True;
    fix.FixSmallAreaWireMode() = Standard_True;
    fix.Perform();
    static const std::pair<ShapeExtend_Status, const char*> kDone[] = {
        {ShapeExtend_DONE1, "Some wires are fixed"},
        {ShapeExtend_DONE2, "Orientation of wires fixed"},
        {ShapeExtend_DONE3, "Missing seam added"},
        {ShapeExtend_DONE4, "Small area wire removed"},
        {ShapeExtend_DONE5, "Natural bounds added"}};
    for (const auto& [status, what] : kDone) {
      if (!fix.Status(status)) continue;
      log.infof(" . Repaired face {}", index.faces.FindIndex(face));
      log.infof(" . {}", what);
      rebuild.Replace(face, fix.Face());
      break;
    }
  }
  shape = rebuild.Apply(shape);
  removeDegeneratedEdges(shape);
}

// One wire of a face through OCCT's wire fixes, small edges merged; true if it changed.
bool fixWire(ShapeFix_Wire& fix, int number, double tolerance, Log& log) {
  fix.ModifyTopologyMode() = Standard_True;
  fix.ClosedWireMode() = Standard_True;
  bool changed = fix.FixReorder();
  changed = fix.FixConnected() || changed;
  const bool failed = fix.StatusSmall(ShapeExtend_FAIL1) || fix.StatusSmall(ShapeExtend_FAIL2) ||
                      fix.StatusSmall(ShapeExtend_FAIL3);
  if (fix.FixSmall(Standard_False, tolerance) && !failed) {
    log.infof(" . Fixed small edge in wire {}", number);
    changed = true;
  } else if (fix.StatusSmall(ShapeExtend_FAIL1)) {
    log.warningf(
        "Failed to fix small edge in wire {}, edge cannot be checked (no 3d curve "
        "and no pcurve)",
        number);
  } else if (fix.StatusSmall(ShapeExtend_FAIL2)) {
    log.warningf(
        "Failed to fix small edge in wire {}, edge is null-length and has different "
        "vertives at begin and end, and lockvtx is True or ModifiyTopologyMode is False",
        number);
  } else if (fix.StatusSmall(ShapeExtend_FAIL3)) {
    log.warning("Failed to fix small edge in wire, CheckConnected has failed");
  }
  changed = fix.FixEdgeCurves() || changed;
  changed = fix.FixDegenerated() || changed;
  changed = fix.FixSelfIntersection() || changed;
  changed = fix.FixLacking(Standard_True) || changed;
  return changed;
}

// Closed edges (one vertex at both ends) shorter than the tolerance, removed.
void removeShortLoops(TopoDS_Shape& shape, double tolerance, Log& log) {
  const ShapeIndex index(shape);
  ShapeBuild_ReShape rebuild;
  for (TopExp_Explorer e(shape, TopAbs_EDGE); e.More(); e.Next()) {
    const TopoDS_Edge edge = TopoDS::Edge(e.Current());
    const int v0 = index.vertices.FindIndex(TopExp::FirstVertex(edge));
    const int v1 = index.vertices.FindIndex(TopExp::LastVertex(edge));
    if (v0 != v1) continue;
    GProp_GProps p;
    BRepGProp::LinearProperties(edge, p);
    if (p.Mass() >= tolerance) continue;
    log.infof("  - Removing degenerated edge {} from vertex {} to vertex {}",
              index.edges.FindIndex(edge), v0, v1);
    rebuild.Remove(edge);
  }
  shape = rebuild.Apply(shape);
}

// OCCFixSmallEdges: wires fixed face by face, short closed edges removed, then OCCT's
// wireframe fixes (gaps, small edges dropped).
void fixSmallEdges(TopoDS_Shape& shape, double tolerance, Log& log) {
  log.info(" - Fixing small edges");
  {
    const ShapeIndex index(shape);
    ShapeBuild_ReShape rebuild;
    for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
      const TopoDS_Face face = TopoDS::Face(f.Current());
      for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) {
        const TopoDS_Wire wire = TopoDS::Wire(w.Current());
        ShapeFix_Wire fix(wire, face, tolerance);
        if (fixWire(fix, index.wires.FindIndex(wire), tolerance, log))
          rebuild.Replace(wire, fix.Wire());
      }
    }
    shape = rebuild.Apply(shape);
  }
  removeShortLoops(shape, tolerance, log);
  removeDegeneratedEdges(shape);
  ShapeFix_Wireframe frame;
  frame.SetPrecision(tolerance);
  frame.Load(shape);
  frame.ModeDropSmallEdges() = Standard_True;
  if (frame.FixWireGaps()) {
    log.info(" - Fixing wire gaps");
    if (frame.StatusWireGaps(ShapeExtend_OK)) log.info("  no gaps found");
    if (frame.StatusWireGaps(ShapeExtend_DONE1)) log.info(" . Some 2D gaps fixed");
    if (frame.StatusWireGaps(ShapeExtend_DONE2)) log.info(" . Some 3D gaps fixed");
    if (frame.StatusWireGaps(ShapeExtend_FAIL1)) log.info(" . Failed to fix some 2D gaps");
    if (frame.StatusWireGaps(ShapeExtend_FAIL2)) log.info(" . Failed to fix some 3D gaps");
  }
  frame.SetPrecision(tolerance);
  if (frame.FixSmallEdges()) {
    log.info(" - Fixing wire frames");
    if (frame.StatusSmallEdges(ShapeExtend_OK)) log.info(" . No small edges found");
    if (frame.StatusSmallEdges(ShapeExtend_DONE1)) log.info(" . Some small edges fixed");
    if (frame.StatusSmallEdges(ShapeExtend_FAIL1)) log.info(" . Failed to fix some small edges");
  }
  shape = frame.Shape();
}

// OCCSewFaces: every face sewn to its neighbours within the tolerance.
void sewFaces(TopoDS_Shape& shape, double tolerance, Log& log) {
  log.info(" - Sewing faces");
  BRepOffsetAPI_Sewing sewing(tolerance);
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) sewing.Add(e.Current());
  sewing.Perform();
  if (!sewing.SewedShape().IsNull())
    shape = sewing.SewedShape();
  else
    log.info(" . Could not sew");
}

// OCCMakeSolids: one solid of every shell, fixed and oriented outwards when valid.
void makeSolids(TopoDS_Shape& shape, double tolerance, Log& log) {
  log.info(" - Making solids");
  BRepBuilderAPI_MakeSolid solid;
  int shells = 0;
  for (TopExp_Explorer e(shape, TopAbs_SHELL); e.More(); e.Next(), ++shells)
    solid.Add(TopoDS::Shell(e.Current()));
  if (!shells) {
    log.info(" . Could not make solid (no shells)");
    return;
  }
  if (!BRepCheck_Analyzer(solid.Shape()).IsValid()) {
    log.info(" . Could not make solid");
    return;
  }
  ShapeFix_Shape fix;
  fix.Init(solid.Shape());
  fix.SetPrecision(tolerance);
  fix.SetMaxTolerance(tolerance);
  fix.Perform();
  shape = fix.Shape();
  for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) {
    const TopoDS_Solid old = TopoDS::Solid(e.Current());
    TopoDS_Solid oriented = old;
    BRepLib::OrientClosedSolid(oriented);
    ShapeBuild_ReShape rebuild;
    rebuild.Replace(old, oriented);
    shape = rebuild.Apply(shape, TopAbs_COMPSOLID);
  }
}

}  // namespace

TopoDS_Shape scaleAndHeal(TopoDS_Shape shape, double scaling, const OccSettings& s, Log& log) {
  if (scaling != 1.) {
    log.infof("Scaling geometry (factor: {:g})", scaling);
    gp_Trsf t;
    t.SetScaleFactor(scaling);
    shape = BRepBuilderAPI_Transform(shape, t).Shape();
  }
  if (!s.fixDegenerated && !s.fixSmallEdges && !s.fixSmallFaces && !s.sewFaces && !s.makeSolids)
    return shape;
  log.infof("Healing shapes (tolerance: {:g})", s.tolerance);
  const Stopwatch clock;
  const ShapeCounts before(shape);
  if (s.fixDegenerated) fixDegenerated(shape, log);
  if (s.fixSmallEdges) fixSmallEdges(shape, s.tolerance, log);
  if (s.fixSmallFaces) {
    log.info(" - Fixing spot and strip faces");
    ShapeFix_FixSmallFace fix;
    fix.Init(shape);
    fix.SetPrecision(s.tolerance);
    fix.Perform();
    shape = fix.FixShape();
  }
  if (s.sewFaces) sewFaces(shape, s.tolerance, log);
  removeDegeneratedEdges(shape);
  if (s.makeSolids) makeSolids(shape, s.tolerance, log);
  const ShapeCounts after(shape);
  log.infof("Done healing shapes ({}):", clock.note());
  static const char* kNames[] = {
      "Compounds", "Composite solids", "Solids", "Shells", "Wires", "Faces", "Edges", "Vertices"};
  for (int i = 0; i < 8; ++i) log.infof(" - {:<19}: {} ({})", kNames[i], after.n[i], before.n[i]);
  log.infof(" - Total surface area : {:g} ({:g})", after.area, before.area);
  return shape;
}

// As Gmsh's HealShapes: a compound of every bound entity (the index's order over the
// points, curves, surfaces and volumes by ascending tag), every tag dropped, the
// compound healed and bound again from tag 1 (a script's tags after it are Gmsh's).
std::vector<DimTag> EngineImpl::healShapes(const OccSettings& s, Log& log) {
  BRep_Builder b;
  TopoDS_Compound all;
  b.MakeCompound(all);
  {
    ShapeIndex index;
    for (int d = 0; d <= 3; ++d)
      for (int t : tags(d)) index.add(impl_->find(d, t));
    for (const TopTools_IndexedMapOfShape* m :
         {&index.vertices, &index.edges, &index.wires, &index.faces, &index.shells, &index.solids})
      for (int i = 1; i <= m->Extent(); ++i) b.Add(all, m->FindKey(i));
  }
  for (int d = -2; d <= 3; ++d) {
    impl_->tagShape[slot(d)].Clear();
    impl_->shapeTag[slot(d)].Clear();
    impl_->maxTag[slot(d)] = 0;
  }
  TopoDS_Shape healed = guarded("HealShapes", [&] { return scaleAndHeal(all, 1., s, log); });
  std::vector<DimTag> out;
  impl_->multiBind(healed, -1, out, false, true);
  return out;
}

}  // namespace geovm::geo::occ
