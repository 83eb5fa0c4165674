// The general commands of the manual (§2.1.8) that run as natives: Printf (to the
// terminal or a file), Warning, Error, Exit, Abort, CreateDir, Sleep, the system calls
// (only with -allow_system_call), Delete Variables/Options, and the ONELAB parameters
// (DefineConstant, DefineNumber, SetNumber, GetNumber...). Commands are registered as
// "cmd.Name" so that no expression can call them; functions keep their script name.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <thread>

#include "common/atomic_file.h"
#include "stdlib/format.h"
#include "stdlib/natives.h"
#include "stdlib/session.h"

namespace geovm::stdlib {
namespace {

using vm::Value;
using Args = std::span<Value>;

Value Printf(vm::VM& vm, Args a) {
  Session::of(vm).log.direct(formatValues(argStr(a, 0, "Printf"), a.subspan(1), "Printf"));
  return {};
}

// cmd.PrintfFile(file, append, format, args...): Printf > file (append 0) or >> file.
Value PrintfFile(vm::VM& vm, Args a) {
  std::string path = vm.scriptPath(argStr(a, 0, "Printf"), "Printf");
  bool append = argNum(a, 1, "Printf") != 0;
  std::string text = formatValues(argStr(a, 2, "Printf"), a.subspan(3), "Printf") + "\n";
  std::string err = writeFileAtomically(path, text, append);
  if (!err.empty()) throw ScriptError(fmt::format("Printf: cannot write '{}': {}", path, err));
  return {};
}

Value Warning(vm::VM& vm, Args a) {
  Session::of(vm).log.warning(formatValues(argStr(a, 0, "Warning"), a.subspan(1), "Warning"));
  return {};
}

Value Error(vm::VM&, Args a) {
  throw ScriptError(formatValues(argStr(a, 0, "Error"), a.subspan(1), "Error"));
}

Value Exit(vm::VM&, Args a) {
  throw vm::ScriptExit{a.empty() ? 0 : int(argNum(a, 0, "Exit")), false};
}
Value Abort(vm::VM&, Args) { throw vm::ScriptExit{0, true}; }

Value CreateDir(vm::VM& vm, Args a) {
  std::string path = vm.scriptPath(argStr(a, 0, "CreateDir"), "CreateDir");
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw ScriptError(fmt::format("CreateDir: cannot create '{}': {}", path, ec.message()));
  return {};
}

Value Sleep(vm::VM&, Args a) {
  double s = argNum(a, 0, "Sleep");
  if (s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(s));
  return {};
}

void requireSystemCalls(vm::VM& vm, const char* command) {
  if (!vm.sandbox().empty())
    throw ScriptError(fmt::format(
        "{} runs external commands: it is disabled under -sandbox (a command could reach any file)",
        command));
  if (!Session::of(vm).allowSystemCall)
    throw ScriptError(
        fmt::format("{} runs external commands: it is disabled unless geovm is run with "
                    "-allow_system_call",
                    command));
}

int runCommand(vm::VM& vm, const std::string& cmd, const char* what) {
  Session::of(vm).log.infof("Calling '{}'", cmd);
  std::fflush(stdout);
  int rc = std::system(cmd.c_str());
  if (rc == -1) throw ScriptError(fmt::format("{}: cannot run '{}'", what, cmd));
  return rc;
}

Value SystemCall(vm::VM& vm, Args a) {
  requireSystemCalls(vm, "SystemCall");
  runCommand(vm, argStr(a, 0, "SystemCall"), "SystemCall");
  return {};
}

Value NonBlockingSystemCall(vm::VM& vm, Args a) {
  requireSystemCalls(vm, "NonBlockingSystemCall");
  runCommand(vm, argStr(a, 0, "NonBlockingSystemCall") + " &", "NonBlockingSystemCall");
  return {};
}

// OnelabRun(name[, command]): runs the client's command line (the name when no command).
Value OnelabRun(vm::VM& vm, Args a) {
  requireSystemCalls(vm, "OnelabRun");
  runCommand(vm, argStr(a, a.size() > 1 ? 1 : 0, "OnelabRun"), "OnelabRun");
  return {};
}

Value DeleteVariables(vm::VM& vm, Args) {
  vm.deleteAllVariables();
  return {};
}

Value DeleteOptions(vm::VM& vm, Args) {
  Session::of(vm).options.resetToDefaults();
  return {};
}

// The ONELAB attributes of a call: (name, value) pairs after `first`.
std::map<std::string, Value> attributes(Args a, size_t first, const char* fn) {
  std::map<std::string, Value> out;
  for (size_t i = first; i + 1 < a.size(); i += 2) out[argStr(a, i, fn)] = a[i + 1];
  return out;
}

std::string onelabName(const std::map<std::string, Value>& attrs) {
  auto it = attrs.find("Name");
  return it != attrs.end() && it->second.isStr() ? it->second.str() : "";
}

// Records a ONELAB parameter; a value already in the database wins over `value`
// (the database holds what the user or -setnumber chose). Returns the value to use.
Value defineParameter(Session& s, const std::string& name, Value value,
                      std::map<std::string, Value> attrs) {
  if (name.empty()) return value;
  auto it = s.onelab.find(name);
  if (it != s.onelab.end()) {
    for (auto& [k, v] : attrs) it->second.attributes[k] = v;
    return it->second.value;
  }
  s.onelab[name] = OnelabParam{value, std::move(attrs)};
  return value;
}

// cmd.DefineConstant(variable, isList, value, attributes...): defines the variable unless
// it exists (from -setnumber or an earlier definition).
Value DefineConstant(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  std::string var = argStr(a, 0, "DefineConstant");
  bool isList = argNum(a, 1, "DefineConstant") != 0;
  auto attrs = attributes(a, 3, "DefineConstant");
  std::string name = onelabName(attrs);
  if (const Value* cur = vm.lookup(var)) {
    defineParameter(s, name, *cur, std::move(attrs));
    return {};
  }
  Value v = defineParameter(s, name, a[2], std::move(attrs));
  if (isList && v.isNum()) v = Value::makeNumList({v.num()});
  if (isList && v.isStr()) v = Value::makeStrList({v.str()});
  if (!isList && v.isNumList() && v.numList().size() == 1) v = v.numList()[0];
  vm.define(var, v);
  return {};
}

Value UndefineConstant(vm::VM& vm, Args a) {
  std::string var = argStr(a, 0, "UndefineConstant");
  int slot = vm.findSlot(var);
  if (slot >= 0) vm.global(uint32_t(slot)).value = Value();
  Session::of(vm).onelab.erase(var);
  return {};
}

// DefineNumber(value, attributes...) / DefineString(value, attributes...).
Value DefineNumber(vm::VM& vm, Args a) {
  vm::toNumber(a[0], "DefineNumber");
  auto attrs = attributes(a, 1, "DefineNumber");
  return defineParameter(Session::of(vm), onelabName(attrs), a[0], attrs);
}

Value DefineString(vm::VM& vm, Args a) {
  vm::toString(a[0], "DefineString");
  auto attrs = attributes(a, 1, "DefineString");
  return defineParameter(Session::of(vm), onelabName(attrs), a[0], attrs);
}

Value SetNumber(vm::VM& vm, Args a) {
  Session::of(vm).onelab[argStr(a, 0, "SetNumber")].value = argNum(a, 1, "SetNumber");
  return {};
}

Value SetString(vm::VM& vm, Args a) {
  Session::of(vm).onelab[argStr(a, 0, "SetString")].value =
      Value::makeStr(argStr(a, 1, "SetString"));
  return {};
}

Value GetNumber(vm::VM& vm, Args a) {
  auto& db = Session::of(vm).onelab;
  auto it = db.find(argStr(a, 0, "GetNumber"));
  if (it != db.end() && it->second.value.isNumeric())
    return vm::toNumber(it->second.value, "GetNumber");
  return a.size() > 1 ? argNum(a, 1, "GetNumber") : 0.;
}

Value GetString(vm::VM& vm, Args a) {
  auto& db = Session::of(vm).onelab;
  auto it = db.find(argStr(a, 0, "GetString"));
  if (it != db.end() && it->second.value.isStr()) return it->second.value;
  return Value::makeStr(a.size() > 1 ? argStr(a, 1, "GetString") : "");
}

// GetValue(question, default) and GetStringValue: geovm never asks; the default is used
// (as Gmsh does with General.NoPopup or without a terminal).
// GetValue(prompt, default): in batch mode, as Gmsh without a graphical interface and
// with nothing typed, the prompt "TEXT (default=V): " is printed (the next line of
// output continues it) and the default returned.
Value GetValue(vm::VM& vm, Args a) {
  std::string text = argStr(a, 0, "GetValue");
  double def = argNum(a, 1, "GetValue");
  Session::of(vm).log.prompt(fmt::format("{} (default={:.16g}): ", text, def));
  return def;
}

Value GetStringValue(vm::VM& vm, Args a) {
  std::string text = argStr(a, 0, "GetStringValue");
  std::string def = argStr(a, 1, "GetStringValue");
  Session::of(vm).log.prompt(fmt::format("{} (default={}): ", text, def));
  return Value::makeStr(def);
}

Value Cpu(vm::VM&, Args) { return double(std::clock()) / CLOCKS_PER_SEC; }

// Memory: the resident size of the process, in Mb.
Value Memory(vm::VM&, Args) {
  std::ifstream in("/proc/self/statm");
  double pages = 0, resident = 0;
  in >> pages >> resident;
  return resident * double(sysconf(_SC_PAGESIZE)) / (1024. * 1024.);
}

Value TotalMemory(vm::VM&, Args) {
  return double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGESIZE)) / (1024. * 1024.);
}

