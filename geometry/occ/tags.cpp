// The OpenCASCADE kernel's tag bookkeeping (Gmsh's OCC_Internals rules): binding and
// unbinding shapes and their sub-shapes, the highest tags, multi-binding of results,
// the model synchronisation that tags unbound sub-shapes (and finds the layered
// extrusions recorded on their shapes), and the entity listing.
#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <TopTools_IndexedMapOfShape.hxx>

#include <algorithm>

#include "geometry/occ/internals.h"

namespace geovm::geo::occ {

TopAbs_ShapeEnum shapeType(int dim) {
  switch (dim) {
    case -2: return TopAbs_SHELL;
    case -1: return TopAbs_WIRE;
    case 0: return TopAbs_VERTEX;
    case 1: return TopAbs_EDGE;
    case 2: return TopAbs_FACE;
    default: return TopAbs_SOLID;
  }
}

const char* dimWord(int dim) {
  static const char* w[] = {"surface loop", "curve loop", "point", "curve", "surface", "volume"};
  return w[slot(std::clamp(dim, -2, 3))];
}

namespace {

// The sub-shape dimensions bound with a shape, in Gmsh's order.
std::vector<int> subDims(int dim) {
  switch (dim) {
    case 3: return {-2, 2};
    case -2: return {2};
    case 2: return {-1, 1};
    case -1: return {1};
    case 1: return {0};
    default: return {};
  }
}

// The dimension whose bound shapes keep a shape of `dim` bound (0 for none).
int userDim(int dim) {
  switch (dim) {
    case 0: return 1;
    case 1: return 2;
    case -1: return 2;
    case 2: return 3;
    case -2: return 3;
    default: return 99;
  }
}

bool contains(const TopoDS_Shape& parent, const TopoDS_Shape& s, TopAbs_ShapeEnum type) {
  for (TopExp_Explorer e(parent, type); e.More(); e.Next())
    if (e.Current().IsSame(s)) return true;
  return false;
}

}  // namespace

const TopoDS_Shape& EngineImpl::Impl::get(int dim, int tag, const char* what) const {
  if (!isBound(dim, tag))
    throw ScriptError(fmt::format("{}: unknown OpenCASCADE {} {}", what, dimWord(dim), tag));
  return find(dim, tag);
}

void EngineImpl::Impl::checkFree(int dim, int tag) const {
  if (tag >= 0 && isBound(dim, tag))
    throw ScriptError(fmt::format("OpenCASCADE {} with tag {} already exists", dimWord(dim), tag));
}

void EngineImpl::Impl::recomputeMax(int dim) {
  int m = 0;
  for (TopTools_DataMapIteratorOfDataMapOfIntegerShape it(tagShape[slot(dim)]); it.More();
       it.Next())
    m = std::max(m, it.Key());
  maxTag[slot(dim)] = m;
}

void EngineImpl::Impl::bind(const TopoDS_Shape& s, int dim, int tag, bool recursive) {
  if (s.IsNull()) return;
  // A shape keeps its first tag; a tag given again moves to the new shape (the old
  // shape stays findable by shape, as in Gmsh).
  if (!shapeTag[slot(dim)].IsBound(s)) {
    shapeTag[slot(dim)].Bind(s, tag);
    tagShape[slot(dim)].Bind(tag, s);
    bumpMax(dim, tag);
  }
  if (!recursive) return;
  for (int d : subDims(dim))
    for (TopExp_Explorer e(s, shapeType(d)); e.More(); e.Next())
      if (!isBound(d, e.Current())) bind(e.Current(), d, nextTag(d), true);
}

void EngineImpl::Impl::unbind(const TopoDS_Shape& s, int dim, int tag, bool recursive) {
  int up = userDim(dim);
  if (up <= 3)
    for (TopTools_DataMapIteratorOfDataMapOfIntegerShape it(tagShape[slot(up)]); it.More();
         it.Next())
      if (contains(it.Value(), s, shapeType(dim))) return;
  if (toPreserve.count({dim, tag})) return;
  shapeTag[slot(dim)].UnBind(s);
  tagShape[slot(dim)].UnBind(tag);
  recomputeMax(dim);
  if (!recursive) return;
  for (int d : subDims(dim))
    for (TopExp_Explorer e(s, shapeType(d)); e.More(); e.Next())
      if (isBound(d, e.Current())) unbind(e.Current(), d, find(d, e.Current()), true);
}

void EngineImpl::Impl::unbindAll(const TopoDS_Shape& s) {
  for (int d : {3, -2, 2, -1, 1, 0})
    for (TopExp_Explorer e(s, shapeType(d)); e.More(); e.Next())
      if (isBound(d, e.Current())) {
        int t = find(d, e.Current());
        shapeTag[slot(d)].UnBind(e.Current());
        tagShape[slot(d)].UnBind(t);
      }
}

void EngineImpl::Impl::multiBind(const TopoDS_Shape& s, int tag, std::vector<DimTag>& out,
                                 bool highestDimOnly, bool recursive, bool returnNewOnly) {
  int count = 0;
  for (int dim : {3, 2, 1, 0}) {
    for (TopExp_Explorer e(s, shapeType(dim)); e.More(); e.Next()) {
      bool exists = false;
      int t = tag;
      if (t <= 0) {
        if (isBound(dim, e.Current())) {
          t = find(dim, e.Current());
          exists = true;
        } else {
          t = nextTag(dim);
        }
      } else if (count) {
        throw ScriptError(
            fmt::format("cannot bind several {}s to the single tag {}", dimWord(dim), t));
      }
      if (!exists) bind(e.Current(), dim, t, recursive);
      if (!exists || !returnNewOnly) out.push_back({dim, t});
      ++count;
    }
    if (highestDimOnly && count) return;
  }
}

int EngineImpl::Impl::bindNew(const TopoDS_Shape& s, int dim, int tag) {
  if (tag < 0) tag = nextTag(dim);
  bind(s, dim, tag, true);
  return tag;
}

// ---- Kernel: tags ------------------------------------------------------------------

EngineImpl::EngineImpl() : impl_(std::make_unique<Impl>()) {}
EngineImpl::~EngineImpl() = default;

int EngineImpl::maxTag(int dim) const { return dim < -2 || dim > 3 ? 0 : impl_->maxTag[slot(dim)]; }

void EngineImpl::setMaxTag(int dim, int tag) {
  if (dim >= -2 && dim <= 3) impl_->bumpMax(dim, tag);
}

bool EngineImpl::has(int dim, int tag) const {
  return dim >= -2 && dim <= 3 && impl_->isBound(dim, tag);
}

namespace {

// The bound tags of dimension dim, ascending.
std::vector<int> sortedTags(const EngineImpl::Impl& m, int dim) {
  std::vector<int> out;
  for (TopTools_DataMapIteratorOfDataMapOfIntegerShape it(m.tagShape[slot(dim)]); it.More();
       it.Next())
    out.push_back(it.Key());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<int> EngineImpl::tags(int dim) const { return sortedTags(*impl_, dim); }

bool EngineImpl::empty() const {
  for (const auto& m : impl_->tagShape)
    if (!m.IsEmpty()) return false;
  return true;
}

void EngineImpl::clear() { impl_ = std::make_unique<Impl>(); }

const std::vector<std::pair<DimTag, std::string>>& EngineImpl::names() const {
  return impl_->names;
}

void EngineImpl::remove(const std::vector<DimTag>& ents, bool recursive) {
  for (const DimTag& e : ents) {
    const TopoDS_Shape& s = impl_->get(e.dim, std::abs(e.tag), "Delete");
    impl_->unbind(TopoDS_Shape(s), e.dim, std::abs(e.tag), recursive);
  }
}

std::vector<int> EngineImpl::setMeshSize(const std::vector<int>& points, double lc) {
  std::vector<int> missing;
  for (int t : points) {
    if (!impl_->isBound(0, t)) {
      missing.push_back(t);
      continue;
    }
    impl_->meshSize.Bind(impl_->find(0, t), lc);
  }
  return missing;
}

namespace {

// A shape's box (OCCT's, without triangulation) as {xmin, ymin, zmin, xmax, ymax, zmax};
// false for a void box.
bool boxOf(const TopoDS_Shape& s, double b[6]) {
  Bnd_Box box;
  BRepBndLib::Add(s, box, Standard_False);
  if (box.IsVoid()) return false;
  box.Get(b[0], b[1], b[2], b[3], b[4], b[5]);
  return true;
}

bool sameBox(const double a[6], const double b[6], double tol) {
  for (int i = 0; i < 6; ++i)
    if (std::abs(a[i] - b[i]) >= tol) return false;
  return true;
}

// A box per shape, computed once: a record's, an entity's.
struct Boxes {
  bool ok = false;
  double b[6] = {0, 0, 0, 0, 0, 0};
};

// Gives the bound curves, surfaces and volumes their layered extrusions with their
// sources' tags. As Gmsh's extrusion attributes, a record is found by the entity's very
// shape, else by its box (an operation since may have replaced the shape by an equal
// one), and so is its source; a top whose chain of copies leads back to itself gets none.
void findExtrusions(EngineImpl::Impl& m) {
  m.extrusions.clear();
  if (m.extrudeRecords.empty()) return;
  std::vector<Boxes> recordBox(m.extrudeRecords.size());
  for (size_t i = 0; i < recordBox.size(); ++i)
    recordBox[i].ok = boxOf(m.extrudeRecords[i].shape, recordBox[i].b);
  std::map<std::pair<int, int>, Boxes> entityBox;
  auto boxOfEntity = [&](int dim, int tag) -> const Boxes& {
    auto [it, fresh] = entityBox.try_emplace({dim, tag});
    if (fresh) it->second.ok = boxOf(m.find(dim, tag), it->second.b);
    return it->second;
  };
  auto recordOf = [&](int dim, int tag) -> const EngineImpl::Impl::ExtrudeRecord* {
    const TopoDS_Shape& s = m.find(dim, tag);
    for (const auto& r : m.extrudeRecords)
      if (r.dim == dim && r.shape.IsSame(s)) return &r;
    const Boxes& e = boxOfEntity(dim, tag);
    for (size_t i = 0; e.ok && i < recordBox.size(); ++i)
      if (m.extrudeRecords[i].dim == dim && recordBox[i].ok &&
          sameBox(e.b, recordBox[i].b, m.extrudeRecords[i].tolerance))
        return &m.extrudeRecords[i];
    return nullptr;
  };
  auto sourceOf = [&](const EngineImpl::Impl::ExtrudeRecord& r) {
    if (m.isBound(r.sourceDim, r.source)) return m.find(r.sourceDim, r.source);
    Boxes b;
    if (!(b.ok = boxOf(r.source, b.b))) return 0;
    for (int t : sortedTags(m, r.sourceDim))
      if (const Boxes& e = boxOfEntity(r.sourceDim, t); e.ok && sameBox(b.b, e.b, r.tolerance))
        return t;
    return 0;
  };
  for (int d = 1; d <= 3; ++d)
    for (int tag : sortedTags(m, d)) {
      const EngineImpl::Impl::ExtrudeRecord* r = recordOf(d, tag);
      if (!r) continue;
      ExtrusionInfo x = r->info;
      if (!(x.source = sourceOf(*r))) continue;
      m.extrusions[{d, tag}] = x;
    }
  // A copy's chain of sources, followed as far as Gmsh does (Mesh.MaxRetries times).
  auto cycles = [&](std::pair<int, int> start) {
    std::pair<int, int> at = start;
    for (int steps = 0; steps < 10; ++steps) {
      auto x = m.extrusions.find(at);
      if (x == m.extrusions.end() || x->second.mode != ExtrusionInfo::Copied) return false;
      at.second = x->second.source;
      if (at == start) return true;
    }
    return false;
  };
  for (auto it = m.extrusions.begin(); it != m.extrusions.end();)
    it = cycles(it->first) ? m.extrusions.erase(it) : std::next(it);
}

}  // namespace

const ExtrusionInfo* EngineImpl::extrusion(int dim, int tag) const {
  auto it = impl_->extrusions.find({dim, std::abs(tag)});
  return it == impl_->extrusions.end() ? nullptr : &it->second;
}

void EngineImpl::synchronize() {
  Impl& m = *impl_;
  // Every sub-shape of the bound shapes, in Gmsh's exploration order.
  TopTools_IndexedMapOfShape maps[4];
  for (int d = 0; d <= 3; ++d)
    for (int t : tags(d)) {
      const TopoDS_Shape& s = m.find(d, t);
      for (int sd = 3; sd >= 0; --sd)
        for (TopExp_Explorer e(s, shapeType(sd)); e.More(); e.Next()) maps[sd].Add(e.Current());
    }
  for (int d = 0; d <= 3; ++d)
    for (int i = 1; i <= maps[d].Extent(); ++i)
      if (!m.isBound(d, maps[d](i))) m.bind(maps[d](i), d, m.nextTag(d), false);
  findExtrusions(m);
}

std::vector<OccEntity> EngineImpl::entities() const {
  const Impl& m = *impl_;
  std::vector<OccEntity> out;
  for (int d = 0; d <= 3; ++d)
    for (int t : tags(d)) {
      const TopoDS_Shape& s = m.find(d, t);
      OccEntity e;
      e.dim = d;
      e.tag = t;
      e.box = boundingBox(d, t);
      if (d == 0) {
        gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(s));
        e.x = Vec3(p.X(), p.Y(), p.Z());
        if (m.meshSize.IsBound(s)) e.meshSize = m.meshSize.Find(s);
      } else {
        for (const DimTag& b : boundary({{d, t}}, false, true, false)) e.boundary.push_back(b.tag);
      }
      out.push_back(std::move(e));
    }
  return out;
}

}  // namespace geovm::geo::occ

// The module's entry point (engine.h): the executable finds it with dlsym.
extern "C" __attribute__((visibility("default"))) geovm::geo::occ::Engine* geovm_occ_new_engine() {
  return new geovm::geo::occ::EngineImpl();
}
