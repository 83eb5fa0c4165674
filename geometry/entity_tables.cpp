// The tables of what scripts attach to entities (see entity_tables.h).
#include "geometry/entity_tables.h"

#include <fmt/format.h>

#include <algorithm>

#include "common/source_loc.h"

namespace geovm::geo {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw ScriptError(msg); }

const char* dimWord(int dim) {
  static const char* words[] = {"point", "curve", "surface", "volume"};
  return words[std::clamp(dim, 0, 3)];
}

// Whether kernel k has entity (dim, tag): the sign of a curve, surface or volume tag is
// its orientation; a point tag is taken as it is.
bool has(const Kernel& k, int dim, int tag) {
  return k.hasEntity(dim, dim == 0 ? tag : std::abs(tag));
}

// An "Unknown <word> <tag>" error unless kernel k has the entity.
void check(const Kernel& k, int dim, int tag) {
  if (!has(k, dim, tag))
    fail(fmt::format("Unknown {} {}", dimWord(dim), dim ? std::abs(tag) : tag));
}

template <class T>
const T& recordOr(const std::map<int, T>& m, int tag) {
  static const T kNone{};  // the defaults: a constant, never written
  auto it = m.find(std::abs(tag));
  return it == m.end() ? kNone : it->second;
}

}  // namespace

// ---------------------------------------------------------------------------------
// Mesh attributes

const CurveAttributes& MeshAttributes::curve(int tag) const { return recordOr(curves_, tag); }
const SurfaceAttributes& MeshAttributes::surface(int tag) const { return recordOr(surfaces_, tag); }
const VolumeAttributes& MeshAttributes::volume(int tag) const { return recordOr(volumes_, tag); }

const std::vector<DimTag>& MeshAttributes::embeddedIn(int dim, int tag) const {
  static const std::vector<DimTag> kNone;
  auto it = embedded_.find({dim, std::abs(tag)});
  return it == embedded_.end() ? kNone : it->second;
}

std::vector<int> MeshAttributes::setTransfiniteCurve(const Kernel& k, const std::vector<int>& cs,
                                                     int numPoints, int distribution, double coef) {
  std::vector<int> missing;
  for (int c : cs) {
    if (!has(k, 1, c)) {
      missing.push_back(c);
      continue;
    }
    editCurve(c).transfinite = TransfiniteCurve{numPoints, (c < 0 ? -1 : 1) * distribution, coef};
  }
  return missing;
}

void MeshAttributes::setTransfiniteSurface(const Kernel& k, int tag, const std::string& arrangement,
                                           const std::vector<int>& corners) {
  for (int p : corners) check(k, 0, p);
  check(k, 2, tag);
  editSurface(tag).transfinite = TransfiniteSurface{arrangement, corners};
}

void MeshAttributes::setTransfiniteVolume(const Kernel& k, int tag,
                                          const std::vector<int>& corners) {
  for (int p : corners) check(k, 0, p);
  check(k, 3, tag);
  editVolume(tag).transfinite = corners;
}

void MeshAttributes::setRecombine(const Kernel& k, int dim, int tag, bool on, double angle) {
  if (dim == 2) {
    check(k, 2, tag);
    SurfaceAttributes& s = editSurface(tag);
    s.recombine = on;
    s.recombineAngle = angle;
  } else if (dim == 3) {
    check(k, 3, tag);
    editVolume(tag).recombine = on;
  } else {
    fail("Recombine applies to surfaces and volumes");
  }
}

void MeshAttributes::setMeshAlgorithm(const Kernel& k, int tag, int algo) {
  check(k, 2, tag);
  editSurface(tag).meshAlgorithm = algo;
}

void MeshAttributes::setMeshSizeFromBoundary(const Kernel& k, int tag, int v) {
  check(k, 2, tag);
  editSurface(tag).meshSizeFromBoundary = v;
}

void MeshAttributes::setSmoothing(const Kernel& k, int tag, int n) {
  check(k, 2, tag);
  editSurface(tag).smoothing = n;
}

void MeshAttributes::setReverseMesh(const Kernel& k, int dim, int tag, bool on) {
  if (dim != 1 && dim != 2) fail("ReverseMesh applies to curves and surfaces");
  check(k, dim, tag);
  if (dim == 1)
    editCurve(tag).reverseMesh = on;
  else
    editSurface(tag).reverseMesh = on;
}

