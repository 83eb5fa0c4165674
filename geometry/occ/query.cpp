// The OpenCASCADE kernel's queries (boundaries in the order and orientation of Gmsh's
// model entities, bounding boxes, masses, centres of mass, point coordinates) and its
// files: STEP/IGES/BREP import (with part names) and export.
#include <dlfcn.h>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Precision.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <list>
#include <optional>
#include <set>
#include <sstream>

#include "common/atomic_file.h"
#include "geometry/occ/internals.h"

namespace geovm::geo::occ {

namespace {

// A curve of a wire with its own end points.
struct WireEdge {
  int tag;
  TopoDS_Vertex b, e;
};

// The next curve of a chain ending at `end` after curve `prev` (Gmsh's GEdgeLoop rules):
// a curve met twice at `end` (a seam) first, moved to the back of the wire so that its
// second side comes last; else the first curve at `end` other than `prev`, removed.
// Returns the signed tag (`end` moved to the curve's other end), 0 when nothing goes on
// from `end`.
int nextInChain(std::list<WireEdge>& wire, int prev, TopoDS_Vertex& end) {
  std::vector<WireEdge> at;
  for (const WireEdge& x : wire)
    if (x.b.IsSame(end) || x.e.IsSame(end)) at.push_back(x);
  auto take = [&](const WireEdge& x, bool keepOne) {
    wire.remove_if([&](const WireEdge& y) { return y.tag == x.tag; });
    if (keepOne) wire.push_back(x);
    const bool forward = x.b.IsSame(end);
    end = forward ? x.e : x.b;
    return forward ? x.tag : -x.tag;
  };
  for (const WireEdge& x : at)
    if (std::count_if(at.begin(), at.end(), [&](const WireEdge& y) { return y.tag == x.tag; }) == 2)
      return take(x, true);
  for (const WireEdge& x : at)
    if (x.tag != prev) return take(x, false);
  return 0;
}

// The curves of a face as Gmsh's model lists them (its GEdgeLoops): wire by wire (face
// taken forward), each chained from its first curve (taken positively) through shared
// points, a new chain started where one stops; a degenerated curve goes first, a second
// one where the chain reaches its point (more than two: none, as Gmsh).
std::vector<int> faceCurves(const EngineImpl::Impl& m, const TopoDS_Shape& face, bool oriented) {
  std::vector<int> out;
  for (TopExp_Explorer w(face.Oriented(TopAbs_FORWARD), TopAbs_WIRE); w.More(); w.Next()) {
    std::list<WireEdge> wire;
    std::vector<WireEdge> degenerated;
    for (TopExp_Explorer x(w.Current(), TopAbs_EDGE); x.More(); x.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(x.Current());
      if (edge.Orientation() == TopAbs_INTERNAL || !m.isBound(1, edge)) continue;
      WireEdge e{m.find(1, edge), TopExp::FirstVertex(edge), TopExp::LastVertex(edge)};
      (BRep_Tool::Degenerated(edge) ? degenerated.push_back(e) : wire.push_back(e));
    }
    std::optional<WireEdge> pending;  // the second degenerated curve
    if (degenerated.size() <= 2 && !degenerated.empty()) wire.push_front(degenerated[0]);
    if (degenerated.size() == 2) pending = degenerated[1];
    while (!wire.empty()) {  // one chain
      int prev = 0;
      TopoDS_Vertex end;
      while (!wire.empty()) {
        int next = 0;
        if (prev && pending && pending->b.IsSame(end)) {
          next = pending->tag, end = pending->e, pending.reset();
        } else if (!prev) {
          next = wire.front().tag, end = wire.front().e;
          wire.pop_front();
        } else {
          next = nextInChain(wire, std::abs(prev), end);
          if (!next) break;
        }
        out.push_back(oriented ? next : std::abs(next));
        prev = next;
      }
    }
  }
  return out;
}

std::vector<int> subTags(const EngineImpl::Impl& m, const TopoDS_Shape& s, int dim) {
  std::set<int> tags;
  for (TopExp_Explorer e(s, shapeType(dim)); e.More(); e.Next())
    if (m.isBound(dim, e.Current())) tags.insert(m.find(dim, e.Current()));
  return {tags.begin(), tags.end()};
}

}  // namespace

std::vector<DimTag> EngineImpl::boundary(const std::vector<DimTag>& ents, bool combined,
                                         bool oriented, bool recursive) const {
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

BoundingBox EngineImpl::boundingBox(int dim, int tag) const {
  const TopoDS_Shape& s = impl_->get(dim, tag, "BoundingBox");
  return guarded("BoundingBox", [&] { return shapeBox(s, 0.); });
}

BoundingBox EngineImpl::stlBoundingBox(int dim, int tag, double linear, double angular,
                                       bool triangulate) const {
  const TopoDS_Shape& s = impl_->get(dim, tag, "BoundingBox");
  return guarded("BoundingBox", [&] {
    // A face is triangulated once, as Gmsh's (OCCFace keeps its STL triangles): its
    // triangulation stays in its shape, and the next boxes reuse it.
    TopLoc_Location loc;
    if (triangulate)
      for (TopExp_Explorer f(s, TopAbs_FACE); f.More(); f.Next())
        if (BRep_Tool::Triangulation(TopoDS::Face(f.Current()), loc).IsNull())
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

double EngineImpl::mass(int dim, int tag) const {
  if (dim == 0) return 0.;
  const TopoDS_Shape& s = impl_->get(dim, tag, "Mass");
  return guarded("Mass", [&] { return props(s, dim).Mass(); });
}

Vec3 EngineImpl::centerOfMass(int dim, int tag) const {
  if (dim == 0) return point(tag);
  const TopoDS_Shape& s = impl_->get(dim, tag, "CenterOfMass");
  return guarded("CenterOfMass", [&] {
    gp_Pnt c = props(s, dim).CentreOfMass();
    return Vec3(c.X(), c.Y(), c.Z());
  });
}

Vec3 EngineImpl::point(int tag) const {
  gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(impl_->get(0, tag, "Point")));
  return Vec3(p.X(), p.Y(), p.Z());
}

// ---- files -----------------------------------------------------------------------------

namespace {

std::string lowerExt(const std::string& path) {
  size_t dot = path.rfind('.');
  std::string e = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

// The data exchange module (exchange.h), loaded from the folder of this module the
// first time a STEP or IGES file is read or written.
Exchange& exchange(EngineImpl::Impl& m) {
  if (m.exchange) return *m.exchange;
  Dl_info self;
  std::string dir = ".";
  if (dladdr(reinterpret_cast<void*>(&lowerExt), &self) && self.dli_fname) {
    dir = self.dli_fname;
    const size_t slash = dir.rfind('/');
    dir = slash == std::string::npos ? "." : dir.substr(0, slash);
  }
  const std::string path = dir + "/libgeovm_occ_io.so";
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  auto make = handle ? reinterpret_cast<NewExchangeFn>(dlsym(handle, kNewExchangeSymbol)) : nullptr;
  if (!make)
    throw ScriptError(fmt::format("OpenCASCADE's STEP and IGES module could not be loaded ({})",
                                  handle ? "no entry point" : dlerror()));
  m.exchange.reset(make());
  return *m.exchange;
}

}  // namespace

std::vector<DimTag> EngineImpl::importShapes(const std::string& path, bool highestDimOnly,
                                             const OccSettings& s, Log& log) {
  std::string ext = lowerExt(path);
  TopoDS_Shape shape = guarded("Merge", [&] {
    TopoDS_Shape r;
    if (ext == "brep") {
      BRep_Builder b;
      if (!BRepTools::Read(r, path.c_str(), b))
        throw ScriptError(fmt::format("Merge: could not read BREP file '{}'", path));
    } else if (ext == "step" || ext == "stp" || ext == "iges" || ext == "igs") {
      const bool iges = ext[0] == 'i';
      int loaded = 0;
      r = exchange(*impl_).read(path, iges, s.targetUnit, loaded);
      if (iges) {
        // What OCCT's IGES reader prints under Gmsh (in OCCT's colours), on standard output.
        log.direct(fmt::format("\x1b[32;1mTotal number of loaded entities {}.", loaded));
        log.direct("\x1b[0m");
      }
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

void EngineImpl::exportShapes(const std::string& path) const {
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
      try {
        exchange(*impl_).writeStep(c, scratch);
      } catch (...) {
        std::remove(scratch.c_str());
        throw;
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
