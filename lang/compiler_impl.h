// The compiler's internals, shared by compiler.cpp (statements) and compiler_expr.cpp
// (expressions). Not part of the public interface: use lang/compiler.h.
#pragma once
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "lang/ast.h"
#include "vm/chunk.h"
#include "vm/vm.h"

namespace geovm::lang {

class Compiler {
 public:
  Compiler(const Program& p, vm::VM& vm, vm::Chunk& chunk);

  void statements(const StmtList& body);
  uint32_t emit(vm::Op op, const Loc& loc);

 private:
  // Emission.
  void emitWith(vm::Op op, const Loc& loc, std::initializer_list<uint32_t> operands);
  uint32_t emitJump(vm::Op op, const Loc& loc);
  void patchJump(uint32_t at, uint32_t target);
  uint32_t here() const;
  [[noreturn]] void fail(const Loc& loc, const std::string& msg) const;
  void failAtRunTime(const Loc& loc, const std::string& msg);
  // expr(value), or the constant 1 when `value` is null (`Mesh.X++` stores Mesh.X + 1).
  void valueOrOne(const Expr* value, const Loc& loc);
  void notImplemented(const Loc& loc, std::string_view what);
  // A call of a native of vm/internal_natives.def with argc values on the stack.
  void callNative(vm::InternalNative id, uint32_t argc, const Loc& loc);
  void callNativeDiscard(vm::InternalNative id, uint32_t argc, const Loc& loc);  // result popped

  // Statements (compiler.cpp).
  void statement(const Stmt* s);
  void assignment(const Assign& a);
  void incDec(const IncDec& s);
  void stepVariable(const VarRef& v, AssignOp op, const Loc& loc);
  void ifStatement(const If& s);
  uint32_t jumpUnless(const Expr* cond, const Loc& loc);  // returns the jump to patch
  void forLoop(const For& f);
  void macroDef(const MacroDef& m);
  void defineConstant(const DefineConstant& d);
  uint32_t onelabOptions(const OnelabOptions& opts);
  void print(const Print& p);
  void generalCommand(const Command& c);
  // Module commands and entity queries (compiler_commands.cpp).
  void moduleCommand(const Command& c, int mode);
  void entityQuery(const EntityQuery& q);
  std::string commandPart(const ExprList& items, const Loc& loc, bool separate);
  void commandBlock(const Block& block, std::string& descriptor);
  bool isColorName(const Expr* e) const;
  void fieldOptionStore(const OptionRef& o, AssignOp op, const Expr* value, const Loc& loc);
  void pluginOptionStore(const OptionRef& o, AssignOp op, const Expr* value, const Loc& loc);
  uint32_t argc_ = 0;                       // values pushed for the module command being compiled
  void structDefinition(const Command& c);  // pushes the tag
  void viewDefinition(const ViewDef& v);    // lang/compile_views.cpp
  void viewItem(const ViewItem& it);        // lang/compile_views.cpp
  void colorTableStore(const OptionRef& o, AssignOp op, const Expr* value, const Loc& loc);

  // Expressions (compiler_expr.cpp).
  void expr(const Expr* e);
  std::optional<double> constant(const Expr* e) const;
  void binaryChain(const Expr* e);  // a Binary node
  void varRef(const VarRef& v);
  bool predefined(const VarRef& v);
  void call(const Call& c);
  bool specialCall(const Call& c);
  void forcedString(const Call& c, const VarRef* v);
  void listLiteral(const ListLit& l);
  void listOf(const ExprList& items, const Loc& loc);
  void range(const Range& r);
  void optionLoad(const OptionRef& o);
  void optionStore(const OptionRef& o, AssignOp op, const Expr* value, const Loc& loc);
  int optionId(const OptionRef& o, uint32_t& view);
  bool isStructRef(const OptionRef& o) const;
  void structName(const OptionRef& o);  // pushes "NS::S"
  std::string memberName(const OptionRef& o) const;
  void structLoad(const OptionRef& o);
  bool structCall(const Call& c);
  // Pushes the name of a variable (for dynamic names and DefineConstant).
  void nameString(const Name& n);
  bool isStatic(const Name& n) const { return n.tildes().empty(); }
  // Emits `op` on variable `n`: its slot, or kDynamicSlot after pushing its name.
  void variableOp(vm::Op op, const Name& n, const Loc& loc, std::initializer_list<uint32_t> more);
  static int assignOp(AssignOp op);

  const Program& prog_;
  vm::VM& vm_;
  vm::Chunk& chunk_;
  int regTop_ = 0;
  int ifDepth_ = 0;        // If statements around the one being compiled (TestLevel)
  uint32_t lineHint_ = 0;  // the line of the last instruction emitted (LineTable::locate)
};

}  // namespace geovm::lang
