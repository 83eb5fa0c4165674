// The cut of a mesh along the zero level set of a level-set function (see levelset.h),
// with Gmsh's numbering: entities are visited by dimension and tag, their elements in
// order; each element is copied (same tag) into its side's entity, or split. Element
// sides use the primitives' values at the nodes, linear in each element: a triangle
// is sub-triangulated along each primitive's zero line in turn, and each piece takes
// the side of the combined level set at its centroid.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "common/source_loc.h"
#include "mesh/element_types.h"
#include "mesh/levelset/levelset.h"

namespace geovm::mesh {
namespace {

constexpr int kQuad = 3;         // MSH_QUA_4
constexpr int kLineBorder = 67;  // MSH_LIN_B: a level-set curve element
constexpr int kLineChild = 70;   // MSH_LIN_C: a piece of a split curve element

// A vertex of an element's sub-triangulation: an element node, a point on an element
// edge (the edge's two nodes) or a point inside; with every primitive's value.
struct SubVertex {
  std::array<double, 3> x;
  std::vector<double> vals;
  Tag node = 0;        // the mesh node (0: not numbered yet)
  Tag ea = 0, eb = 0;  // on the element edge (ea, eb) (ea = node, eb = 0: a node itself)
  int key = -1;        // interior points: index in the element's table
};

struct SubTri {
  std::array<int, 3> v;
  bool out = false;
};

class Cutter {
 public:
  Cutter(const Mesh& in, const LevelSets& sets, int tag, Log& log)
      : in_(in), sets_(sets), tag_(tag), log_(log), nodes_(in), prims_(sets.primitives(tag)) {}
  Mesh run();

 private:
  // --- Gmsh's tag bookkeeping -------------------------------------------------------
  int elementaryTag(bool out, int dim, int elementary);
  void physicalTags(bool out, int dim, const std::vector<int>& phys);
  void assignPhysicals(bool out, int dim, int reg, const std::vector<int>& phys);
  int borderTag(int lsTag, bool taken, int& maxTag, std::map<int, int>& tags);
  void assignLsPhysical(int reg, int physTag, int lsTag);
  // --- elements -----------------------------------------------------------------
  const std::vector<double>& nodeValues(Tag n);
  bool isOut(const std::vector<double>& primVals) const;
  void copyElement(bool out, const MeshEntity& e, int type, const Tag* nodes, Tag tag);
  void cutPoint(const MeshEntity& e, const ElementBlock& b, size_t k);
  void cutLine(const MeshEntity& e, const ElementBlock& b, size_t k);
  void cutSurfaceElement(const MeshEntity& e, const ElementBlock& b, size_t k);
  void addBorderLines(const MeshEntity& e, const std::vector<SubVertex>& sv,
                      const std::vector<SubTri>& tris);
  Tag edgeNode(Tag a, Tag b, size_t prim, std::array<double, 3>* x, std::vector<double>* vals);
  Tag newNode(const std::array<double, 3>& x);
  void splitDisconnectedBorders(const std::set<int>& before);
  void classifyNodes();

  const Mesh& in_;
  const LevelSets& sets_;
  int tag_;
  Log& log_;
  NodeIndex nodes_;
  std::vector<int> prims_;  // primitive tags in post-order
  Mesh out_;

