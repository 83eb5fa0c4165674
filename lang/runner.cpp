// The script runner (see runner.h).
#include "lang/runner.h"

#include <fmt/format.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "common/paths.h"
#include "lang/compiler.h"
#include "lang/parser.h"

namespace geovm::lang {
namespace {

bool isRegularFile(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::vector<std::string> sourceLines(const Program& p) {
  std::vector<std::string> lines;
  std::string text(p.source.data(), p.source.size() - 1);
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

// Scripts: .geo and .geo_unrolled files (the model Gmsh and geovm write with -0), files
// without extension and the parsed views of .pos files (a .pos file in MSH format starts
// with '$': it is data).
bool runsAsScript(const std::string& path) {
  std::string e = extensionOf(path);
  return e == ".geo" || e == ".geo_unrolled" || e.empty() || (e == ".pos" && isScriptFile(path));
}

}  // namespace

Runner::Runner(vm::VM& vm, Log& log) : vm_(vm), log_(log) {
  vm_.setIncludeHook(
      [this](vm::VM&, const std::string& p, const SourceLoc& from) { include(p, from); });
  vm_.setMergeHook(
      [this](vm::VM&, const std::string& p, const SourceLoc& from) { merge(p, from); });
}

void Runner::runFile(const std::string& path) {
  log_.infof("Reading '{}'...", path);  // Gmsh's lines around every file it reads
  auto program = parseFile(path, log_);
  if (!program) throw SyntaxErrorReported{};
  auto chunk = compile(*program, vm_);
  if (chunk->wantsText) {  // its view bodies are decoded from the text already read
    auto text = std::make_shared<SourceText>(std::move(program->source));
    chunk->text = std::string_view(text->data(), text->size() - 1);
    chunk->textOwner = std::move(text);
  }
  program.reset();  // the rest of the program (the tree) goes now
  vm_.run(std::move(chunk));
  log_.infof("Done reading '{}'", path);
}

void Runner::runString(std::string_view code, const std::string& name) {
  auto program = parseString(code, name, log_);
  if (!program) throw SyntaxErrorReported{};
  vm_.run(compile(*program, vm_));
}

void Runner::mergeFile(const std::string& path) {
  if (runsAsScript(path)) {
    runFile(path);
    return;
  }
  if (!dataFiles_)
    throw ScriptError(fmt::format("Cannot merge '{}': reading {} files is not supported yet", path,
                                  extensionOf(path)));
  dataFiles_(path);
}

void Runner::include(const std::string& path, const SourceLoc& from) {
  std::string full = vm_.scriptPath(path, from.file, "Include");
  if (!isRegularFile(full)) throw ScriptError(from, fmt::format("Cannot open file '{}'", full));
  runFile(full);
}

void Runner::merge(const std::string& path, const SourceLoc& from) {
  std::string full = vm_.scriptPath(path, from.file, "Merge");
  if (!isRegularFile(full)) throw ScriptError(from, fmt::format("Cannot open file '{}'", full));
  try {
    mergeFile(full);
  } catch (ScriptError& e) {
    e.setLocIfUnknown(from);
    throw;
  }
}

std::string Runner::dumpBytecode(const std::string& path) {
  auto program = parseFile(path, log_);
  if (!program) throw SyntaxErrorReported{};
  auto chunk = compile(*program, vm_);
  return vm::disassemble(*chunk, sourceLines(*program), &vm_.names());
}

}  // namespace geovm::lang
