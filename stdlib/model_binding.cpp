// Shared helpers of the geometry and mesh natives (see model_binding.h).
#include "stdlib/model_binding.h"

#include <fmt/format.h>

#include <cmath>

namespace geovm::stdlib {

Session& builtinKernel(vm::VM& vm, const char* command) {
  Session& s = Session::of(vm);
  applySurfaceEvaluation(s);
  if (s.occFactory)
    throw ScriptError(
        fmt::format("'{}' with SetFactory(\"OpenCASCADE\"): the OpenCASCADE kernel is not "
                    "implemented yet (only the built-in kernel is)",
                    command));
  return s;
}

void publishModelBox(Session& s) {
  geo::BoundingBox box;
  for (int t : s.model.tags(0)) box.add(s.model.point(t).x);
  for (const mesh::MeshEntity& e : s.mesh.entities())
    for (size_t i = 0; i + 2 < e.xyz.size(); i += 3)
      box.add(geo::Vec3(e.xyz[i], e.xyz[i + 1], e.xyz[i + 2]));
  if (!s.occ.empty())
    for (int d = 0; d <= 3; ++d)
      for (int t : s.occ.tags(d)) box.add(s.occ.boundingBox(d, t));
  if (box.empty()) box.add(geo::Vec3(0, 0, 0));  // Gmsh's General.MinX.. of an empty model
  const char* names[6] = {"General.MinX", "General.MinY", "General.MinZ",
                          "General.MaxX", "General.MaxY", "General.MaxZ"};
  for (int k = 0; k < 3; ++k) {
    s.options.setNumber(names[k], box.min[k]);
    s.options.setNumber(names[k + 3], box.max[k]);
  }
}

void synchronizeOcc(Session& s) {
  s.occ.synchronize();
  publishModelBox(s);
}

const geo::Kernel& attributeKernel(Session& s) {
  if (s.occ.empty()) return s.model;
  s.occ.synchronize();  // once per command (the box is published by the {:} queries)
  return s.kernels;
}

int entityTag(const CommandArgs& c, const char* what) {
  if (c.tags.size() != 1) throw ScriptError(fmt::format("{} needs one tag in parentheses", what));
  const vm::Value& v = c.tags.item(0);
  if (v.isNumList() && v.numList().size() == 1) return toInt(v.numList()[0], what);
  return toInt(vm::toNumber(v, what), what);
}

std::vector<int> allTags(Session& s, int dim) {
  std::vector<int> t = s.model.tags(dim);
  if (s.occ.empty()) return t;
  synchronizeOcc(s);
  std::vector<int> o = s.occ.tags(dim), out;
  std::set_union(t.begin(), t.end(), o.begin(), o.end(), std::back_inserter(out));
  return out;
}

void syncModelEntities(Session& s) {
  s.model.synchronize();
  if (s.occ.empty()) {
    mesh::syncEntities(s.model, s.model.tables(), s.mesh);
    return;
  }
  synchronizeOcc(s);
  mesh::syncEntities(s.kernels, s.model.tables(), s.mesh);
  setOccBoundaryLists(s);
}

namespace {

// The entities of one selection item (kind an entity word or "Physical <word>").
void selectItem(Session& s, const Item& it, std::vector<geo::DimTag>& out, const char* what) {
  int dim = dimOfWord(it.kind);
  if (dim < 0) return;  // Layers, Recombine, ... : read by the command itself
  bool physical = it.kind.starts_with("Physical ");
  if (!physical) {
    if (it.list.all) {
      for (int t : allTags(s, dim)) out.push_back({dim, t});
      return;
    }
    for (int t : it.list.ints(what)) out.push_back({dim, t});
    return;
  }
  std::vector<int> groups;
  if (it.list.all) {
    for (const auto& [key, g] : s.tables.physicals.all())
      if (key.first == dim) groups.push_back(key.second);
  } else {
    groups = it.list.ints(what);
  }
  for (int g : groups) {
    auto f = s.tables.physicals.all().find({dim, g});
    if (f == s.tables.physicals.all().end()) continue;
    for (int t : f->second.entities) out.push_back({dim, std::abs(t)});
  }
}

}  // namespace

std::vector<geo::DimTag> selection(Session& s, const ItemBlock& block, const char* what) {
  std::vector<geo::DimTag> out;
  for (const Item& it : block) {
    if (it.duplicata) {
      std::vector<geo::DimTag> src = selection(s, it.nested, what);
      std::vector<geo::DimTag> copies =
          s.occFactory ? s.occ.copy(src) : s.model.copy(src, geoSettings(s));
      out.insert(out.end(), copies.begin(), copies.end());
    } else if (it.result) {
      std::vector<double> v = it.result->toNumVector();
      for (size_t i = 0; i + 1 < v.size(); i += 2) out.push_back({int(v[i]), int(v[i + 1])});
    } else {
      selectItem(s, it, out, what);
    }
  }
  return out;
}

vm::Value result(const CommandArgs& c, const std::vector<geo::DimTag>& ents) {
  if (c.mode == 0) return {};
  std::vector<double> v;
  v.reserve(ents.size() * (c.mode == 2 ? 2 : 1));
  for (const geo::DimTag& e : ents) {
    if (c.mode == 2) v.push_back(e.dim);
    v.push_back(e.tag);
  }
  return vm::Value::makeNumList(std::move(v));
}

}  // namespace geovm::stdlib
