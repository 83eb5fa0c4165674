// The OpenCASCADE kernel's queries (boundaries in the order and orientation of Gmsh's
// model entities, bounding boxes, masses, centres of mass, point coordinates) and its
// files: STEP/IGES/BREP import (with part names) and export.
#include <BRepAdaptor_Curve.hxx>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_InterfaceModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Precision.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Compound.hxx>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <list>
#include <set>
#include <sstream>

#include "common/atomic_file.h"
#include "geometry/occ/internals.h"

namespace geovm::geo::occ {

namespace {

// The curves of a face as Gmsh's model lists them: wire by wire (face taken forward),
// each wire chained from its first curve (taken positively) through shared points;
// a degenerated curve goes first.
std::vector<int> faceCurves(const Kernel::Impl& m, const TopoDS_Shape& face, bool oriented) {
  std::vector<int> out;
  for (TopExp_Explorer w(face.Oriented(TopAbs_FORWARD), TopAbs_WIRE); w.More(); w.Next()) {
    struct E {
      int tag;
      TopoDS_Vertex b, e;
    };
    std::list<E> wire;
    std::vector<E> degenerated;
    for (TopExp_Explorer x(w.Current(), TopAbs_EDGE); x.More(); x.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(x.Current());
      if (edge.Orientation() == TopAbs_INTERNAL || !m.isBound(1, edge)) continue;
      E e{m.find(1, edge), TopExp::FirstVertex(edge), TopExp::LastVertex(edge)};
      (BRep_Tool::Degenerated(edge) ? degenerated.push_back(e) : wire.push_back(e));
    }
    for (auto it = degenerated.rbegin(); it != degenerated.rend(); ++it) wire.push_front(*it);
    TopoDS_Vertex end;
    bool first = true;
    while (!wire.empty()) {
      int sign = 0;
      auto it = wire.begin();
      if (first) {
        sign = 1;
      } else {
        for (; it != wire.end(); ++it) {
          if (it->b.IsSame(end)) {
            sign = 1;
            break;
          }
          if (it->e.IsSame(end)) {
            sign = -1;
            break;
          }
        }
        if (!sign) break;  // not a chain: Gmsh stops the loop here too
      }
      end = sign > 0 ? it->e : it->b;
      out.push_back(oriented ? sign * it->tag : it->tag);
      wire.erase(it);
      first = false;
    }
  }
  return out;
}

std::vector<int> subTags(const Kernel::Impl& m, const TopoDS_Shape& s, int dim) {
  std::set<int> tags;
  for (TopExp_Explorer e(s, shapeType(dim)); e.More(); e.Next())
    if (m.isBound(dim, e.Current())) tags.insert(m.find(dim, e.Current()));
  return {tags.begin(), tags.end()};
}

}  // namespace

std::vector<DimTag> Kernel::boundary(const std::vector<DimTag>& ents, bool combined, bool oriented,
                                     bool recursive) const {
  const Impl& m = *impl_;
  std::vector<DimTag> out;
  for (const DimTag& in : ents) {
    int tag = std::abs(in.tag);
    const TopoDS_Shape& s = m.get(in.dim, tag, "Boundary");
    if (recursive && in.dim > 0) {
      for (int t : subTags(m, s, 0)) out.push_back({0, t});
    } else if (in.dim == 3) {
      for (TopExp_Explorer sh(s, TopAbs_SHELL); sh.More(); sh.Next())
        for (TopExp_Explorer f(sh.Current(), TopAbs_FACE); f.More(); f.Next())
          if (f.Current().Orientation() != TopAbs_INTERNAL && m.isBound(2, f.Current()))
            out.push_back({2, m.find(2, f.Current())});
    } else if (in.dim == 2) {
      for (int t : faceCurves(m, s, oriented)) out.push_back({1, t});
    } else if (in.dim == 1) {
      const TopoDS_Edge& e = TopoDS::Edge(s);
      TopoDS_Vertex b = TopExp::FirstVertex(e), l = TopExp::LastVertex(e);
      if (in.tag < 0) std::swap(b, l);
      for (const TopoDS_Vertex& v : {b, l})
        if (!v.IsNull() && m.isBound(0, v)) out.push_back({0, m.find(0, v)});
    } else if (recursive) {
      out.push_back({0, tag});
    }
  }
  if (!combined) return out;
  // The boundary of the union: entities seen an odd number of times, by |tag|.
  auto absLess = [](int a, int b) { return std::abs(a) < std::abs(b); };
  std::set<int, decltype(absLess)> c[3] = {std::set<int, decltype(absLess)>(absLess),
                                           std::set<int, decltype(absLess)>(absLess),
                                           std::set<int, decltype(absLess)>(absLess)};
  for (const DimTag& e : out) {
    if (e.dim < 0 || e.dim > 2) continue;
    auto it = c[e.dim].find(e.tag);
    if (it == c[e.dim].end())
      c[e.dim].insert(e.tag);
    else
      c[e.dim].erase(it);
  }
  out.clear();
  for (int d = 0; d < 3; ++d)
    for (int t : c[d]) out.push_back({d, t});
  return out;
}

namespace {

// OCCT's box of shape s (enlarged by its tolerances), each side moved in by `shrink`
// (min > max then on flat sides, kept as such); empty for a void box.
BoundingBox shapeBox(const TopoDS_Shape& s, double shrink) {
  Bnd_Box b;
  BRepBndLib::Add(s, b);
  BoundingBox out;
  if (b.IsVoid()) return out;
  double x0, y0, z0, x1, y1, z1;
  b.Get(x0, y0, z0, x1, y1, z1);
  out.min = Vec3(x0 + shrink, y0 + shrink, z0 + shrink);
  out.max = Vec3(x1 - shrink, y1 - shrink, z1 - shrink);
  return out;
}

}  // namespace

BoundingBox Kernel::boundingBox(int dim, int tag) const {
  const TopoDS_Shape& s = impl_->get(dim, tag, "BoundingBox");
  return guarded("BoundingBox", [&] { return shapeBox(s, 0.); });
}

BoundingBox Kernel::stlBoundingBox(int dim, int tag, double linear, double angular,
                                   bool triangulate) const {
  const TopoDS_Shape& s = impl_->get(dim, tag, "BoundingBox");
  return guarded("BoundingBox", [&] {
    if (triangulate)
      for (TopExp_Explorer f(s, TopAbs_FACE); f.More(); f.Next())
        BRepMesh_IncrementalMesh(f.Current().Oriented(TopAbs_FORWARD), linear, Standard_False,
                                 angular, Standard_True);
    return shapeBox(s, linear + Precision::Confusion());  // as Gmsh, even if min > max then
  });
}

namespace {

GProp_GProps props(const TopoDS_Shape& s, int dim) {
  GProp_GProps p;
  if (dim == 1) BRepGProp::LinearProperties(s, p);
  if (dim == 2) BRepGProp::SurfaceProperties(s, p);
  if (dim == 3) BRepGProp::VolumeProperties(s, p);
  return p;
}

}  // namespace

double Kernel::mass(int dim, int tag) const {
  if (dim == 0) return 0.;
  const TopoDS_Shape& s = impl_->get(dim, tag, "Mass");
  return guarded("Mass", [&] { return props(s, dim).Mass(); });
}

Vec3 Kernel::centerOfMass(int dim, int tag) const {
  if (dim == 0) return point(tag);
  const TopoDS_Shape& s = impl_->get(dim, tag, "CenterOfMass");
  return guarded("CenterOfMass", [&] {
    gp_Pnt c = props(s, dim).CentreOfMass();
    return Vec3(c.X(), c.Y(), c.Z());
  });
}

Vec3 Kernel::point(int tag) const {
  gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(impl_->get(0, tag, "Point")));
  return Vec3(p.X(), p.Y(), p.Z());
}

