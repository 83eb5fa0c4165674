// VM values (see value.h): freeing heap objects and copy-on-write lists.
#include "vm/value.h"

namespace geovm::vm {

const char* typeName(Type t) {
  switch (t) {
    case Type::Nil: return "nothing";
    case Type::Num: return "a number";
    case Type::Str: return "a string";
    case Type::NumList: return "a list of numbers";
    case Type::StrList: return "a list of strings";
  }
  return "?";
}

void freeObj(Obj* o) {
  switch (o->type) {
    case Type::Str: delete static_cast<StrObj*>(o); break;
    case Type::NumList: delete static_cast<NumListObj*>(o); break;
    case Type::StrList: delete static_cast<StrListObj*>(o); break;
    default: break;
  }
}

std::vector<double>& Value::mutableNumList() {
  if (obj_->rc > 1) *this = makeNumList(numList());
  return static_cast<NumListObj*>(obj_)->v;
}

std::vector<std::string>& Value::mutableStrList() {
  if (obj_->rc > 1) *this = makeStrList(strList());
  return static_cast<StrListObj*>(obj_)->v;
}

std::vector<double> Value::toNumVector() const {
  if (type_ == Type::Num) return {num_};
  if (type_ == Type::NumList) return numList();
  return {};
}

std::vector<std::string> Value::toStrVector() const {
  if (type_ == Type::Str) return {str()};
  if (type_ == Type::StrList) return strList();
  return {};
}

}  // namespace geovm::vm
