// The level-set natives: `Levelset Plane/Sphere/Ellipsoid/Cylinder/MathEval/PostView (t) = ...;`
// define level sets in the session (mesh/levelset/levelset.h), `Levelset Intersection/Union/Cut/
// Reverse (t) = {tags};` combine them, and `Levelset CutMesh {t};` / `Levelset
// CutMeshTri {t};` cut the session's mesh along the zero level set. As in Gmsh, the cut
// mesh then stands alone: its entities are discrete, and the script goes on with a new,
// empty built-in model (a later `Physical Surface(1000) = {7};` names a cut entity).
#include <fmt/format.h>

#include "stdlib/model_binding.h"
#include "stdlib/option_settings.h"
#include "stdlib/post_binding.h"

namespace geovm::stdlib {

using vm::Value;
using Args = std::span<Value>;

namespace {

using Kind = mesh::LevelSet::Kind;

// `Levelset <phrase> (t) = {numbers...};` for a primitive given by numbers.
template <void (mesh::LevelSets::*add)(int, const std::vector<double>&)>
Value primitive(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  const std::string what(c.phrase);
  const int tag = entityTag(c, what.c_str());
  (s.levelsets.*add)(tag, c.rhs.nums(what.c_str()));
  return {};
}

Value MathEval(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  const int tag = entityTag(c, "Levelset MathEval");
  if (c.rhs.size() != 1 || !c.rhs.item(0).isStr())
    throw ScriptError("Levelset MathEval expects an expression string");
  s.levelsets.addMathEval(tag, c.rhs.item(0).str());
  return {};
}

// `Levelset PostView (t) = {i};`: list-based view i's values (Gmsh's non-fatal error when
// there is no view i: the level set is 1 everywhere; an empty list defines nothing, as
// Gmsh; mesh-based views are an error).
Value PostView(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  const int tag = entityTag(c, "Levelset PostView");
  std::vector<double> v = c.rhs.nums("Levelset PostView");
  if (v.empty()) return {};
  const int index = int(v[0]);
  std::shared_ptr<const mesh::ViewSampler> sampler;
  if (index < 0 || index >= s.views.size()) {
    s.log.error(fmt::format("Unknown View[{}] in PostView levelset", index));
  } else {
    std::string error;
    sampler = viewSamplers(s)(index, -1, error);
    if (!sampler)
      throw ScriptError(
          fmt::format("Levelset PostView ({}): {} (not implemented yet)", tag, error));
  }
  s.levelsets.addPostView(tag, std::move(sampler));
  return {};
}

template <Kind kind>
Value combination(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  const std::string what(c.phrase);
  const int tag = entityTag(c, what.c_str());
  s.levelsets.addCombination(tag, kind, c.rhs.ints(what.c_str()));
  return {};
}

// `Levelset CutMesh {t};` and `Levelset CutMeshTri {t};`.
Value CutMesh(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  const std::string what(c.phrase);
  std::vector<int> t = c.args.ints(what.c_str());
  if (t.size() != 1) throw ScriptError(fmt::format("{} expects one level set tag", what));
  if (!s.levelsets.has(t[0])) throw ScriptError(fmt::format("Unknown levelset ({})", t[0]));
  mesh::cutMesh(s.mesh, s.levelsets, t[0], s.log);
  s.model.clear();
  s.meshedDim = std::max(s.meshedDim, 0);
  publishMeshCounts(s);  // Mesh.NbNodes ... of the cut mesh, as Gmsh's
  return {};
}

// clang-format off
const vm::NativeReg kLevelsetNatives[] = {
    {"mesh.Levelset Plane", 1, -1, primitive<&mesh::LevelSets::addPlane>},
    {"mesh.Levelset Sphere", 1, -1, primitive<&mesh::LevelSets::addSphere>},
    {"mesh.Levelset Ellipsoid", 1, -1, primitive<&mesh::LevelSets::addEllipsoid>},
    {"mesh.Levelset Cylinder", 1, -1, primitive<&mesh::LevelSets::addCylinder>},
    {"mesh.Levelset MathEval", 1, -1, MathEval},
    {"mesh.Levelset PostView", 1, -1, PostView},
    {"mesh.Levelset Intersection", 1, -1, combination<Kind::Intersection>},
    {"mesh.Levelset Union", 1, -1, combination<Kind::Union>},
    {"mesh.Levelset Cut", 1, -1, combination<Kind::Cut>},
    {"mesh.Levelset Reverse", 1, -1, combination<Kind::Reverse>},
    {"mesh.Levelset CutMesh", 1, -1, CutMesh},
    {"mesh.Levelset CutMeshTri", 1, -1, CutMesh},
};
// clang-format on

}  // namespace

std::span<const vm::NativeReg> levelsetNatives() { return kLevelsetNatives; }

}  // namespace geovm::stdlib