// ---- curves for the mesher -------------------------------------------------------------

struct OccCurve::Impl {
  BRepAdaptor_Curve c;
};

OccCurve::OccCurve() = default;
OccCurve::~OccCurve() = default;
OccCurve::OccCurve(OccCurve&&) noexcept = default;

Vec3 OccCurve::point(double u) const {
  gp_Pnt p = impl->c.Value(u);
  return Vec3(p.X(), p.Y(), p.Z());
}

Vec3 OccCurve::d1(double u) const {
  gp_Pnt p;
  gp_Vec v;
  impl->c.D1(u, p, v);
  return Vec3(v.X(), v.Y(), v.Z());
}

Vec3 OccCurve::d2(double u) const {
  gp_Pnt p;
  gp_Vec v1, v2;
  impl->c.D2(u, p, v1, v2);
  return Vec3(v2.X(), v2.Y(), v2.Z());
}

OccCurve Kernel::curve(int tag) const {
  const TopoDS_Edge& e = TopoDS::Edge(impl_->get(1, tag, "Mesh"));
  OccCurve out;
  out.degenerated = BRep_Tool::Degenerated(e);
  TopoDS_Vertex b = TopExp::FirstVertex(e), l = TopExp::LastVertex(e);
  if (!b.IsNull() && impl_->isBound(0, b)) out.begin = impl_->find(0, b);
  if (!l.IsNull() && impl_->isBound(0, l)) out.end = impl_->find(0, l);
  if (out.degenerated) return out;
  out.impl = std::make_unique<OccCurve::Impl>();
  guarded("Mesh", [&] {
    out.impl->c.Initialize(e);
    return 0;
  });
  out.u0 = out.impl->c.FirstParameter();
  out.u1 = out.impl->c.LastParameter();
  GeomAbs_CurveType t = out.impl->c.GetType();
  out.kind = t == GeomAbs_Line                               ? OccCurve::Line
             : (t == GeomAbs_Circle || t == GeomAbs_Ellipse) ? OccCurve::Conic
                                                             : OccCurve::Other;
  return out;
}

