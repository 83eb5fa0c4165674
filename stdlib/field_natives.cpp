// Mesh size fields as scripts define them (manual §2.3.1): `Field[t] = Type;`,
// `Field[t].Option = value;` (checked against the type's options, mesh/fields/field.h),
// `Delete Field[t];`, `Background Field = t;`, `BoundaryLayer Field = t;` and newf. The
// definitions live in the session; the meshing pipeline (mesh/mesh_model.cpp)
// compiles them for the meshers.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mesh/fields/field.h"
#include "stdlib/model_binding.h"

namespace geovm::stdlib {

using vm::Value;
using Args = std::span<Value>;

namespace {

int fieldTag(const CommandArgs& c) {
  if (c.tags.size() != 1) throw ScriptError("A field is written Field[tag]");
  return toInt(vm::toNumber(c.tags.item(0), "Field"), "Field");
}

Value FieldCmd(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  int tag = fieldTag(c);
  std::string type(c.word);
  if (type.empty() && c.rhs.size() == 1 && c.rhs.item(0).isStr()) type = c.rhs.item(0).str();
  const mesh::FieldTypeSpec* spec = mesh::findFieldType(type);
  if (!spec)
    throw ScriptError(
        fmt::format("Unknown field type '{}' (the field types: {})", type, mesh::fieldTypeNames()));
  if (s.fields.count(tag))
    throw ScriptError(
        fmt::format("Field {} is already defined (Delete Field[{}]; first)", tag, tag));
  s.fields[tag] = mesh::FieldDefinition{spec, {}};
  return {};
}

// A script value as a field option value.
mesh::FieldValue optionValue(const Value& v, int tag, const std::string& name) {
  if (v.isNum()) return v.num();
  if (v.isStr()) return v.str();
  if (v.isNumList()) return v.numList();
  throw ScriptError(fmt::format(
      "Field {}: option '{}' needs a number, a list of numbers or a string", tag, name));
}

// mesh.FieldOption(tag, name, op, value): op as the compiler's assignOp (0 '=', then
// '+=', '-=', '*=', '/=').
Value FieldOption(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  int tag = toInt(vm::toNumber(a[0], "Field"), "Field");
  const std::string& name = vm::toString(a[1], "Field");
  int op = int(vm::toNumber(a[2], "Field"));
  auto f = s.fields.find(tag);
  if (f == s.fields.end()) throw ScriptError(fmt::format("Unknown field {}", tag));
  mesh::FieldDefinition& def = f->second;
  mesh::FieldValue v = optionValue(a[3], tag, name);
  if (op != 0) {
    const mesh::FieldValue cur = def.get(name, tag);
    const double* x = std::get_if<double>(&cur);
    const double* y = std::get_if<double>(&v);
    if (!x || !y)
      throw ScriptError(fmt::format("Field {}: '{}' needs a number for this operator", tag, name));
    v = op == 1 ? *x + *y : op == 2 ? *x - *y : op == 3 ? *x * *y : *x / *y;
  }
  def.set(name, v, tag);
  return {};
}

// Delete Field[t];
Value DeleteField(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  int tag = fieldTag(c);
  if (!s.fields.erase(tag))
    throw ScriptError(fmt::format("Cannot delete field {}: it does not exist", tag));
  if (s.backgroundField == tag) s.backgroundField = 0;
  std::erase(s.boundaryLayerFields, tag);
  return {};
}

Value fieldAssignment(vm::VM& vm, Args a, bool background) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  // As Gmsh, the fields need not exist yet: meshing warns about an unknown one.
  std::vector<int> tags = c.rhs.ints(background ? "Background Field" : "BoundaryLayer Field");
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

// clang-format off
const vm::NativeReg kFieldNatives[] = {
    {"mesh.Field", 1, -1, FieldCmd},
    {"mesh.FieldOption", 4, 4, FieldOption},
    {"mesh.Delete Field", 1, -1, DeleteField},
    {"mesh.Background Field", 1, -1, BackgroundField},
    {"mesh.BoundaryLayer Field", 1, -1, BoundaryLayerField},
    {"newf", 0, 0, newf},
};
// clang-format on

}  // namespace

std::span<const vm::NativeReg> fieldNatives() { return kFieldNatives; }

}  // namespace geovm::stdlib