  std::map<Tag, std::vector<double>> values_;  // primitive values at the input nodes
  std::map<std::tuple<Tag, Tag, size_t>, Tag> edgeNodes_;
  std::map<Tag, std::array<double, 3>> newXyz_;
  Tag nextNode_ = 0, numEle_ = 0;
  std::map<int, int> newElem_[4];  // elementary -> outside tag
  int maxElem_[4] = {0, 0, 0, 0};
  std::map<int, int> newPhys_[4];  // phys (inside) or -phys (outside) -> physical tag
  int maxPhys_[4] = {0, 0, 0, 0};
  std::map<int, std::map<int, std::string>> physicals_[4];  // reg -> phys -> name
  std::map<int, int> borderElem_, borderPhys_;              // lsTag -> curve / physical
  std::map<int, std::vector<Tag>> polygonNodes_;            // surface -> nodes of its polygons
  int lastBorderLs_ = 0;
  size_t borderLines_ = 0;  // level-set line elements made so far
};

// --- tags -----------------------------------------------------------------------------

// The tag of the entity that receives an element of `elementary` on one side: the same
// inside, a new one (after the largest of the dimension) outside.
int Cutter::elementaryTag(bool out, int dim, int elementary) {
  if (!out) return elementary;
  auto it = newElem_[dim].find(elementary);
  if (it != newElem_[dim].end()) return it->second;
  return newElem_[dim][elementary] = ++maxElem_[dim];
}

void Cutter::physicalTags(bool out, int dim, const std::vector<int>& phys) {
  for (int p : phys) {
    p = std::abs(p);
    if (out) {
      if (!newPhys_[dim].count(-p)) newPhys_[dim][-p] = ++maxPhys_[dim];
    } else if (!newPhys_[dim].count(p)) {
      newPhys_[dim][p] = p;
    }
  }
}

// The groups of the entity `reg`: the inside keeps the group's tag, the outside gets a
// new one; a named group that has both sides becomes "name_in" and "name_out".
void Cutter::assignPhysicals(bool out, int dim, int reg, const std::vector<int>& phys) {
  for (int p : phys) {
    p = std::abs(p);
    const int own = out ? -p : p, other = -own;
    auto it = newPhys_[dim].find(own);
    if (it == newPhys_[dim].end()) continue;
    const int phys2 = it->second;
    auto& regs = physicals_[dim];
    if (regs.count(reg) && regs[reg].count(phys2)) continue;
    auto n = in_.physicalNames().find({dim, p});
    std::string name = n == in_.physicalNames().end() ? "" : n->second;
    if (!name.empty() && newPhys_[dim].count(other)) {
      const std::string otherSuffix = out ? "_in" : "_out";
      for (auto& [r, groups] : regs)
        for (auto& [t, nm] : groups)
          if (nm == name) nm = name + otherSuffix;
      name += out ? "_out" : "_in";
    }
    regs[reg][phys2] = name;
  }
}

// The tag for the level-set curve of primitive `lsTag`: the primitive's tag when free,
// else a new one.
int Cutter::borderTag(int lsTag, bool taken, int& maxTag, std::map<int, int>& tags) {
  auto it = tags.find(lsTag);
  if (it != tags.end()) return it->second;
  if (taken || lsTag < 0) return tags[lsTag] = ++maxTag;
  maxTag = std::max(maxTag, lsTag);
  return tags[lsTag] = lsTag;
}

void Cutter::assignLsPhysical(int reg, int physTag, int lsTag) {
  auto& groups = physicals_[1][reg];
  if (groups.count(physTag)) return;
  groups[physTag] = fmt::format("levelset_L{}", lsTag);
  if (physTag != lsTag) log_.infof("Levelset {} -> physical {}", lsTag, physTag);
}

// --- values and nodes -----------------------------------------------------------------

const std::vector<double>& Cutter::nodeValues(Tag n) {
  auto it = values_.find(n);
  if (it != values_.end()) return it->second;
  if (!nodes_.has(n))
    throw ScriptError(fmt::format("Levelset cut: element node {} does not exist", n));
  const double* x = nodes_.xyz(n);
  std::vector<double> v(prims_.size());
  for (size_t k = 0; k < prims_.size(); ++k) v[k] = sets_.value(prims_[k], x[0], x[1], x[2]);
  return values_[n] = std::move(v);
}

bool Cutter::isOut(const std::vector<double>& primVals) const {
  return sets_.combine(tag_, primVals.data()) > 0;
}

Tag Cutter::newNode(const std::array<double, 3>& x) {
  Tag t = ++nextNode_;
  newXyz_[t] = x;
  return t;
}

// The node where primitive `prim` crosses the edge (a, b), shared by every element of
// the edge (computed from the edge's lower node tag, so that all compute the same).
Tag Cutter::edgeNode(Tag a, Tag b, size_t prim, std::array<double, 3>* x,
                     std::vector<double>* vals) {
  if (a > b) std::swap(a, b);
  const std::vector<double>& va = nodeValues(a);
  const std::vector<double>& vb = nodeValues(b);
  const double t = va[prim] / (va[prim] - vb[prim]);
  const double *pa = nodes_.xyz(a), *pb = nodes_.xyz(b);
  std::array<double, 3> p{};
  for (int i = 0; i < 3; ++i) p[i] = pa[i] + t * (pb[i] - pa[i]);
  if (vals) {
    vals->resize(prims_.size());
    for (size_t k = 0; k < prims_.size(); ++k) (*vals)[k] = va[k] + t * (vb[k] - va[k]);
    (*vals)[prim] = 0;
  }
  if (x) *x = p;
  auto key = std::make_tuple(a, b, prim);
  auto it = edgeNodes_.find(key);
  if (it != edgeNodes_.end()) return it->second;
  return edgeNodes_[key] = newNode(p);
}

void Cutter::copyElement(bool out, const MeshEntity& e, int type, const Tag* nodes, Tag tag) {
  const int reg = elementaryTag(out, e.dim, e.tag);
  physicalTags(out, e.dim, e.physicals);
  ElementBlock& b = out_.entity(e.dim, reg).block(type);
  b.tags.push_back(tag);
  const int n = elementType(type).numNodes;
  b.nodes.insert(b.nodes.end(), nodes, nodes + n);
  assignPhysicals(out, e.dim, reg, e.physicals);
}

// --- points and curves ----------------------------------------------------------------

void Cutter::cutPoint(const MeshEntity& e, const ElementBlock& b, size_t k) {
  const Tag n = b.nodes[k];
  copyElement(isOut(nodeValues(n)), e, b.type, &n, b.tags[k]);
}

// A curve element: split where the combined level set changes side (each primitive's
// crossing is a candidate), into child lines numbered after every element.
void Cutter::cutLine(const MeshEntity& e, const ElementBlock& b, size_t k) {
  const Tag* nd = &b.nodes[k * 2];
  const std::vector<double> v0 = nodeValues(nd[0]), v1 = nodeValues(nd[1]);
  std::vector<std::pair<double, size_t>> cuts;  // (parameter, primitive)
  for (size_t p = 0; p < prims_.size(); ++p)
    if ((v0[p] < 0 && v1[p] > 0) || (v0[p] > 0 && v1[p] < 0))
      cuts.push_back({v0[p] / (v0[p] - v1[p]), p});
  std::sort(cuts.begin(), cuts.end());
  auto sideAt = [&](double t) {
    std::vector<double> v(prims_.size());
    for (size_t p = 0; p < v.size(); ++p) v[p] = v0[p] + t * (v1[p] - v0[p]);
    return isOut(v);
  };
  // Pieces between consecutive crossings, merged while on the same side.
  std::vector<std::pair<size_t, bool>> ends;  // (index of the crossing ending the piece, side)
  double t0 = 0;
  for (size_t i = 0; i <= cuts.size(); ++i) {
    const double t1 = i < cuts.size() ? cuts[i].first : 1.0;
    const bool side = sideAt(0.5 * (t0 + t1));
    if (!ends.empty() && ends.back().second == side)
      ends.back().first = i;
    else
      ends.push_back({i, side});
    t0 = t1;
  }
  if (ends.size() == 1) {
    copyElement(ends[0].second, e, b.type, nd, b.tags[k]);
    return;
  }
  Tag from = nd[0];
  for (const auto& [end, side] : ends) {
    const Tag to =
        end < cuts.size() ? edgeNode(nd[0], nd[1], cuts[end].second, nullptr, nullptr) : nd[1];
    const Tag pair[2] = {from, to};
    copyElement(side, e, kLineChild, pair, ++numEle_);
    from = to;
  }
}

// --- surfaces -------------------------------------------------------------------------

// A triangle or quadrangle: sub-triangulated along each primitive's zero line; when
// pieces lie on both sides, an outside and an inside polygon (not kept) and the
// level-set line elements between them.
void Cutter::cutSurfaceElement(const MeshEntity& e, const ElementBlock& b, size_t k) {
  const int nn = b.type == kQuad ? 4 : 3;
  const Tag* nd = &b.nodes[k * nn];
  std::vector<SubVertex> sv;
  for (int i = 0; i < nn; ++i) {
    SubVertex v;
    const double* x = nodes_.xyz(nd[i]);
    v.x = {x[0], x[1], x[2]};
    v.vals = nodeValues(nd[i]);
    v.node = nd[i];
    v.ea = nd[i];
    sv.push_back(std::move(v));
  }
  std::vector<SubTri> tris{{{0, 1, 2}}};
  if (nn == 4) tris.push_back({{0, 2, 3}});
  // The element edge two sub-vertices share, if any.
  auto onEdge = [&](const SubVertex& a, const SubVertex& c, Tag& ea, Tag& eb) {
    auto edgesOf = [&](const SubVertex& s) {
      std::vector<std::pair<Tag, Tag>> r;
      for (int i = 0; i < nn; ++i) {
        Tag p = nd[i], q = nd[(i + 1) % nn];
        bool on = s.eb ? ((s.ea == p && s.eb == q) || (s.ea == q && s.eb == p))
                       : (s.ea == p || s.ea == q);
        if (s.key < 0 && on) r.push_back({p, q});
      }
      return r;
    };
    for (auto ab : edgesOf(a))
      for (auto cd : edgesOf(c))
        if (ab == cd) {
          ea = ab.first, eb = ab.second;
          return true;
        }
    return false;
  };
  std::map<std::tuple<int, int, size_t>, int> local;  // sub-edge crossings of this element
  auto crossing = [&](int a, int c, size_t p) {
    auto key = std::make_tuple(std::min(a, c), std::max(a, c), p);
    auto it = local.find(key);
    if (it != local.end()) return it->second;
    SubVertex v;
    Tag ea, eb;
    if (onEdge(sv[a], sv[c], ea, eb)) {
      v.node = edgeNode(ea, eb, p, &v.x, &v.vals);
      v.ea = ea, v.eb = eb;
    } else {
      const double t = sv[a].vals[p] / (sv[a].vals[p] - sv[c].vals[p]);
      v.vals.resize(prims_.size());
      for (size_t q = 0; q < prims_.size(); ++q)
        v.vals[q] = sv[a].vals[q] + t * (sv[c].vals[q] - sv[a].vals[q]);
      v.vals[p] = 0;
      for (int i = 0; i < 3; ++i) v.x[i] = sv[a].x[i] + t * (sv[c].x[i] - sv[a].x[i]);
      v.key = int(sv.size());
    }
    sv.push_back(std::move(v));
    return local[key] = int(sv.size() - 1);
  };
  for (size_t p = 0; p < prims_.size(); ++p) {
    std::vector<SubTri> next;
    for (const SubTri& t : tris) {
      int s[3];
      for (int i = 0; i < 3; ++i) {
        double x = sv[t.v[i]].vals[p];
        s[i] = x > 0 ? 1 : x < 0 ? -1 : 0;
      }
      // The vertex alone on its side (the others on the other side or on the line).
      int lone = -1;
      for (int i = 0; i < 3 && lone < 0; ++i) {
        int j = (i + 1) % 3, l = (i + 2) % 3;
        if (s[i] != 0 && s[j] == -s[i] && (s[l] == -s[i] || s[l] == 0)) lone = i;
        if (s[i] != 0 && s[l] == -s[i] && s[j] == 0) lone = i;
      }
      if (lone < 0) {
        next.push_back(t);
        continue;
      }
      const int a = t.v[lone], bb = t.v[(lone + 1) % 3], c = t.v[(lone + 2) % 3];
      const int sb = s[(lone + 1) % 3], sc = s[(lone + 2) % 3];
      if (sb == 0) {  // the line goes through b: two triangles
        int x = crossing(a, c, p);
        next.push_back({{a, bb, x}});
        next.push_back({{bb, c, x}});
      } else if (sc == 0) {
        int x = crossing(a, bb, p);
        next.push_back({{a, x, c}});
        next.push_back({{x, bb, c}});
      } else {
        int x = crossing(a, bb, p), y = crossing(a, c, p);
        next.push_back({{a, x, y}});
        next.push_back({{x, bb, y}});
        next.push_back({{bb, c, y}});
      }
    }
    tris = std::move(next);
  }
  bool anyOut = false, anyIn = false;
  for (SubTri& t : tris) {
    std::vector<double> c(prims_.size(), 0.0);
    for (int i : t.v)
      for (size_t q = 0; q < c.size(); ++q) c[q] += sv[i].vals[q] / 3;
    t.out = isOut(c);
    (t.out ? anyOut : anyIn) = true;
  }
  if (!(anyOut && anyIn)) {
    copyElement(anyOut, e, b.type, nd, b.tags[k]);
    return;
  }
  // Number the new nodes (in the order of the pieces), then the two polygons.
  for (const SubTri& t : tris)
    for (int i : t.v)
      if (!sv[i].node) sv[i].node = newNode(sv[i].x);
  for (bool out : {true, false}) {
    ++numEle_;
    const int reg = elementaryTag(out, 2, e.tag);
    physicalTags(out, 2, e.physicals);
    out_.entity(2, reg);
    auto& pn = polygonNodes_[reg];
    for (const SubTri& t : tris)
      if (t.out == out)
        for (int i : t.v) pn.push_back(sv[i].node);
    assignPhysicals(out, 2, reg, e.physicals);
  }
  addBorderLines(e, sv, tris);
}

// The level-set line elements of a cut surface element: the sub-edges between an
// inside and an outside piece `tris` of the element (vertices `sv`).
void Cutter::addBorderLines(const MeshEntity& e, const std::vector<SubVertex>& sv,
                            const std::vector<SubTri>& tris) {
  // The level-set lines: the edges between an inside and an outside piece.
  std::map<std::pair<int, int>, int> edgeSide;  // sub-edge -> 1 inside, 2 outside, 3 both
  std::vector<std::pair<int, int>> order;
  for (const SubTri& t : tris)
    for (int i = 0; i < 3; ++i) {
      int a = t.v[i], c = t.v[(i + 1) % 3];
      auto key = std::make_pair(std::min(a, c), std::max(a, c));
      int& m = edgeSide[key];
      if (!m) order.push_back({a, c});
      m |= t.out ? 2 : 1;
    }
  // Each on the zero line of one primitive; as Gmsh, those of later primitives first.
  std::vector<std::tuple<size_t, int, int>> borders;  // (primitive, a, c)
  for (auto [a, c] : order) {
    if (edgeSide[{std::min(a, c), std::max(a, c)}] != 3) continue;
    size_t prim = 0;
    for (size_t q = 0; q < prims_.size(); ++q)
      if (sv[a].vals[q] == 0 && sv[c].vals[q] == 0) {
        prim = q;
        break;
      }
    borders.push_back({prim, a, c});
  }
  std::stable_sort(borders.begin(), borders.end(),
                   [](const auto& x, const auto& y) { return std::get<0>(x) > std::get<0>(y); });
  for (auto [prim, a, c] : borders) {
    const int lsTag = prims_[prim];
    const Tag tag = ++numEle_;
    const bool taken = out_.find(1, lsTag) != nullptr;
    bool physTaken = false;
    for (const auto& [r, groups] : physicals_[1])
      if (groups.count(lsTag)) physTaken = true;
    const int reg = borderTag(lsTag, taken, maxElem_[1], borderElem_);
    const int physTag =
        e.physicals.empty() ? 0 : borderTag(lsTag, physTaken, maxPhys_[1], borderPhys_);
    ElementBlock& lb = out_.entity(1, reg).block(kLineBorder);
    lb.tags.push_back(tag);
    lb.nodes.insert(lb.nodes.end(), {sv[c].node, sv[a].node});  // Gmsh's orientation
    if (physTag) assignLsPhysical(reg, physTag, lsTag);
    lastBorderLs_ = lsTag;
    ++borderLines_;
  }
}

// As Gmsh after the last surface: a level-set curve made of several disconnected
// chains keeps the last one; the others become new curves (and groups).
void Cutter::splitDisconnectedBorders(const std::set<int>& before) {
  std::vector<int> regs;
  for (const MeshEntity& e : out_.entities())
    if (e.dim == 1 && !before.count(e.tag)) regs.push_back(e.tag);
  for (int reg : regs) {
    const bool havePhys = physicals_[1].count(reg) && !physicals_[1][reg].empty();
    for (;;) {
      ElementBlock& b = out_.find(1, reg)->block(kLineBorder);
      std::vector<std::pair<Tag, std::array<Tag, 2>>> rest;
      for (size_t i = 0; i < b.size(); ++i)
        rest.push_back({b.tags[i], {b.nodes[2 * i], b.nodes[2 * i + 1]}});
      if (rest.empty()) break;
      std::vector<std::pair<Tag, std::array<Tag, 2>>> chain{rest.front()};
      rest.erase(rest.begin());
      Tag v1 = chain[0].second[0], v2 = chain[0].second[1];
      for (size_t i = 0; i < rest.size();) {
        Tag a = rest[i].second[0], c = rest[i].second[1];
        if (a == v1 || c == v1 || a == v2 || c == v2) {
          chain.push_back(rest[i]);
          rest.erase(rest.begin() + long(i));
          if (v1 == a)
            v1 = c;
          else if (v1 == c)
            v1 = a;
          else if (v2 == a)
            v2 = c;
          else
            v2 = a;
          i = 0;
        } else {
          ++i;
        }
      }
      auto fill = [](ElementBlock& blk, const std::vector<std::pair<Tag, std::array<Tag, 2>>>& ls) {
        blk.tags.clear();
        blk.nodes.clear();
        for (const auto& [t, n] : ls) {
          blk.tags.push_back(t);
          blk.nodes.insert(blk.nodes.end(), n.begin(), n.end());
        }
      };
      if (rest.empty()) {
        fill(b, chain);
        break;
      }
      fill(b, rest);
      const int newReg = ++maxElem_[1];
      if (havePhys) assignLsPhysical(newReg, ++maxPhys_[1], lastBorderLs_);
      fill(out_.entity(1, newReg).block(kLineBorder), chain);
    }
  }
}

// Each node goes to the entity of lowest dimension (then lowest tag) whose elements
// use it, as Gmsh classifies the nodes of a mesh built from elements.
void Cutter::classifyNodes() {
  std::map<Tag, std::pair<int, int>> owner;
  auto claim = [&](Tag n, int dim, int tag) {
    auto it = owner.find(n);
    if (it == owner.end() || it->second.first > dim) owner[n] = {dim, tag};
  };
  for (const MeshEntity& e : out_.entities()) {
    for (const ElementBlock& b : e.blocks)
      for (Tag n : b.nodes) claim(n, e.dim, e.tag);
    if (e.dim == 2)
      if (auto it = polygonNodes_.find(e.tag); it != polygonNodes_.end())
        for (Tag n : it->second) claim(n, e.dim, e.tag);
  }
  for (const auto& [n, key] : owner) {
    MeshEntity* e = out_.find(key.first, key.second);
    const double* x = nodes_.has(n) ? nodes_.xyz(n) : newXyz_.at(n).data();
    e->addNode(n, x[0], x[1], x[2]);
  }
  // Bounding boxes from the elements' nodes (polygons included).
  for (MeshEntity& e : out_.entities()) {
    auto addNode = [&](Tag n) { e.box.add(nodes_.has(n) ? nodes_.xyz(n) : newXyz_.at(n).data()); };
    for (const ElementBlock& b : e.blocks)
      for (Tag n : b.nodes) addNode(n);
    if (e.dim == 2)
      if (auto it = polygonNodes_.find(e.tag); it != polygonNodes_.end())
        for (Tag n : it->second) addNode(n);
  }
}

Mesh Cutter::run() {
  for (const MeshEntity& e : in_.entities()) {
    maxElem_[e.dim] = std::max(maxElem_[e.dim], e.tag);
    for (int p : e.physicals) maxPhys_[e.dim] = std::max(maxPhys_[e.dim], std::abs(p));
  }
  for (const auto& [key, name] : in_.physicalNames())
    maxPhys_[key.first] = std::max(maxPhys_[key.first], key.second);
  nextNode_ = in_.maxNodeTag();
  numEle_ = std::max(in_.maxElementTag(), Tag(in_.numElements()));
  const MeshEntity* lastSurface = nullptr;
  for (const MeshEntity& e : in_.entities()) {
    if (e.dim == 3 && e.numElements())
      throw ScriptError(
          fmt::format("Levelset cut of volume meshes (volume {}) is not implemented yet", e.tag));
    if (e.dim == 2) lastSurface = &e;
  }
  for (const MeshEntity& e : in_.entities()) {
    std::set<int> linesBefore;
    for (const MeshEntity& o : out_.entities())
      if (o.dim == 1) linesBefore.insert(o.tag);
    const size_t bordersBefore = borderLines_;
    for (Family fam : kGmshFamilyOrder)
      for (const ElementBlock& b : e.blocks) {
        const ElementType& t = elementType(b.type);
        if (t.family != fam || !b.size()) continue;
        if (t.order > 1)
          throw ScriptError(
              fmt::format("Levelset cut of {} elements is not implemented yet", t.name));
        for (size_t k = 0; k < b.size(); ++k) {
          if (t.family == Family::Point)
            cutPoint(e, b, k);
          else if (t.family == Family::Line)
            cutLine(e, b, k);
          else if (t.family == Family::Triangle || t.family == Family::Quadrangle)
            cutSurfaceElement(e, b, k);
        }
      }
    if (&e == lastSurface && borderLines_ > bordersBefore) splitDisconnectedBorders(linesBefore);
  }
  classifyNodes();
  for (MeshEntity& e : out_.entities()) {
    e.discrete = true;
    // As Gmsh writes them: lines before child lines before level-set lines.
    std::stable_sort(e.blocks.begin(), e.blocks.end(),
                     [](const ElementBlock& a, const ElementBlock& b) { return a.type < b.type; });
  }
  for (int d = 0; d < 4; ++d)
    for (const auto& [reg, groups] : physicals_[d])
      for (const auto& [phys, name] : groups) out_.addPhysical(d, phys, {reg}, name);
  return std::move(out_);
}

}  // namespace

void cutMesh(Mesh& mesh, const LevelSets& sets, int tag, Log& log) {
  sets.get(tag);  // an unknown level set fails before anything
  log.info("Cutting mesh...");
  Cutter cutter(mesh, sets, tag, log);
  Mesh cut = cutter.run();
  mesh = std::move(cut);
  log.info("Mesh cutting completed");
}

}  // namespace geovm::mesh