// ---- files -----------------------------------------------------------------------------

namespace {

std::string lowerExt(const std::string& path) {
  size_t dot = path.rfind('.');
  std::string e = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

template <class Reader>
TopoDS_Shape readWith(Reader& r, const std::string& path, const char* format) {
  // OCCT's readers print their diagnostics on standard output, where a script's Printf
  // output goes: a failed read is reported by the error below instead.
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  if (r.ReadFile(path.c_str()) != IFSelect_RetDone)
    throw ScriptError(fmt::format("Merge: could not read {} file '{}'", format, path));
  r.NbRootsForTransfer();
  r.TransferRoots();
  return r.OneShape();
}

}  // namespace

std::vector<DimTag> Kernel::importShapes(const std::string& path, bool highestDimOnly,
                                         const OccSettings& s, Log& log) {
  std::string ext = lowerExt(path);
  TopoDS_Shape shape = guarded("Merge", [&] {
    TopoDS_Shape r;
    if (ext == "brep") {
      BRep_Builder b;
      if (!BRepTools::Read(r, path.c_str(), b))
        throw ScriptError(fmt::format("Merge: could not read BREP file '{}'", path));
    } else if (ext == "step" || ext == "stp") {
      STEPControl_Reader reader;  // first: it registers the unit parameter (set after it)
      if (!s.targetUnit.empty())
        Interface_Static::SetCVal("xstep.cascade.unit", s.targetUnit.c_str());
      r = readWith(reader, path, "STEP");
    } else if (ext == "iges" || ext == "igs") {
      if (!s.targetUnit.empty())
        Interface_Static::SetCVal("xstep.cascade.unit", s.targetUnit.c_str());
      IGESControl_Reader reader;
      r = readWith(reader, path, "IGES");
      // What OCCT's IGES reader prints under Gmsh (in OCCT's colours), on standard output.
      log.direct(fmt::format("\x1b[32;1mTotal number of loaded entities {}.",
                             reader.Model()->NbEntities()));
      log.direct("\x1b[0m");
    } else {
      throw ScriptError(fmt::format("Merge: '{}' is not a STEP, IGES or BREP file", path));
    }
    return r;
  });
  if (shape.IsNull()) throw ScriptError(fmt::format("Merge: '{}' holds no shape", path));
  shape = guarded("Merge", [&] { return scaleAndHeal(shape, s.scaling, s, log); });
  std::vector<DimTag> out;
  impl_->multiBind(shape, -1, out, highestDimOnly, true);
  return out;
}

void Kernel::exportShapes(const std::string& path) const {
  BRep_Builder b;
  TopoDS_Compound c;
  b.MakeCompound(c);
  for (int d = 3; d >= 0; --d)
    for (int t : tags(d)) {
      // Top-level entities only: those no bound entity of higher dimension contains.
      const TopoDS_Shape& s = impl_->find(d, t);
      bool inside = false;
      for (int up = d + 1; up <= 3 && !inside; ++up)
        for (int u : tags(up))
          for (TopExp_Explorer e(impl_->find(up, u), shapeType(d)); e.More() && !inside; e.Next())
            inside = e.Current().IsSame(s);
      if (!inside) b.Add(c, s);
    }
  std::string ext = lowerExt(path);
  std::string bytes = guarded("Save", [&] {
    std::ostringstream os;
    if (ext == "brep") {
      BRepTools::Write(c, os);
    } else if (ext == "step" || ext == "stp") {
      // OCCT writes STEP to a named file only: a scratch file, then copied.
      std::string scratch = path + ".geovm-step";
      STEPControl_Writer w;
      if (w.Transfer(c, STEPControl_AsIs) != IFSelect_RetDone ||
          w.Write(scratch.c_str()) != IFSelect_RetDone) {
        std::remove(scratch.c_str());
        throw ScriptError(fmt::format("Save: OpenCASCADE could not write '{}'", path));
      }
      std::ifstream in(scratch, std::ios::binary);
      os << in.rdbuf();
      std::remove(scratch.c_str());
    } else {
      throw ScriptError(fmt::format("Save: '{}' is not a BREP or STEP file name", path));
    }
    return os.str();
  });
  AtomicFile f;
  if (!f.open(path)) throw ScriptError(fmt::format("Save: {}", f.error()));
  f.write(bytes);
  if (!f.commit()) throw ScriptError(fmt::format("Save: {}", f.error()));
}

}  // namespace geovm::geo::occ
