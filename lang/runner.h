// Runs scripts on a VM: parses a file or a string (lang/parser.h), compiles it
// (lang/compiler.h) and runs the chunk. It installs the VM's Include and Merge hooks:
// an included file is compiled when the statement runs, relative to the including file;
// Merge runs .geo files the same way and hands other files to the data-file handler
// (the session's readers: meshes, CAD, views).
#pragma once
#include <functional>
#include <string>
#include <string_view>

#include "common/log.h"
#include "vm/vm.h"

namespace geovm::lang {

// Thrown after a syntax error, which the parser has already reported.
struct SyntaxErrorReported {};

class Runner {
 public:
  Runner(vm::VM& vm, Log& log);

  // Where Merge sends files that are not scripts (path already resolved).
  using DataFileHandler = std::function<void(const std::string& path)>;
  void setDataFileHandler(DataFileHandler h) { dataFiles_ = std::move(h); }

  // Each of these throws ScriptError (a run-time error with its location),
  // SyntaxErrorReported or vm::ScriptExit.
  void runFile(const std::string& path);
  void runString(std::string_view code, const std::string& name);
  // Merges a file given on the command line or by Merge: scripts run, data files go to
  // the data-file handler.
  void mergeFile(const std::string& path);

  // The disassembly of a file's bytecode, with its source lines (-dump_bytecode).
  std::string dumpBytecode(const std::string& path);

 private:
  void include(const std::string& path, const SourceLoc& from);
  void merge(const std::string& path, const SourceLoc& from);

  vm::VM& vm_;
  Log& log_;
  DataFileHandler dataFiles_;
};

}  // namespace geovm::lang