void MeshAttributes::addPeriodic(const Kernel& k, int dim, const std::vector<int>& slaves,
                                 const std::vector<int>& masters,
                                 const std::vector<double>& affine) {
  if (slaves.size() != masters.size())
    fail(fmt::format("Periodic: {} slave and {} master entities", slaves.size(), masters.size()));
  if (!affine.empty() && affine.size() != 16) fail("Periodic: the affine map needs 16 numbers");
  for (std::size_t i = 0; i < slaves.size(); i++) {
    if (!has(k, dim, slaves[i])) fail(fmt::format("Unknown entity {} in Periodic", slaves[i]));
    if (!has(k, dim, masters[i])) fail(fmt::format("Unknown entity {} in Periodic", masters[i]));
    periodic_.push_back(PeriodicLink{dim, std::abs(slaves[i]), masters[i], affine});
  }
}

void MeshAttributes::embed(const Kernel& k, int dim, const std::vector<int>& tags, int hostDim,
                           int host) {
  if (!has(k, hostDim, host))
    fail(fmt::format("Unknown {} {}", hostDim == 2 ? "surface" : "volume", host));
  if (dim >= hostDim) fail("An embedded entity must have a lower dimension than its host");
  auto& list = embedded_[{hostDim, host}];
  for (int t : tags) {
    if (!has(k, dim, t))
      fail(fmt::format("Unknown {} {} embedded in {} {}", dimWord(dim), t,
                       hostDim == 2 ? "surface" : "volume", host));
    if (std::find(list.begin(), list.end(), DimTag{dim, t}) == list.end()) list.push_back({dim, t});
  }
}

void MeshAttributes::removeEmbedded(const std::vector<DimTag>& hosts) {
  if (hosts.empty()) embedded_.clear();
  for (const DimTag& h : hosts) embedded_.erase({h.dim, std::abs(h.tag)});
}

void MeshAttributes::erase(int dim, int tag) {
  tag = std::abs(tag);
  if (dim == 1) curves_.erase(tag);
  if (dim == 2) surfaces_.erase(tag);
  if (dim == 3) volumes_.erase(tag);
}

void MeshAttributes::move(int dim, int from, int to) {
  from = std::abs(from), to = std::abs(to);
  auto moveIn = [&](auto& m) {
    auto node = m.extract(from);
    m.erase(to);
    if (node) node.key() = to, m.insert(std::move(node));
  };
  if (dim == 1) moveIn(curves_);
  if (dim == 2) moveIn(surfaces_);
  if (dim == 3) moveIn(volumes_);
}

// ---------------------------------------------------------------------------------
// Physical groups

int PhysicalGroups::tagForName(int dim, const std::string& name) {
  const int t = ++maxTag_;
  for (const auto& [key, g] : groups_)
    if (key.first == dim && g.name == name) return g.tag;
  return t;
}

void PhysicalGroups::set(int dim, int tag, const std::vector<int>& ents, PhysicalOp op,
                         const std::string& name) {
  auto key = std::make_pair(dim, tag);
  auto it = groups_.find(key);
  if (op == PhysicalOp::Set) {
    if (it != groups_.end()) fail(fmt::format("Physical {} {} already exists", dimWord(dim), tag));
    PhysicalGroup& g = groups_[key];
    g.dim = dim, g.tag = tag;
    if (name.size()) g.name = name;
    g.entities.insert(g.entities.end(), ents.begin(), ents.end());
  } else if (op == PhysicalOp::Add) {
    PhysicalGroup& g = groups_[key];
    g.dim = dim, g.tag = tag;
    if (name.size()) g.name = name;
    for (int e : ents)
      if (std::find(g.entities.begin(), g.entities.end(), e) == g.entities.end())
        g.entities.push_back(e);
  } else {
    if (it == groups_.end()) fail(fmt::format("Unknown physical {} {}", dimWord(dim), tag));
    auto& v = it->second.entities;
    for (int e : ents) v.erase(std::remove(v.begin(), v.end(), e), v.end());
    if (v.empty()) groups_.erase(it);  // as Gmsh: an emptied group disappears
  }
  maxTag_ = std::max(maxTag_, tag);
}

void PhysicalGroups::replaceEntity(int dim, int tag, const std::vector<int>& by) {
  for (auto& [k, g] : groups_) {
    if (k.first != dim) continue;
    std::vector<int> out;
    for (int e : g.entities) {
      if (e == tag)
        out.insert(out.end(), by.begin(), by.end());
      else
        out.push_back(e);
    }
    g.entities = out;
  }
}

// ---------------------------------------------------------------------------------
// Visibility

void Visibility::set(const std::vector<DimTag>& ents, bool visible) {
  for (const DimTag& e : ents) {
    if (visible)
      hidden_.erase({e.dim, std::abs(e.tag)});
    else
      hidden_.insert({e.dim, std::abs(e.tag)});
  }
}

void Visibility::setAll(const Kernel& k, bool visible) {
  hidden_.clear();
  if (!visible)
    for (int d = 0; d <= 3; d++)
      for (int t : k.entityTags(d)) hidden_.insert({d, t});
}

}  // namespace geovm::geo
