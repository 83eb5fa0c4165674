// The session (see session.h).
#include "stdlib/session.h"

#include <fmt/format.h>

#include "common/paths.h"
#include "stdlib/geo_common.h"
#include "stdlib/natives.h"

namespace geovm::stdlib {
Session::Session(Log& l) : log(l), vm(l) {
  vm.setHost(this);
  vm.setOptions(&options);
  registerAllNatives(vm);
  registerMeshReaders(*this);
  registerOccReaders(*this);
  vm.setNameFallback([](vm::VM& v, const std::string& name, vm::Value& out) { return structTag(v, name, out); });
}

void Session::setNumberFromCommandLine(const std::string& name, double v) {
  if (options.find(name) >= 0) {
    options.setNumber(name, v);
    return;
  }
  vm.define(name, v, true);
}

void Session::setStringFromCommandLine(const std::string& name, const std::string& v) {
  if (options.find(name) >= 0) {
    options.setString(name, v);
    return;
  }
  vm.define(name, vm::Value::makeStr(v), true);
}

void Session::mergeDataFile(const std::string& path) {
  std::string ext = extensionOf(path);
  auto it = readers.find(ext);
  if (it == readers.end())
    throw ScriptError(fmt::format("Cannot merge '{}': the {} format is not supported yet", path,
                                  ext.empty() ? "(no extension)" : ext));
  it->second(*this, path);
}

}  // namespace geovm::stdlib
