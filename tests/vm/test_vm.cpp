// Unit tests of the VM on hand-assembled chunks: arithmetic, loops, Gmsh's assignment
// semantics for lists, errors with locations, natives and the disassembler.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vm/chunk.h"
#include "vm/integer.h"
#include "vm/vm.h"

namespace geovm::vm {
namespace {

struct Asm {
  std::shared_ptr<Chunk> c = std::make_shared<Chunk>();
  int line = 1;
  Asm() { c->name = "<main>", c->file = "t.geo"; }
  Asm& op(Op o, std::initializer_list<uint32_t> w = {}) {
    c->emit(o, line++, 1);
    for (auto x : w) c->operand(x);
    return *this;
  }
  Asm& num(double d) { return op(Op::CONST, {c->addConstant(d)}); }
};

class VMTest : public ::testing::Test {
 protected:
  Log log;
  VM vm{log};
  double num(const char* name) { return vm.lookup(name)->num(); }
};

TEST_F(VMTest, ArithmeticAndAssign) {
  uint32_t x = vm.slot("x");
  Asm a;
  a.num(2).num(3).op(Op::MUL).num(1).op(Op::ADD).op(Op::ASSIGN, {x, 0, 0});
  a.num(4).op(Op::ASSIGN, {x, 1, 0}).op(Op::RETURN);
  vm.run(a.c);
  EXPECT_EQ(num("x"), 11);
}

TEST_F(VMTest, ForLoopSums) {
  uint32_t s = vm.slot("s"), i = vm.slot("i");
  Asm a;
  a.c->numRegisters = 3;
  a.num(0).op(Op::ASSIGN, {s, 0, 0});
  a.num(1).num(100).num(1);
  uint32_t init = a.c->emit(Op::FOR_INIT, 9, 1);
  a.c->operand(0), a.c->operand(i), a.c->operand(0);
  uint32_t body = uint32_t(a.c->code.size());
  a.op(Op::GET, {i}).op(Op::ASSIGN, {s, 1, 0});
  uint32_t next = a.c->emit(Op::FOR_NEXT, 9, 1);
  a.c->operand(0), a.c->operand(i), a.c->operand(uint32_t(int32_t(body) - int32_t(next + 4)));
  a.c->code[init + 3] = uint32_t(a.c->code.size()) - (init + 4);
  a.op(Op::RETURN);
  vm.run(a.c);
  EXPECT_EQ(num("s"), 5050);
  EXPECT_EQ(num("i"), 100);
}

TEST_F(VMTest, ListAppendRemoveAndItems) {
  uint32_t l = vm.slot("l");
  Asm a;
  a.op(Op::CONST, {a.c->addConstant(Value::makeNumList({3, 1, 2, 3}))}).op(Op::ASSIGN, {l, 0, 1});
  a.num(3).op(Op::ASSIGN, {l, 2, 1});            // l[] -= {3}: the first 3 only
  a.num(9).op(Op::ASSIGN, {l, 1, 1});            // l[] += 9
  a.num(5).num(7).op(Op::ASSIGN_INDEX, {l, 0});  // l[5] = 7 grows the list
  a.op(Op::RETURN);
  vm.run(a.c);
  EXPECT_EQ(vm.lookup("l")->numList(), (std::vector<double>{1, 2, 3, 9, 0, 7}));
}

TEST_F(VMTest, ListSharedIsCopiedOnWrite) {
  uint32_t l = vm.slot("l"), m = vm.slot("m");
  Asm a;
  a.op(Op::CONST, {a.c->addConstant(Value::makeNumList({1, 2}))}).op(Op::ASSIGN, {l, 0, 1});
  a.op(Op::GET_LIST, {l}).op(Op::ASSIGN, {m, 0, 1});
  a.num(3).op(Op::ASSIGN, {l, 1, 1}).op(Op::RETURN);
  vm.run(a.c);
  EXPECT_EQ(vm.lookup("l")->numList().size(), 3u);
  EXPECT_EQ(vm.lookup("m")->numList().size(), 2u);
}

TEST_F(VMTest, UnknownVariableHasLocation) {
  uint32_t z = vm.slot("z");
  Asm a;
  a.num(1).op(Op::GET, {z}).op(Op::ADD).op(Op::RETURN);
  try {
    vm.run(a.c);
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "Unknown variable 'z'");
    EXPECT_EQ(e.loc().file, "t.geo");
    EXPECT_EQ(e.loc().line, 2);
  }
}

TEST_F(VMTest, RangesAndSteps) {
  uint32_t r = vm.slot("r");
  Asm a;
  a.num(3).num(1).op(Op::RANGE).op(Op::ASSIGN, {r, 0, 1}).op(Op::RETURN);
  vm.run(a.c);
  EXPECT_EQ(vm.lookup("r")->numList(), (std::vector<double>{3, 2, 1}));
  Asm b;
  b.num(0).num(1).num(0.25).op(Op::RANGE_STEP).op(Op::ASSIGN, {r, 0, 1}).op(Op::RETURN);
  vm.run(b.c);
  EXPECT_EQ(vm.lookup("r")->numList().size(), 5u);
  Asm c;
  c.num(1).num(3).num(-1).op(Op::RANGE_STEP).op(Op::RETURN);
  EXPECT_THROW(vm.run(c.c), ScriptError);
}

Value twice(VM&, std::span<Value> a) { return toNumber(a[0], "twice") * 2; }
const NativeReg kTest[] = {{"twice", 1, 1, twice}};

TEST_F(VMTest, NativesByIndexAndArity) {
  vm.registerNatives(kTest);
  int i = vm.findNative("twice");
  ASSERT_GE(i, 0);
  uint32_t x = vm.slot("x");
  Asm a;
  a.num(21).op(Op::CALL_NATIVE, {uint32_t(i), 1}).op(Op::ASSIGN, {x, 0, 0}).op(Op::RETURN);
  vm.run(a.c);
  EXPECT_EQ(num("x"), 42);
  Asm b;
  b.op(Op::CALL_NATIVE, {uint32_t(i), 0}).op(Op::RETURN);
  try {
    vm.run(b.c);
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "'twice' takes 1 argument, not 0");
  }
}

