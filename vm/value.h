// VM values, as Gmsh's language has them: numbers (doubles, there is no integer
// type), strings, lists of numbers and lists of strings. Strings and lists live in
// reference-counted heap objects (non-atomic counts: one VM runs on one thread);
// a list held by one variable only is changed in place (`l[] += {...}`).
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace geovm::vm {

enum class Type : uint8_t { Nil, Num, Str, NumList, StrList };

// Name of a type for error messages ("a number", "a string", ...).
const char* typeName(Type t);

struct Obj {
  uint32_t rc = 1;
  Type type;
  explicit Obj(Type t) : type(t) {}
};
struct StrObj : Obj {
  std::string s;
  explicit StrObj(std::string v) : Obj(Type::Str), s(std::move(v)) {}
};
struct NumListObj : Obj {
  std::vector<double> v;
  explicit NumListObj(std::vector<double> x) : Obj(Type::NumList), v(std::move(x)) {}
};
struct StrListObj : Obj {
  std::vector<std::string> v;
  explicit StrListObj(std::vector<std::string> x) : Obj(Type::StrList), v(std::move(x)) {}
};

void freeObj(Obj* o);

class Value {
 public:
  Value() = default;
  Value(double n) : type_(Type::Num), num_(n) {}  // NOLINT: numbers convert implicitly
  static Value makeStr(std::string s) { return Value(new StrObj(std::move(s))); }
  static Value makeNumList(std::vector<double> v) { return Value(new NumListObj(std::move(v))); }
  static Value makeStrList(std::vector<std::string> v) {
    return Value(new StrListObj(std::move(v)));
  }

  Value(const Value& o) : type_(o.type_), num_(o.num_), obj_(o.obj_) {
    if (obj_) ++obj_->rc;
  }
  Value(Value&& o) noexcept : type_(o.type_), num_(o.num_), obj_(o.obj_) {
    o.obj_ = nullptr;
    o.type_ = Type::Nil;
  }
  Value& operator=(const Value& o) {
    if (o.obj_) ++o.obj_->rc;
    release();
    type_ = o.type_, num_ = o.num_, obj_ = o.obj_;
    return *this;
  }
  Value& operator=(Value&& o) noexcept {
    if (this != &o) {
      release();
      type_ = o.type_, num_ = o.num_, obj_ = o.obj_;
      o.obj_ = nullptr;
      o.type_ = Type::Nil;
    }
    return *this;
  }
  ~Value() { release(); }

  // Makes this value the number n.
  void setNum(double n) {
    release();
    type_ = Type::Num;
    num_ = n;
  }
  // Fast paths of the interpreter: `initNum` on a value known to be Nil or a number,
  // `clearNum` on a value known to be a number (no heap object to release).
  void initNum(double n) {
    type_ = Type::Num;
    num_ = n;
  }
  void clearNum() { type_ = Type::Nil; }

  Type type() const { return type_; }
  bool isNil() const { return type_ == Type::Nil; }
  bool isNum() const { return type_ == Type::Num; }
  bool isStr() const { return type_ == Type::Str; }
  bool isNumList() const { return type_ == Type::NumList; }
  bool isStrList() const { return type_ == Type::StrList; }
  bool isNumeric() const { return type_ == Type::Num || type_ == Type::NumList; }
  bool isString() const { return type_ == Type::Str || type_ == Type::StrList; }

  double num() const { return num_; }
  const std::string& str() const { return static_cast<StrObj*>(obj_)->s; }
  const std::vector<double>& numList() const { return static_cast<NumListObj*>(obj_)->v; }
  const std::vector<std::string>& strList() const { return static_cast<StrListObj*>(obj_)->v; }
  // The list for in-place change: copies it first if it is shared (copy on write).
  std::vector<double>& mutableNumList();
  std::vector<std::string>& mutableStrList();

  // Numbers of a numeric value as a list (a number is a list of one).
  std::vector<double> toNumVector() const;
  std::vector<std::string> toStrVector() const;

 private:
  explicit Value(Obj* o) : type_(o->type), obj_(o) {}
  [[gnu::always_inline]] void release() {
    if (obj_) {
      if (--obj_->rc == 0) freeObj(obj_);
      obj_ = nullptr;
    }
  }
  Type type_ = Type::Nil;
  double num_ = 0;
  Obj* obj_ = nullptr;
};

}  // namespace geovm::vm
