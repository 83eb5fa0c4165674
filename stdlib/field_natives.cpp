// Mesh size fields as scripts define them (manual §2.3.1): `Field[t] = Type;`,
// `Field[t].Option = value;`, `Background Field = t;`, `BoundaryLayer Field = t;`,
// and newf. The definitions are recorded in the session, with
// Gmsh's field type names checked; evaluating them while meshing is not implemented
// yet, so meshing with a background field stops with a clear error (geo_common.cpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "stdlib/geo_common.h"

namespace geovm::stdlib {

using vm::Value;
using Args = std::span<Value>;

namespace {

// Gmsh's field types (Gmsh 4.8).
constexpr std::string_view kFieldTypes[] = {
    "AttractorAnisoCurve", "AutomaticMeshSizeField", "Ball", "BoundaryLayer", "Box", "Curvature",
    "Cylinder", "Distance", "Attractor", "ExternalProcess", "Frustum", "Gradient", "IntersectAniso",
    "Laplacian", "LonLat", "MathEval", "MathEvalAniso", "Max", "MaxEigenHessian", "Mean", "Min",
    "MinAniso", "Octree", "Param", "PostView", "Restrict", "Structured", "Threshold"};

int fieldTag(const CommandArgs& c) {
  if (c.tags.size() != 1) throw ScriptError("A field is written Field[tag]");
  return int(std::lround(vm::toNumber(c.tags.item(0), "Field")));
}

Value FieldCmd(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  int tag = fieldTag(c);
  std::string type(c.word);
  if (type.empty() && c.rhs.size() == 1 && c.rhs.item(0).isStr()) type = c.rhs.item(0).str();
  if (std::find(std::begin(kFieldTypes), std::end(kFieldTypes), type) == std::end(kFieldTypes))
    throw ScriptError(fmt::format("Unknown field type '{}'", type));
  s.fields[tag] = Session::Field{type, {}};
  return {};
}

// mesh.FieldOption(tag, name, op, value)
Value FieldOption(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  int tag = int(std::lround(vm::toNumber(a[0], "Field")));
  const std::string& name = vm::toString(a[1], "Field");
  int op = int(vm::toNumber(a[2], "Field"));
  auto f = s.fields.find(tag);
  if (f == s.fields.end()) throw ScriptError(fmt::format("Unknown field {}", tag));
  Value& slot = f->second.options[name];
  if (op == 0) {
    slot = a[3];
  } else {
    if (!slot.isNum() || !a[3].isNum())
      throw ScriptError(fmt::format("Field {}: '{}' needs a number for this operator", tag, name));
    double x = slot.num(), y = a[3].num();
    slot = op == 1 ? x + y : op == 2 ? x - y : op == 3 ? x * y : x / y;
  }
  return {};
}

Value fieldAssignment(vm::VM& vm, Args a, bool background) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  std::vector<int> tags = c.rhs.ints(background ? "Background Field" : "BoundaryLayer Field");
  for (int t : tags)
    if (!s.fields.count(t)) throw ScriptError(fmt::format("Unknown field {}", t));
  if (background) {
    if (tags.size() != 1) throw ScriptError("Background Field needs one field tag");
    s.backgroundField = tags[0];
  } else {
    s.boundaryLayerFields.insert(s.boundaryLayerFields.end(), tags.begin(), tags.end());
  }
  return {};
}

Value BackgroundField(vm::VM& vm, Args a) { return fieldAssignment(vm, a, true); }
Value BoundaryLayerField(vm::VM& vm, Args a) { return fieldAssignment(vm, a, false); }

Value newf(vm::VM& vm, Args) {
  Session& s = Session::of(vm);
  return double(s.fields.empty() ? 1 : s.fields.rbegin()->first + 1);
}

const vm::NativeReg kFieldNatives[] = {
    {"mesh.Field", 1, -1, FieldCmd},
    {"mesh.FieldOption", 4, 4, FieldOption},
    {"mesh.Background Field", 1, -1, BackgroundField},
    {"mesh.BoundaryLayer Field", 1, -1, BoundaryLayerField},
    {"newf", 0, 0, newf},
};

}  // namespace

std::span<const vm::NativeReg> fieldNatives() { return kFieldNatives; }

}  // namespace geovm::stdlib
