// Unit tests of stdlib: Gmsh-style formatting, the option database and the start-up check
// of the natives the compiler emits (vm/internal_natives.def).
#include <gtest/gtest.h>

#include <stdexcept>

#include "stdlib/format.h"
#include "stdlib/natives.h"
#include "stdlib/options.h"
#include "stdlib/session.h"

namespace geovm::stdlib {
namespace {

using vm::Value;

std::string fmt1(const std::string& f, std::vector<Value> v) {
  return formatValues(f, v, "Printf");
}

TEST(Format, LikeGmsh) {
  EXPECT_EQ(fmt1("%g", {1. / 3}), "0.333333");
  EXPECT_EQ(fmt1("x", {Value::makeNumList({1, 2})}), "x [0]1 [1]2");
  EXPECT_EQ(fmt1("%g and %g", {Value::makeNumList({1, 2})}), "1 and 2");
  EXPECT_EQ(fmt1("%d", {2.7}), "2");
  EXPECT_EQ(fmt1("50%%", {}), "50%");
  EXPECT_EQ(fmt1("%s=%g", {Value::makeStr("a"), 1.}), "a=1");
  EXPECT_THROW(fmt1("%g", {1., 2.}), ScriptError);
  EXPECT_THROW(fmt1("%g %g", {1.}), ScriptError);
}

TEST(Options, DefaultsTypesAndViews) {
  Options o;
  EXPECT_EQ(o.number("Mesh.Algorithm"), 6);
  EXPECT_EQ(o.string("General.DefaultFileName"), "untitled.geo");
  EXPECT_EQ(o.color("General.Color.Background"), packColor(255, 255, 255));
  o.setNumber("Mesh.Algorithm", 5);
  EXPECT_EQ(o.number("Mesh.Algorithm"), 5);
  EXPECT_THROW(o.number("Mesh.Nope"), ScriptError);
  int id = o.find("View.NbIso");
  ASSERT_GE(id, 0);
  o.set(id, -1, 7.);
  int v = o.addView();
  EXPECT_EQ(o.get(id, v).num(), 7);
  o.set(id, v, 3.);
  // Once a view exists, View.X is View[0].X (gmsh 4.8.4), for reading and setting.
  ASSERT_EQ(v, 0);
  EXPECT_EQ(o.get(id, -1).num(), 3);
  o.set(id, -1, 9.);
  EXPECT_EQ(o.get(id, 0).num(), 9);
  EXPECT_THROW(o.get(id, 5), ScriptError);
  o.resetToDefaults();
  EXPECT_EQ(o.number("Mesh.Algorithm"), 6);
  uint32_t red;
  ASSERT_TRUE(findColorName("Red", red));
  EXPECT_EQ(red, packColor(255, 0, 0));
}

TEST(Session, CommandLineNumbers) {
  Log log;
  Session s(log);
  s.setNumberFromCommandLine("Mesh.Algorithm", 8);
  s.setNumberFromCommandLine("a", 5);
  EXPECT_EQ(s.options.number("Mesh.Algorithm"), 8);
  ASSERT_NE(s.vm.lookup("a"), nullptr);
  EXPECT_EQ(s.vm.lookup("a")->num(), 5);
  EXPECT_TRUE(s.vm.global(s.vm.slot("a")).fromCommandLine);
}

// Every native of vm/internal_natives.def is in stdlib's tables with its declared arity.
TEST(CompilerNatives, AllRegistered) {
  Log log;
  vm::VM vm(log);
  registerAllNatives(vm);
  EXPECT_EQ(vm.checkInternalNatives(), std::vector<std::string>{});
  const vm::InternalNativeSpec& exit = vm::internalNative(vm::InternalNative::CmdExit);
  EXPECT_STREQ(exit.name, "cmd.Exit");
  EXPECT_EQ(exit.maxArgs, 1);
  EXPECT_EQ(vm::internalNative(vm::InternalNative::Newp).shape, vm::ArgShape::Variable);
  EXPECT_GE(vm.findNative(vm::InternalNative::GeoQuery), 0);
}

// A renamed native, or one whose arity changed, stops geovm at start-up.
vm::Value nothing(vm::VM&, std::span<vm::Value>) { return vm::Value(); }
const vm::NativeReg kRenamed[] = {{"cmd.Exits", 0, 1, nothing}, {"cmd.Abort", 0, 1, nothing}};

TEST(CompilerNatives, StartUpCheckFires) {
  Log log;
  vm::VM vm(log);
  vm.registerNatives(kRenamed);
  std::vector<std::string> problems = vm.checkInternalNatives();
  ASSERT_EQ(problems.size(), size_t(vm::InternalNative::COUNT_));  // cmd.Abort: wrong arity
  EXPECT_EQ(problems[4], "the native 'cmd.Exit' that the compiler calls is not registered");
  EXPECT_EQ(problems[5], "the native 'cmd.Abort' takes 0..1 arguments, the compiler passes 0..0");
  try {
    checkCompilerNatives(vm);
    FAIL() << "no error";
  } catch (const NativeTableError& e) {
    EXPECT_EQ(e.problems, problems);
    // What geovm prints before it exits with status 1 (app/driver.cpp).
    Log out;
    std::vector<std::string> lines;
    out.setSink([&](std::string_view line, bool isErr) {
      EXPECT_TRUE(isErr);
      lines.emplace_back(line);
    });
    EXPECT_EQ(reportNativeTableError(e, out), 1);
    ASSERT_EQ(lines.size(), problems.size() + 1);
    EXPECT_EQ(lines[0],
              "Error   : Internal error: the native tables do not match "
              "vm/internal_natives.def:");
    EXPECT_EQ(lines[5],
              "Error   : the native 'cmd.Exit' that the compiler calls is not registered");
    EXPECT_EQ(out.errorCount(), int(problems.size()) + 1);
  }
}

}  // namespace
}  // namespace geovm::stdlib