TEST_F(VMTest, DynamicNamesAndTilde) {
  Asm a;
  a.num(5).op(Op::CONST, {a.c->addStringConstant("v")}).num(2).op(Op::TILDE);
  a.op(Op::ASSIGN, {kDynamicSlot, 0, 0}).op(Op::RETURN);
  vm.run(a.c);
  ASSERT_NE(vm.lookup("v_2"), nullptr);
  EXPECT_EQ(num("v_2"), 5);
}

TEST_F(VMTest, DisassemblyNamesOpcodes) {
  uint32_t x = vm.slot("x");
  Asm a;
  a.num(1).op(Op::ASSIGN, {x, 0, 0}).op(Op::RETURN);
  std::string d = disassemble(*a.c, {"x = 1;"}, &vm.names());
  EXPECT_NE(d.find("CONST"), std::string::npos);
  EXPECT_NE(d.find("ASSIGN"), std::string::npos);
  EXPECT_NE(d.find("(x) ="), std::string::npos);
  EXPECT_NE(d.find("x = 1;"), std::string::npos);
}

// '%' and integer parts are defined for every double (issue 22: SIGFPE and undefined
// conversions before). Gmsh 4.8.4 gives -1 for -7 % 3 and dies of SIGFPE on 1e19 % -1.
TEST(Integers, RemainderIsDefinedForEveryDouble) {
  EXPECT_EQ(remainderOf(7, 3), 1);
  EXPECT_EQ(remainderOf(-7, 3), -1);
  EXPECT_EQ(remainderOf(7.9, 2.5), 1);
  EXPECT_EQ(remainderOf(-9223372036854775808.0, -1), 0);
  EXPECT_EQ(remainderOf(9e18, -1), 0);
  EXPECT_THROW(remainderOf(1e19, -1), ScriptError);
  EXPECT_THROW(remainderOf(5, 0.5), ScriptError);  // the integer part of 0.5 is 0
  EXPECT_THROW(remainderOf(std::nan(""), 2), ScriptError);
  EXPECT_THROW(remainderOf(2, HUGE_VAL), ScriptError);
  EXPECT_EQ(integerPart(-9223372036854775808.0).value(), std::numeric_limits<long long>::min());
  EXPECT_FALSE(integerPart(9223372036854775808.0));
  EXPECT_FALSE(integerPart(-HUGE_VAL));
  EXPECT_EQ(integerPart(-2.5).value(), -2);
}

// No dispatch jump skips a destructor: a long computed macro name and long strings on
// the stack, 10,000 times over, leave nothing behind (LeakSanitizer checks it in the
// sanitizer build; here the value stack is back to its base and the VM reusable).
TEST_F(VMTest, CallsWithLongNamesLeaveNothingBehind) {
  auto body = std::make_shared<Chunk>();
  body->name = "m", body->file = "t.geo";
  body->emit(Op::RETURN, 1, 1);
  vm.defineMacro("a_macro_name_longer_than_sso", body);
  uint32_t n = vm.slot("n");
  Asm a;
  a.num(1).num(10000).num(1).op(Op::FOR_INIT, {0, n, 0});
  uint32_t loop = uint32_t(a.c->code.size());
  a.op(Op::CONST, {a.c->addStringConstant("a_macro_name_longer_than_sso")});
  a.op(Op::CALL_MACRO, {kDynamicSlot});
  a.op(Op::FOR_NEXT, {0, n, uint32_t(int32_t(loop) - int32_t(a.c->code.size() + 4))});
  a.c->code[loop - 1] = uint32_t(int32_t(a.c->code.size()) - int32_t(loop));
  a.op(Op::RETURN);
  a.c->numRegisters = 3;
  vm.run(a.c);
  EXPECT_EQ(num("n"), 10000);
}

}  // namespace
}  // namespace geovm::vm
