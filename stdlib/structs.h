// Structures (Struct NS::S [ member value, ... ]): named groups of members (numbers,
// strings, lists) in namespaces, each with a tag numbered per namespace, as Gmsh and
// GetDP share them. The session owns them; the natives of struct_natives.cpp reach them.
#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "vm/value.h"

namespace geovm::stdlib {

struct Structure {
  std::string name;
  double tag = 0;
  std::vector<std::pair<std::string, vm::Value>> members;  // in definition order
  const vm::Value* find(const std::string& member) const;
};

struct StructNamespace {
  std::vector<Structure> structs;  // in definition order (NameStruct(#i) counts from 1)
  double lastTag = 0;
  Structure* find(const std::string& name);
};

class Structures {
 public:
  // "NS::S" -> ("NS", "S"); "S" -> ("", "S").
  static std::pair<std::string, std::string> split(const std::string& qualified);
  StructNamespace& ns(const std::string& name) { return spaces_[name]; }
  const StructNamespace* findNamespace(const std::string& name) const;
  Structure* find(const std::string& qualified);

 private:
  std::map<std::string, StructNamespace> spaces_;
};

}  // namespace geovm::stdlib
