// Entity queries used as values (manual §2.1.3): Point{t} (coordinates), Point{:} ...
// Volume{:} (every tag), Physical X{tags} (the groups' entities), Physical X{:} (the
// group tags), X In BoundingBox{..}, BoundingBox X{..}, Mass X{t}, CenterOfMass X{t}.
// The compiler calls geo.query(phrase, all, name, list) (vm/internal_natives.def).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "stdlib/model_binding.h"

namespace geovm::stdlib {

using vm::Value;
using Args = std::span<Value>;

namespace {

std::vector<int> tagsOf(const Value& v) {
  std::vector<int> out;
  for (double d : v.toNumVector()) out.push_back(toInt(d, "Tag"));
  return out;
}

Value numbers(std::vector<double> v) { return Value::makeNumList(std::move(v)); }

// The physical groups of dimension dim that merged mesh files brought (group tag -> its
// discrete entities, ascending), which Gmsh lists beside the script's own groups.
std::map<int, std::vector<int>> meshFilePhysicals(const Session& s, int dim) {
  std::map<int, std::vector<int>> out;
  for (const mesh::MeshEntity& e : s.mesh.entities())
    if (e.dim == dim && e.discrete)
      for (int p : e.physicals) out[std::abs(p)].push_back(e.tag);
  return out;
}

// Physical X{:}: the groups' tags, without sign (a group given a negative tag is the
// same group: its entities are reversed); Physical X{t}: as Gmsh's model groups, the
// entities of the groups t and -t that exist in the model, sorted by tag, an entity
// listed once per group it is in (Gmsh sorts its groups' entities but does not remove
// those of the two signs).
Value physicalQuery(Session& s, int dim, bool all, const Value& name, const Value& list) {
  std::vector<double> out;
  const auto& groups = s.tables.physicals.all();
  if (all) {
    std::set<int> tags;
    for (const auto& [key, g] : groups)
      if (key.first == dim) tags.insert(std::abs(key.second));
    for (const auto& [tag, entities] : meshFilePhysicals(s, dim)) tags.insert(tag);
    return numbers(std::vector<double>(tags.begin(), tags.end()));
  }
  std::vector<int> wanted;
  if (name.isStr() && (name.str() == "*" || name.str() == "all"))
    return physicalQuery(s, dim, true, name, list);  // Gmsh's old spelling of {:}
  if (name.isStr()) {
    for (const auto& [key, g] : groups)
      if (key.first == dim && g.name == name.str()) wanted.push_back(std::abs(key.second));
  } else {
    wanted = tagsOf(list);
  }
  std::set<int> discrete;
  for (const mesh::MeshEntity& e : s.mesh.entities())
    if (e.dim == dim) discrete.insert(e.tag);
  auto exists = [&](int e) {
    return s.model.exists(dim, e) || s.occ.hasEntity(dim, e) || discrete.count(e);
  };
  const auto fromFiles = meshFilePhysicals(s, dim);
  for (int t : wanted) {
    if (t <= 0) continue;  // Gmsh's groups are known by positive tags only
    std::vector<int> members;
    for (int signedTag : {t, -t}) {
      auto f = groups.find({dim, signedTag});
      if (f == groups.end()) continue;
      std::set<int> once;
      for (int e : f->second.entities)
        if (exists(std::abs(e)) && once.insert(std::abs(e)).second) members.push_back(std::abs(e));
    }
    auto m = fromFiles.find(t);
    if (m != fromFiles.end()) members.insert(members.end(), m->second.begin(), m->second.end());
    std::stable_sort(members.begin(), members.end());
    out.insert(out.end(), members.begin(), members.end());
  }
  return numbers(out);
}

std::vector<geo::DimTag> dimTags(int dim, const std::vector<int>& tags) {
  std::vector<geo::DimTag> out;
  for (int t : tags) out.push_back({dim, t});
  return out;
}

// The name of physical group or entity {t} ("" when it has none), as Gmsh's
// `Str(Physical Surface{t})` and `Str(Surface{t})`.
Value entityName(Session& s, std::string_view phrase, const Value& list) {
  const std::vector<int> t = tagsOf(list);
  if (t.size() != 1) throw ScriptError(fmt::format("the name of {} needs one tag", phrase));
  const int dim = dimOfWord(phrase);
  if (phrase.starts_with("Physical ")) {
    const auto& groups = s.tables.physicals.all();
    auto g = groups.find({dim, t[0]});
    return Value::makeStr(g == groups.end() ? std::string() : g->second.name);
  }
  const auto& names = s.tables.physicals.entityNames();
  auto n = names.find({dim, t[0]});
  return Value::makeStr(n == names.end() ? std::string() : n->second);
}

// geo.query(phrase, all, name, list)
Value query(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  std::string phrase = vm::toString(a[0], "query");
  bool all = vm::toNumber(a[1], "query") != 0;
  const Value& name = a[2];
  const Value& list = a[3];
  std::string_view p = phrase;
  if (p.starts_with("Name of ")) return entityName(s, p.substr(8), list);
  if (p.starts_with("Physical ")) return physicalQuery(s, dimOfWord(p), all, name, list);
  int dim = dimOfWord(p);
  if (dim >= 0) {
    if (all || name.isStr()) {  // `Curve "..."`: Gmsh 4.8.4 gives every tag, whatever the string //
                                // as Gmsh, after synchronising its model
      s.model.synchronize();
      publishModelBox(s);
      std::set<int> tags;
      for (int t : s.model.tags(dim)) tags.insert(t);
      if (dim == 0)  // Gmsh's model still holds the deleted points its curves list
        for (const auto& [t, p] : s.model.stalePoints()) tags.insert(t);
      for (const mesh::MeshEntity& e : s.mesh.entities())  // merged meshes' entities
        if (e.dim == dim && e.discrete) tags.insert(e.tag);
      return numbers(std::vector<double>(tags.begin(), tags.end()));
    }
    if (dim != 0)
      throw ScriptError(
          fmt::format("'{}{{...}}' as a value needs {{:}} (the tags of every {})", phrase, phrase));
    std::vector<double> out;
    for (int t : tagsOf(list)) {
      const geo::Point& pt = s.model.point(t);
      out.insert(out.end(), {pt.x.x(), pt.x.y(), pt.x.z()});
    }
    return numbers(out);
  }
  if (p.ends_with(" In BoundingBox")) {
    std::vector<double> b = list.toNumVector();
    if (b.size() != 6)
      throw ScriptError(
          fmt::format("{} needs 6 numbers (xmin, ymin, zmin, xmax, ymax, zmax)", phrase));
    std::vector<double> out;
    for (int t : s.model.entitiesInBox(geo::Vec3(b[0], b[1], b[2]), geo::Vec3(b[3], b[4], b[5]),
                                       dimOfWord(p.substr(0, p.find(' ')))))
      out.push_back(t);
    return numbers(out);
  }
  size_t sp = p.find(' ');
  std::string_view op = p.substr(0, sp),
                   word = sp == std::string_view::npos ? "" : p.substr(sp + 1);
  int qdim = dimOfWord(word);
  if (qdim < 0) throw ScriptError(fmt::format("'{}' is not implemented yet", phrase));
  std::vector<int> tags = all ? s.model.tags(qdim) : tagsOf(list);
  if (op == "Parent") {
    // Gmsh's getParentTags: the entity each partitioned one is a part of; the others
    // (and unknown tags) add nothing.
    std::vector<double> out;
    for (int t : tags)
      if (const mesh::MeshEntity* e = s.mesh.find(qdim, t); e && e->parentDim >= 0)
        out.push_back(e->parentTag);
    return numbers(out);
  }
  if (op == "BoundingBox") {
    geo::BoundingBox box = s.model.boundingBox(dimTags(qdim, tags));
    if (box.empty()) return numbers({});
    return numbers({box.min.x(), box.min.y(), box.min.z(), box.max.x(), box.max.y(), box.max.z()});
  }
  if (tags.size() != 1) throw ScriptError(fmt::format("{} needs one entity", phrase));
  if (op == "Mass") return s.model.mass(qdim, tags[0]);
  if (op == "CenterOfMass") {
    geo::Vec3 c = s.model.centerOfMass(qdim, tags[0]);
    return numbers({c.x(), c.y(), c.z()});
  }
  throw ScriptError(fmt::format("'{}' is not implemented yet", phrase));
}

// clang-format off
const vm::NativeReg kGeoQueryNatives[] = {
    {"geo.query", 4, 4, query},
};
// clang-format on

}  // namespace

std::span<const vm::NativeReg> geoQueryNatives() { return kGeoQueryNatives; }

}  // namespace geovm::stdlib
