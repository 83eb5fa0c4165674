// The OpenCASCADE kernel's operations: booleans with Gmsh's tag preservation,
// transformations (tags kept), copies, extrusions along a vector, revolutions and
// pipes (top, body and lateral entities returned as Gmsh returns them), fillets,
// chamfers and Coherence (fragments of everything).
#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepBuilderAPI_GTransform.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepFilletAPI_MakeChamfer.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepOffsetAPI_MakePipe.hxx>
#include <BRepOffsetAPI_MakeThickSolid.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRep_Builder.hxx>
#include <ShapeFix_Solid.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_GTrsf.hxx>

#include <cmath>

#include "geometry/occ/internals.h"

namespace geovm::geo::occ {

namespace {

TopoDS_Compound compoundOf(const EngineImpl::Impl& m, const std::vector<DimTag>& ents,
                           const char* what) {
  BRep_Builder b;
  TopoDS_Compound c;
  b.MakeCompound(c);
  for (const DimTag& e : ents) b.Add(c, m.get(e.dim, std::abs(e.tag), what));
  return c;
}

// The history of one boolean input.
struct History {
  TopoDS_Shape original;
  TopTools_ListOfShape modified, generated;
  bool deleted = false;
};

template <class Algo>
void record(Algo& algo, const TopTools_ListOfShape& inputs, std::vector<History>& h) {
  for (TopTools_ListIteratorOfListOfShape it(inputs); it.More(); it.Next())
    h.push_back({it.Value(), algo.Modified(it.Value()), algo.Generated(it.Value()),
                 algo.IsDeleted(it.Value())});
}

const char* opName(BooleanOp op) {
  switch (op) {
    case BooleanOp::Union: return "BooleanUnion";
    case BooleanOp::Intersection: return "BooleanIntersection";
    case BooleanOp::Difference: return "BooleanDifference";
    default: return "BooleanFragments";
  }
}

// Runs the OCCT boolean `algo` on the arguments and tools; returns its result and
// records the inputs' histories.
// As Gmsh, the images of the inputs' points keep their prescribed mesh sizes.
template <class Algo>
void keepMeshSizes(Algo& algo, const TopTools_ListOfShape& shapes, EngineImpl::Impl& m) {
  for (TopTools_ListIteratorOfListOfShape it(shapes); it.More(); it.Next())
    for (TopExp_Explorer v(it.Value(), TopAbs_VERTEX); v.More(); v.Next())
      if (m.meshSize.IsBound(v.Current())) {
        const double lc = m.meshSize.Find(v.Current());
        for (TopTools_ListIteratorOfListOfShape im(algo.Modified(v.Current())); im.More();
             im.Next())
          m.meshSize.Bind(im.Value(), lc);
      }
}

template <class Algo>
TopoDS_Shape runBoolean(Algo& algo, const TopTools_ListOfShape& objects,
                        const TopTools_ListOfShape* tools, const OccSettings& s,
                        std::vector<History>& h, const char* what, EngineImpl::Impl& m) {
  algo.SetRunParallel(s.parallel);
  algo.SetArguments(objects);
  if constexpr (!std::is_same_v<Algo, BRepAlgoAPI_BuilderAlgo>) algo.SetTools(*tools);
  if (s.toleranceBoolean > 0) algo.SetFuzzyValue(s.toleranceBoolean);
  algo.Build();
  if (!algo.IsDone())
    throw ScriptError(fmt::format("{}: the OpenCASCADE boolean operation failed", what));
  record(algo, objects, h);
  if (tools) record(algo, *tools, h);
  keepMeshSizes(algo, objects, m);
  if (tools) keepMeshSizes(algo, *tools, m);
  return algo.Shape();
}

}  // namespace

std::vector<DimTag> EngineImpl::booleanOp(BooleanOp op, int tag, const std::vector<DimTag>& objects,
                                          const std::vector<DimTag>& tools, bool removeObject,
                                          bool removeTool, const OccSettings& s, Log& log) {
  const char* what = opName(op);
  Impl& m = *impl_;
  if (objects.empty()) return {};
  if (tag >= 0 && m.isBound(objects[0].dim, tag))
    throw ScriptError(fmt::format("{}: OpenCASCADE entity with tag {} already exists", what, tag));
  int minDim = 3;
  TopTools_ListOfShape objShapes, toolShapes;
  for (const DimTag& e : objects)
    objShapes.Append(m.get(e.dim, e.tag, what)), minDim = std::min(minDim, e.dim);
  for (const DimTag& e : tools)
    toolShapes.Append(m.get(e.dim, e.tag, what)), minDim = std::min(minDim, e.dim);

  std::vector<History> h;
  TopoDS_Shape result = guarded(what, [&] {
    switch (op) {
      case BooleanOp::Union: {
        BRepAlgoAPI_Fuse a;
        TopoDS_Shape r = runBoolean(a, objShapes, &toolShapes, s, h, what, m);
        if (s.unionUnify) {
          // Merge faces and edges lying on the same geometry (no internal seams).
          ShapeUpgrade_UnifySameDomain unify(r);
          unify.Build();
          r = unify.Shape();
        }
        return r;
      }
      case BooleanOp::Intersection: {
        BRepAlgoAPI_Common a;
        return runBoolean(a, objShapes, &toolShapes, s, h, what, m);
      }
      case BooleanOp::Difference: {
        BRepAlgoAPI_Cut a;
        return runBoolean(a, objShapes, &toolShapes, s, h, what, m);
      }
      default: {
        BRepAlgoAPI_BuilderAlgo a;
        TopTools_ListOfShape all = objShapes;
        TopTools_ListOfShape t2 = toolShapes;
        all.Append(t2);
        return runBoolean(a, all, nullptr, s, h, what, m);
      }
    }
  });

  std::vector<DimTag> in = objects;
  in.insert(in.end(), tools.begin(), tools.end());
  std::vector<DimTag> out;
  auto removes = [&](size_t i) { return i < objects.size() ? removeObject : removeTool; };
  if (tag >= 0 || !s.preserveNumbering) {
    for (size_t i = 0; i < in.size(); ++i)
      if (removes(i) && m.isBound(in[i].dim, in[i].tag))
        m.unbind(TopoDS_Shape(m.find(in[i].dim, in[i].tag)), in[i].dim, in[i].tag, true);
    m.multiBind(result, tag, out, tag >= 0, true, tag < 0);
  } else {
    // Keep the tags of inputs left unchanged, or replaced by a single shape.
    m.toPreserve.clear();
    for (size_t i = 0; i < in.size(); ++i) {
      int dim = in[i].dim, t = in[i].tag;
      if (h[i].deleted) {
        if (removes(i)) m.unbind(h[i].original, dim, t, true);
      } else if (h[i].modified.Extent() == 0) {
        if (m.toPreserve.insert({dim, t}).second) out.push_back({dim, t});
      } else if (h[i].modified.Extent() == 1) {
        if (removes(i)) {
          m.unbind(h[i].original, dim, t, true);
          m.bind(h[i].modified.First(), dim, t, false);
          int nt = m.find(dim, h[i].modified.First());
          if (nt != t) log.infof("Could not preserve tag of {}D object {} (->{})", dim, t, nt);
          if (m.toPreserve.insert({dim, nt}).second) out.push_back({dim, nt});
        }
      } else if (removes(i)) {
        m.unbind(h[i].original, dim, t, true);
      }
    }
    for (int d = -2; d <= 3; ++d) m.recomputeMax(d);
    m.multiBind(result, -1, out, false, true, true);
    m.toPreserve.clear();
  }
  std::vector<DimTag> filtered;
  for (const DimTag& e : out)
    if (e.dim >= minDim) filtered.push_back(e);
  return filtered;
}

void EngineImpl::removeAllDuplicates(const OccSettings& s, Log& log) {
  int top = 0;
  for (int d = 3; d >= 0 && !top; --d)
    if (!tags(d).empty()) top = d;
  std::vector<DimTag> all;
  for (int t : tags(top)) all.push_back({top, t});
  booleanOp(BooleanOp::Fragments, -1, all, {}, true, true, s, log);
}

namespace {

// The simple shapes of a compound, one per input entity (Gmsh's _addSimpleShapes).
void simpleShapes(const TopoDS_Shape& s, std::vector<TopoDS_Shape>& out) {
  if (s.ShapeType() != TopAbs_COMPOUND && s.ShapeType() != TopAbs_COMPSOLID) {
    out.push_back(s);
    return;
  }
  for (TopoDS_Iterator it(s); it.More(); it.Next()) simpleShapes(it.Value(), out);
}

}  // namespace

// Applies `tfo` (BRepBuilderAPI_Transform or _GTransform) to the entities as one
// compound (shared boundaries moved once) and rebinds each result to its tag.
template <class Tfo>
void transformShapes(EngineImpl& k, EngineImpl::Impl& m, const std::vector<DimTag>& ents, Tfo& tfo,
                     const char* what) {
  TopoDS_Compound c = compoundOf(m, ents, what);
  std::vector<TopoDS_Shape> inShapes, outShapes;
  simpleShapes(c, inShapes);
  TopoDS_Shape result = guarded(what, [&] {
    tfo.Perform(c, Standard_False);
    if (!tfo.IsDone())
      throw ScriptError(fmt::format("{}: could not apply the transformation", what));
    return tfo.Shape();
  });
  // Mesh sizes follow the points.
  for (TopExp_Explorer e(c, TopAbs_VERTEX); e.More(); e.Next())
    if (m.meshSize.IsBound(e.Current())) {
      TopoDS_Shape moved = tfo.ModifiedShape(e.Current());
      if (!moved.IsNull()) m.meshSize.Bind(moved, m.meshSize.Find(e.Current()));
    }
  simpleShapes(result, outShapes);
  if (inShapes.size() != ents.size() || outShapes.size() != inShapes.size())
    throw ScriptError(
        fmt::format("{}: the OpenCASCADE transformation changed the number of shapes", what));
  for (size_t i = 0; i < ents.size(); ++i) {
    m.unbindAll(inShapes[i]);
    for (int d = -2; d <= 3; ++d) m.recomputeMax(d);
    m.bind(outShapes[i], ents[i].dim, std::abs(ents[i].tag), true);
  }
}

void EngineImpl::translate(const std::vector<DimTag>& ents, const Vec3& t) {
  gp_Trsf tr;
  tr.SetTranslation(gp_Vec(t.x(), t.y(), t.z()));
  BRepBuilderAPI_Transform tfo(tr);
  transformShapes(*this, *impl_, ents, tfo, "Translate");
}

void EngineImpl::rotate(const std::vector<DimTag>& ents, const Vec3& p, const Vec3& axis,
                        double angle) {
  gp_Trsf tr;
  guarded("Rotate", [&] {
    tr.SetRotation(gp_Ax1(gp_Pnt(p.x(), p.y(), p.z()), gp_Dir(axis.x(), axis.y(), axis.z())),
                   angle);
    return 0;
  });
  BRepBuilderAPI_Transform tfo(tr);
  transformShapes(*this, *impl_, ents, tfo, "Rotate");
}

void EngineImpl::affine(const std::vector<DimTag>& ents, const AffineMap& a) {
  gp_GTrsf gt;
  gt.SetVectorialPart(gp_Mat(a[0], a[1], a[2], a[4], a[5], a[6], a[8], a[9], a[10]));
  gt.SetTranslationPart(gp_XYZ(a[3], a[7], a[11]));
  BRepBuilderAPI_GTransform tfo(gt);
  transformShapes(*this, *impl_, ents, tfo, "Affine");
}

std::vector<DimTag> EngineImpl::copy(const std::vector<DimTag>& ents) {
  std::vector<DimTag> out;
  for (const DimTag& e : ents) {
    const TopoDS_Shape& s = impl_->get(e.dim, std::abs(e.tag), "Duplicata");
    BRepBuilderAPI_Copy copier;
    TopoDS_Shape c = guarded("Duplicata", [&] {
      copier.Perform(s);
      return copier.Shape();
    });
    // As Gmsh, the copies of points keep their prescribed mesh sizes.
    for (TopExp_Explorer v(s, TopAbs_VERTEX); v.More(); v.Next())
      if (impl_->meshSize.IsBound(v.Current()))
        impl_->meshSize.Bind(copier.ModifiedShape(v.Current()), impl_->meshSize.Find(v.Current()));
    int t = impl_->nextTag(e.dim);
    impl_->bind(c, e.dim, t, true);
    out.push_back({e.dim, t});
  }
  return out;
}

namespace {

// The top, body and lateral shapes of each swept input (Gmsh's order: faces, else
// edges, else vertices of the compound); returns the body dimension (0 if none).
template <class Sweep>
int sweptShapes(const TopoDS_Compound& c, Sweep& sweep, std::vector<TopoDS_Shape>& top,
                std::vector<TopoDS_Shape>& body, std::vector<std::vector<TopoDS_Shape>>& lateral) {
  struct Level {
    TopAbs_ShapeEnum type, sub;
    int bodyDim;
  };
  for (Level l : {Level{TopAbs_FACE, TopAbs_EDGE, 3}, Level{TopAbs_EDGE, TopAbs_VERTEX, 2},
                  Level{TopAbs_VERTEX, TopAbs_SHAPE, 1}}) {
    for (TopExp_Explorer e(c, l.type); e.More(); e.Next()) {
      top.push_back(sweep.LastShape(e.Current()));
      body.push_back(sweep.Shape(e.Current()));
      lateral.emplace_back();
      if (l.sub != TopAbs_SHAPE)
        for (TopExp_Explorer s(e.Current(), l.sub); s.More(); s.Next())
          lateral.back().push_back(sweep.Shape(s.Current()));
    }
    if (!top.empty()) return l.bodyDim;
  }
  return 0;
}

}  // namespace

// As Gmsh: the top point of each swept point gets the mesh size of the point it comes
// from (the point itself: sweeps do not copy their input).
template <class Sweep>
void copySweptSizes(EngineImpl::Impl& m, const TopoDS_Shape& c, Sweep& sweep) {
  for (TopExp_Explorer v(c, TopAbs_VERTEX); v.More(); v.Next()) {
    const TopoDS_Shape bottom = sweep.FirstShape(v.Current());
    if (!m.meshSize.IsBound(bottom)) continue;
    const double lc = m.meshSize.Find(bottom);
    const TopoDS_Shape top = sweep.LastShape(v.Current());
    if (!top.IsNull() && !m.meshSize.IsBound(top)) m.meshSize.Bind(top, lc);
  }
}

// As Gmsh's extrusion attributes: with Layers, each face of the swept compound records
// its top (a copy of it) and its volume, each edge its top and its lateral face, each
// vertex its lateral edge, all with the sweep's transform and `layers`.
template <class Sweep>
void recordLayers(EngineImpl::Impl& m, const TopoDS_Compound& c, Sweep& sweep,
                  const ExtrudeLayers& layers, const ExtrudeTransform& t, double tolerance) {
  auto add = [&](int dim, const TopoDS_Shape& shape, ExtrusionInfo::Mode mode, int sourceDim,
                 const TopoDS_Shape& source) {
    if (shape.IsNull()) return;
    EngineImpl::Impl::ExtrudeRecord r;
    r.dim = dim, r.shape = shape, r.sourceDim = sourceDim, r.source = source;
    r.info.mode = mode, r.info.transform = t, r.info.layers = layers;
    r.tolerance = tolerance;
    m.extrudeRecords.push_back(std::move(r));
  };
  const auto copied = ExtrusionInfo::Copied, extruded = ExtrusionInfo::Extruded;
  for (TopExp_Explorer e(c, TopAbs_FACE); e.More(); e.Next()) {
    add(2, sweep.LastShape(e.Current()), copied, 2, sweep.FirstShape(e.Current()));
    add(3, sweep.Shape(e.Current()), extruded, 2, sweep.FirstShape(e.Current()));
  }
  for (TopExp_Explorer e(c, TopAbs_EDGE); e.More(); e.Next()) {
    add(1, sweep.LastShape(e.Current()), copied, 1, sweep.FirstShape(e.Current()));
    add(2, sweep.Shape(e.Current()), extruded, 1, sweep.FirstShape(e.Current()));
  }
  for (TopExp_Explorer e(c, TopAbs_VERTEX); e.More(); e.Next())
    add(1, sweep.Shape(e.Current()), extruded, 0, sweep.FirstShape(e.Current()));
}

// One sweep per input dimension (Gmsh's order: points first): `make(compound)` returns
// the result and fills top/body/lateral.
template <class Make>
std::vector<DimTag> sweepPerDim(EngineImpl::Impl& m, const std::vector<DimTag>& ents,
                                const OccSettings& s, const char* what, Make make) {
  std::vector<DimTag> all;
  for (int dim = 0; dim <= 3; ++dim) {
    std::vector<DimTag> in;
    for (const DimTag& e : ents)
      if (e.dim == dim) in.push_back(e);
    if (in.empty()) continue;
    TopoDS_Compound c = compoundOf(m, in, what);
    std::vector<TopoDS_Shape> top, body;
    std::vector<std::vector<TopoDS_Shape>> lateral;
    int bodyDim = 0;
    TopoDS_Shape r = guarded(what, [&] { return make(c, top, body, lateral, bodyDim); });
    std::vector<DimTag> out;
    m.multiBind(r, -1, out, true, true);
    if (bodyDim >= 1 && top.size() == in.size() && body.size() == in.size()) {
      out.clear();
      for (size_t i = 0; i < top.size(); ++i) {
        if (m.isBound(bodyDim - 1, top[i]))
          out.push_back({bodyDim - 1, m.find(bodyDim - 1, top[i])});
        if (m.isBound(bodyDim, body[i])) out.push_back({bodyDim, m.find(bodyDim, body[i])});
        if (s.extrudeReturnLateral)
          for (const TopoDS_Shape& l : lateral[i])
            if (m.isBound(bodyDim - 1, l)) out.push_back({bodyDim - 1, m.find(bodyDim - 1, l)});
      }
    }
    all.insert(all.end(), out.begin(), out.end());
  }
  return all;
}

std::vector<DimTag> EngineImpl::extrude(const std::vector<DimTag>& ents, const Vec3& t,
                                        const OccSettings& s, const ExtrudeLayers* layers) {
  ExtrudeTransform tr;
  tr.kind = ExtrudeKind::Translate, tr.translation = t;
  return sweepPerDim(*impl_, ents, s, "Extrude",
                     [&](const TopoDS_Compound& c, auto& top, auto& body, auto& lat, int& d) {
                       BRepPrimAPI_MakePrism p(c, gp_Vec(t.x(), t.y(), t.z()), Standard_False);
                       p.Build();
                       if (!p.IsDone()) throw ScriptError("Extrude: OpenCASCADE could not extrude");
                       BRepSweep_Prism prism = p.Prism();
                       d = sweptShapes(c, prism, top, body, lat);
                       copySweptSizes(*impl_, c, prism);
                       if (layers) recordLayers(*impl_, c, prism, *layers, tr, s.tolerance);
                       return p.Shape();
                     });
}

// As Gmsh, a revolution of 2 pi or more gets no layers (OCCT drops the seam's source
// edge, so its mesh cannot be swept): the caller warns.
std::vector<DimTag> EngineImpl::revolve(const std::vector<DimTag>& ents, const Vec3& pt,
                                        const Vec3& axis, double angle, const OccSettings& s,
                                        const ExtrudeLayers* layers) {
  ExtrudeTransform tr;
  tr.kind = ExtrudeKind::Rotate, tr.axis = axis, tr.point = pt, tr.angle = angle;
  if (angle >= 2 * M_PI) layers = nullptr;
  return sweepPerDim(*impl_, ents, s, "Extrude",
                     [&](const TopoDS_Compound& c, auto& top, auto& body, auto& lat, int& d) {
                       gp_Ax1 ax(gp_Pnt(pt.x(), pt.y(), pt.z()),
                                 gp_Dir(axis.x(), axis.y(), axis.z()));
                       BRepPrimAPI_MakeRevol r(c, ax, angle, Standard_False);
                       r.Build();
                       if (!r.IsDone()) throw ScriptError("Extrude: OpenCASCADE could not revolve");
                       BRepSweep_Revol revol = r.Revol();
                       d = sweptShapes(c, revol, top, body, lat);
                       copySweptSizes(*impl_, c, revol);
                       if (layers) recordLayers(*impl_, c, revol, *layers, tr, s.tolerance);
                       return r.Shape();
                     });
}

std::vector<DimTag> EngineImpl::pipe(const std::vector<DimTag>& ents, int wire,
                                     const OccSettings& s) {
  TopoDS_Wire w = TopoDS::Wire(impl_->get(-1, wire, "Extrude"));
  return sweepPerDim(*impl_, ents, s, "Extrude",
                     [&](const TopoDS_Compound& c, auto&, auto&, auto&, int& d) {
                       BRepOffsetAPI_MakePipe p(w, c, GeomFill_IsDiscreteTrihedron);
                       p.Build();
                       if (!p.IsDone())
                         throw ScriptError("Extrude: OpenCASCADE could not create the pipe");
                       d = 0;
                       return p.Shape();
                     });
}

namespace {

// Fillet (mode 0) or chamfer (mode 1) of the volumes' edges.
std::vector<DimTag> filletOrChamfer(EngineImpl::Impl& m, int mode, const std::vector<int>& volumes,
                                    const std::vector<int>& curves,
                                    const std::vector<int>& surfaces, const std::vector<double>& p,
                                    bool removeVolume, const OccSettings& s) {
  const char* what = mode ? "Chamfer" : "Fillet";
  std::vector<TopoDS_Edge> edges;
  std::vector<TopoDS_Face> faces;
  for (int c : curves) edges.push_back(TopoDS::Edge(m.get(1, c, what)));
  for (int f : surfaces) faces.push_back(TopoDS::Face(m.get(2, f, what)));
  if (mode && edges.size() != faces.size())
    throw ScriptError("Chamfer: needs as many surfaces as curves");
  if (p.size() != 1 && p.size() != edges.size() && p.size() != 2 * edges.size())
    throw ScriptError(fmt::format("{}: needs 1, {} or {} values, not {}", what, edges.size(),
                                  2 * edges.size(), p.size()));
  BRep_Builder b;
  TopoDS_Compound c;
  b.MakeCompound(c);
  for (int v : volumes) {
    TopoDS_Shape sh = m.get(3, v, what);
    if (removeVolume) m.unbind(sh, 3, v, true);
    if (s.autoFix) {
      ShapeFix_Solid fix(TopoDS::Solid(sh));
      fix.Perform();
      sh = fix.Solid();
    }
    b.Add(c, sh);
  }
  auto value = [&](size_t i, int k) {
    return p.size() == 1 ? p[0] : p.size() == edges.size() ? p[i] : p[2 * i + k];
  };
  TopoDS_Shape r = guarded(what, [&]() -> TopoDS_Shape {
    if (mode == 0) {
      BRepFilletAPI_MakeFillet f(c);
      for (size_t i = 0; i < edges.size(); ++i) {
        if (p.size() == 2 * edges.size() && p.size() != 1)
          f.Add(value(i, 0), value(i, 1), edges[i]);  // radius varying from end to end
        else
          f.Add(value(i, 0), edges[i]);
      }
      f.Build();
      if (!f.IsDone()) throw ScriptError("Fillet: OpenCASCADE could not compute the fillet");
      return f.Shape();
    }
    BRepFilletAPI_MakeChamfer f(c);
    for (size_t i = 0; i < edges.size(); ++i) f.Add(value(i, 0), value(i, 1), edges[i], faces[i]);
    f.Build();
    if (!f.IsDone()) throw ScriptError("Chamfer: OpenCASCADE could not compute the chamfer");
    return f.Shape();
  });
  if (r.IsNull()) throw ScriptError(fmt::format("{}: the result is empty", what));
  std::vector<DimTag> out;
  m.multiBind(r, -1, out, true, true);
  return out;
}

}  // namespace

std::vector<DimTag> EngineImpl::fillet(const std::vector<int>& volumes,
                                       const std::vector<int>& curves,
                                       const std::vector<double>& radii, bool removeVolume,
                                       const OccSettings& s) {
  return filletOrChamfer(*impl_, 0, volumes, curves, {}, radii, removeVolume, s);
}

std::vector<DimTag> EngineImpl::chamfer(const std::vector<int>& volumes,
                                        const std::vector<int>& curves,
                                        const std::vector<int>& surfaces,
                                        const std::vector<double>& distances, bool removeVolume,
                                        const OccSettings& s) {
  return filletOrChamfer(*impl_, 1, volumes, curves, surfaces, distances, removeVolume, s);
}

// `ThickSolid(t) = {solid, offset, faces..}`: the solid hollowed to a wall of the given
// thickness, open at the listed faces (OCCT's offset by join, as Gmsh); the input stays.
std::vector<DimTag> EngineImpl::thickSolid(int tag, int solid, const std::vector<int>& excluded,
                                           double offset, const OccSettings& s) {
  const char* what = "ThickSolid";
  impl_->checkFree(3, tag);
  TopoDS_Shape sh = impl_->get(3, solid, what);
  TopTools_ListOfShape faces;
  for (int f : excluded) faces.Append(impl_->get(2, f, what));
  TopoDS_Shape r = guarded(what, [&] {
    BRepOffsetAPI_MakeThickSolid ts;
    ts.MakeThickSolidByJoin(sh, faces, offset, s.tolerance);
    if (!ts.IsDone()) throw ScriptError("ThickSolid: OpenCASCADE could not build the thick solid");
    return ts.Shape();
  });
  std::vector<DimTag> out;
  impl_->multiBind(r, tag, out, true, true);
  return out;
}

}  // namespace geovm::geo::occ
