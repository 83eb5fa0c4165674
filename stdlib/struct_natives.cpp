// The natives of structures (see structs.h): definition (with Append, Enum and Tag),
// member access, sizes, Exists and GetForced on members, DimNameSpace and NameStruct.
#include <fmt/format.h>

#include "stdlib/natives.h"
#include "stdlib/session.h"
#include "stdlib/structs.h"

namespace geovm::stdlib {

const vm::Value* Structure::find(const std::string& member) const {
  for (const auto& [n, v] : members)
    if (n == member) return &v;
  return nullptr;
}

Structure* StructNamespace::find(const std::string& name) {
  for (auto& s : structs)
    if (s.name == name) return &s;
  return nullptr;
}

std::pair<std::string, std::string> Structures::split(const std::string& q) {
  auto p = q.rfind("::");
  if (p == std::string::npos) return {"", q};
  return {q.substr(0, p), q.substr(p + 2)};
}

const StructNamespace* Structures::findNamespace(const std::string& name) const {
  auto it = spaces_.find(name);
  return it == spaces_.end() ? nullptr : &it->second;
}

Structure* Structures::find(const std::string& qualified) {
  auto [ns, name] = split(qualified);
  auto it = spaces_.find(ns);
  return it == spaces_.end() ? nullptr : it->second.find(name);
}

namespace {

using vm::Value;
using Args = std::span<Value>;

Structures& structs(vm::VM& vm) { return Session::of(vm).structures; }

// cmd.Struct(name, append, member, value, ...): a Nil value is a member given without
// value (Enum, or an enumerated name). Returns the tag.
Value Struct(vm::VM& vm, Args a) {
  std::string q = argStr(a, 0, "Struct");
  bool append = argNum(a, 1, "Struct") != 0;
  auto [nsName, name] = Structures::split(q);
  StructNamespace& ns = structs(vm).ns(nsName);
  Structure* s = ns.find(name);
  if (!s || !append) {
    if (!s) {
      ns.structs.push_back({name, 0, {}});
      s = &ns.structs.back();
    } else {
      s->members.clear();
    }
    s->tag = ns.lastTag + 1;
  }
  bool isEnum = false;
  double next = 0;
  for (const auto& [n, v] : s->members)
    if (v.isNum()) next = std::max(next, v.num() + 1);
  for (size_t i = 2; i + 1 < a.size(); i += 2) {
    std::string member = argStr(a, i, "Struct");
    const Value& v = a[i + 1];
    if (member == "Enum" && v.isNil()) {
      isEnum = true;
      continue;
    }
    if (member == "Tag" && !v.isNil()) {
      s->tag = vm::toNumber(v, "Struct Tag");
      continue;
    }
    Value value = v;
    if (v.isNil()) {
      if (!isEnum) throw ScriptError(fmt::format("Struct {}: member '{}' has no value", q, member));
      value = next;
    }
    if (isEnum && value.isNum()) next = value.num() + 1;
    bool replaced = false;
    for (auto& [n, old] : s->members)
      if (n == member) old = value, replaced = true;
    if (!replaced) s->members.emplace_back(member, value);
  }
  ns.lastTag = std::max(ns.lastTag, s->tag);
  return s->tag;
}

Structure& require(vm::VM& vm, const std::string& q) {
  Structure* s = structs(vm).find(q);
  if (!s) throw ScriptError(fmt::format("Unknown structure '{}'", q));
  return *s;
}

// The value of a member; "Tag" is the structure's tag.
Value member(vm::VM& vm, const std::string& q, const std::string& m) {
  Structure& s = require(vm, q);
  if (m == "Tag") return s.tag;
  const Value* v = s.find(m);
  if (!v) throw ScriptError(fmt::format("Unknown member '{}' of structure '{}'", m, q));
  return *v;
}

// struct.Get(name, member): the member's value.
Value Get(vm::VM& vm, Args a) { return member(vm, argStr(a, 0, "Struct"), argStr(a, 1, "Struct")); }

// struct.Item(name, member, i): item i of a list member.
Value Item(vm::VM& vm, Args a) {
  Value v = member(vm, argStr(a, 0, "Struct"), argStr(a, 1, "Struct"));
  int i = int(argNum(a, 2, "Struct"));
  if (v.isNumList() && i >= 0 && size_t(i) < v.numList().size()) return v.numList()[i];
  if (v.isStrList() && i >= 0 && size_t(i) < v.strList().size())
    return Value::makeStr(v.strList()[i]);
  if ((v.isNum() || v.isStr()) && i == 0) return v;
  throw ScriptError(fmt::format("Index {} out of range in member '{}'", i, argStr(a, 1, "Struct")));
}

Value Size(vm::VM& vm, Args a) {
  Value v = member(vm, argStr(a, 0, "Struct"), argStr(a, 1, "Struct"));
  if (v.isNumList()) return double(v.numList().size());
  if (v.isStrList()) return double(v.strList().size());
  return 1.;
}

bool exists(vm::VM& vm, Args a) {
  Structure* s = structs(vm).find(argStr(a, 0, "Exists"));
  std::string m = argStr(a, 1, "Exists");
  return s && (m == "Tag" || s->find(m));
}

Value Exists(vm::VM& vm, Args a) { return exists(vm, a) ? 1. : 0.; }

// struct.GetForced(name, member, hasIndex, index, default).
Value GetForced(vm::VM& vm, Args a) {
  if (!exists(vm, a)) return a[4];
  Value v = member(vm, argStr(a, 0, "GetForced"), argStr(a, 1, "GetForced"));
  if (argNum(a, 2, "GetForced") == 0) return v;
  int i = int(argNum(a, 3, "GetForced"));
  if (v.isNumList()) return i >= 0 && size_t(i) < v.numList().size() ? Value(v.numList()[i]) : a[4];
  return i == 0 ? v : a[4];
}

// DimNameSpace(ns): the number of structures in a namespace ("" for the global one).
Value DimNameSpace(vm::VM& vm, Args a) {
  const StructNamespace* ns =
      structs(vm).findNamespace(a.empty() ? "" : argStr(a, 0, "DimNameSpace"));
  return ns ? double(ns->structs.size()) : 0.;
}

// NameStruct(ns, i): the name of the i-th structure (from 1) of a namespace.
Value NameStruct(vm::VM& vm, Args a) {
  std::string nsName = argStr(a, 0, "NameStruct");
  int i = int(argNum(a, 1, "NameStruct"));
  const StructNamespace* ns = structs(vm).findNamespace(nsName);
  if (!ns || i < 1 || size_t(i) > ns->structs.size())
    throw ScriptError(fmt::format("NameStruct: no structure #{} in namespace '{}'", i, nsName));
  return Value::makeStr(ns->structs[i - 1].name);
}

// clang-format off
const vm::NativeReg kStructNatives[] = {
    {"cmd.Struct", 2, -1, Struct},        {"struct.Get", 2, 2, Get},
    {"struct.Item", 3, 3, Item},          {"struct.Size", 2, 2, Size},
    {"struct.Exists", 2, 2, Exists},      {"struct.GetForced", 5, 5, GetForced},
    {"struct.DimNameSpace", 0, 1, DimNameSpace}, {"struct.NameStruct", 2, 2, NameStruct},
};
// clang-format on

}  // namespace

std::span<const vm::NativeReg> structNatives() { return kStructNatives; }

// A structure's name read as a variable (`t = St1;`) is its tag.
bool structTag(vm::VM& vm, const std::string& name, Value& out) {
  Structure* s = structs(vm).find(name);
  if (!s) return false;
  out = s->tag;
  return true;
}

}  // namespace geovm::stdlib