// clang-format off
const vm::NativeReg kCommandNatives[] = {
    {"cmd.Printf", 1, -1, Printf},
    {"cmd.PrintfFile", 3, -1, PrintfFile},
    {"cmd.Warning", 1, -1, Warning},
    {"cmd.Error", 1, -1, Error},
    {"cmd.Exit", 0, 1, Exit},
    {"cmd.Abort", 0, 0, Abort},
    {"cmd.CreateDir", 1, 1, CreateDir},
    {"cmd.Sleep", 1, 1, Sleep},
    {"cmd.SystemCall", 1, 1, SystemCall},
    {"cmd.NonBlockingSystemCall", 1, 1, NonBlockingSystemCall},
    {"cmd.OnelabRun", 1, 2, OnelabRun},
    {"cmd.Delete Variables", 0, 0, DeleteVariables},
    {"cmd.Delete Options", 0, 0, DeleteOptions},
    {"cmd.DefineConstant", 3, -1, DefineConstant},
    {"cmd.UndefineConstant", 1, 1, UndefineConstant},
    {"cmd.SetNumber", 2, 2, SetNumber},
    {"cmd.SetString", 2, 2, SetString},
    {"DefineNumber", 1, -1, DefineNumber},
    {"DefineString", 1, -1, DefineString},
    {"GetNumber", 1, 2, GetNumber},
    {"GetString", 1, 2, GetString},
    {"GetValue", 2, 2, GetValue},
    {"GetStringValue", 2, 2, GetStringValue},
    {"Cpu", 0, 0, Cpu},
    {"Memory", 0, 0, Memory},
    {"TotalMemory", 0, 0, TotalMemory},
};
// clang-format on

}  // namespace

std::span<const vm::NativeReg> commandNatives() { return kCommandNatives; }

}  // namespace geovm::stdlib
