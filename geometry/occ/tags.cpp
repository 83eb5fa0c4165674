// The OpenCASCADE kernel's tag bookkeeping (Gmsh's OCC_Internals rules): binding and
// unbinding shapes and their sub-shapes, the highest tags, multi-binding of results,
// the model synchronisation that tags unbound sub-shapes, and the entity listing.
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

const TopoDS_Shape& Kernel::Impl::get(int dim, int tag, const char* what) const {
  if (!isBound(dim, tag))
    throw ScriptError(fmt::format("{}: unknown OpenCASCADE {} {}", what, dimWord(dim), tag));
  return find(dim, tag);
}

void Kernel::Impl::checkFree(int dim, int tag) const {
  if (tag >= 0 && isBound(dim, tag))
    throw ScriptError(fmt::format("OpenCASCADE {} with tag {} already exists", dimWord(dim), tag));
}

void Kernel::Impl::recomputeMax(int dim) {
  int m = 0;
  for (TopTools_DataMapIteratorOfDataMapOfIntegerShape it(tagShape[slot(dim)]); it.More();
       it.Next())
    m = std::max(m, it.Key());
  maxTag[slot(dim)] = m;
}

void Kernel::Impl::bind(const TopoDS_Shape& s, int dim, int tag, bool recursive) {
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

void Kernel::Impl::unbind(const TopoDS_Shape& s, int dim, int tag, bool recursive) {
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

void Kernel::Impl::unbindAll(const TopoDS_Shape& s) {
  for (int d : {3, -2, 2, -1, 1, 0})
    for (TopExp_Explorer e(s, shapeType(d)); e.More(); e.Next())
      if (isBound(d, e.Current())) {
        int t = find(d, e.Current());
        shapeTag[slot(d)].UnBind(e.Current());
        tagShape[slot(d)].UnBind(t);
      }
}

void Kernel::Impl::multiBind(const TopoDS_Shape& s, int tag, std::vector<DimTag>& out,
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

int Kernel::Impl::bindNew(const TopoDS_Shape& s, int dim, int tag) {
  if (tag < 0) tag = nextTag(dim);
  bind(s, dim, tag, true);
  return tag;
}

// ---- Kernel: tags ------------------------------------------------------------------

Kernel::Kernel() : impl_(std::make_unique<Impl>()) {}
Kernel::~Kernel() = default;

int Kernel::maxTag(int dim) const { return dim < -2 || dim > 3 ? 0 : impl_->maxTag[slot(dim)]; }

void Kernel::setMaxTag(int dim, int tag) {
  if (dim >= -2 && dim <= 3) impl_->bumpMax(dim, tag);
}

bool Kernel::has(int dim, int tag) const {
  return dim >= -2 && dim <= 3 && impl_->isBound(dim, tag);
}

std::vector<int> Kernel::tags(int dim) const {
  std::vector<int> out;
  for (TopTools_DataMapIteratorOfDataMapOfIntegerShape it(impl_->tagShape[slot(dim)]); it.More();
       it.Next())
    out.push_back(it.Key());
  std::sort(out.begin(), out.end());
  return out;
}

bool Kernel::empty() const {
  for (const auto& m : impl_->tagShape)
    if (!m.IsEmpty()) return false;
  return true;
}

void Kernel::clear() { impl_ = std::make_unique<Impl>(); }

const std::vector<std::pair<DimTag, std::string>>& Kernel::names() const { return impl_->names; }

void Kernel::remove(const std::vector<DimTag>& ents, bool recursive) {
  for (const DimTag& e : ents) {
    const TopoDS_Shape& s = impl_->get(e.dim, std::abs(e.tag), "Delete");
    impl_->unbind(TopoDS_Shape(s), e.dim, std::abs(e.tag), recursive);
  }
}

std::vector<int> Kernel::setMeshSize(const std::vector<int>& points, double lc) {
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

void Kernel::synchronize() {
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
}

std::vector<OccEntity> Kernel::entities() const {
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
