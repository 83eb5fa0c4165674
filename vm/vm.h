// The bytecode interpreter: global variables (slots resolved by the compiler, with a
// name table for dynamic names), the native table, macros, the option interface and
// the dispatch loop. One VM runs chunk after chunk against the same state (files,
// -string code, REPL lines). It knows nothing of the session or the modules: the host
// (stdlib's Session) plugs in through natives, OptionAccess and the file hooks.
#pragma once
#include <csignal>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "common/log.h"
#include "common/source_loc.h"
#include "vm/chunk.h"
#include "vm/native.h"
#include "vm/value.h"

namespace geovm::vm {

// A global variable (Gmsh's variables are all global; macros see and change them).
struct Global {
  std::string name;
  Value value;                   // Nil while undefined
  bool fromCommandLine = false;  // set by -setnumber/-setstring, not yet overwritten
};

// The option database, as the VM sees it (implemented by stdlib's Options).
class OptionAccess {
 public:
  virtual ~OptionAccess() = default;
  // The id of an option named "Category.Name" (or "View.Name"), -1 if unknown.
  virtual int find(std::string_view name) const = 0;
  virtual std::string name(int id) const = 0;
  // " (did you mean 'X'?)" for an unknown name close to an option's, else "".
  virtual std::string didYouMean(std::string_view name) const = 0;
  // Color options also accept a color name (`Mesh.Color.Points = Red;`).
  virtual bool isColor(int id) const = 0;
  // view: -1 for the option itself (View.X: the defaults of new views), else View[view].
  virtual Value get(int id, int view) const = 0;
  virtual void set(int id, int view, const Value& v) = 0;
};

// Thrown by Exit and Abort: stops every script; the driver exits with `status`.
struct ScriptExit {
  int status;
  bool abort;  // Abort: stop the scripts, then carry on as after a normal end
};

class VM {
 public:
  explicit VM(Log& log);
  ~VM();
  VM(const VM&) = delete;
  VM& operator=(const VM&) = delete;

  Log& log() { return log_; }
  // The host object (the session) natives reach through the VM.
  void setHost(void* host) { host_ = host; }
  void* host() const { return host_; }

  // Globals.
  uint32_t slot(std::string_view name);       // finds or creates the slot
  int findSlot(std::string_view name) const;  // -1 if no slot
  Global& global(uint32_t slot) { return globals_[slot]; }
  const Global& global(uint32_t slot) const { return globals_[slot]; }
  size_t globalCount() const { return globals_.size(); }
  const Value* lookup(std::string_view name) const;  // nullptr if undefined
  void define(std::string_view name, Value v, bool fromCommandLine = false);
  void deleteAllVariables();

  // Natives.
  void registerNatives(std::span<const NativeReg> table);
  int findNative(std::string_view name) const;  // -1 if unknown
  int findNative(InternalNative id) const { return findNative(internalNative(id).name); }
  // What is wrong with the natives of vm/internal_natives.def as registered (missing, or
  // another arity): empty when the compiler can emit every one (vm/native.cpp).
  std::vector<std::string> checkInternalNatives() const;
  const NativeReg& native(int i) const { return natives_[i]; }

  // Macros (Macro/Function ... Return).
  void defineMacro(const std::string& name, std::shared_ptr<const Chunk> body);
  bool hasMacro(const std::string& name) const { return macros_.count(name) != 0; }
  void clearMacros() { macros_.clear(); }  // Gmsh's OpenProject forgets them

  // Consulted when an undefined name is read as a scalar (a Struct's name is its tag).
  using NameFallback = std::function<bool(VM&, const std::string& name, Value& out)>;
  void setNameFallback(NameFallback f) { nameFallback_ = std::move(f); }

  void setOptions(OptionAccess* o) { options_ = o; }
  OptionAccess* options() const { return options_; }

  // Include and Merge: the host compiles and runs a file (path as written in the
  // script; `from` is the location of the statement, whose file resolves relative paths).
  using FileHook = std::function<void(VM&, const std::string& path, const SourceLoc& from)>;
  void setIncludeHook(FileHook h) { includeHook_ = std::move(h); }
  void setMergeHook(FileHook h) { mergeHook_ = std::move(h); }

  // An interrupt request, set from a signal handler (Ctrl-C in the REPL): checked at
  // every loop iteration and macro call; once set, the script stops with "Interrupted".
  void setInterruptFlag(const volatile std::sig_atomic_t* flag) { interrupt_ = flag; }
  // A budget of loop iterations (For, While) and macro calls: past it the script stops
  // with an error at that point (-max_steps: a runaway script in a batch job). 0: none.
  void setStepLimit(uint64_t steps) { stepLimit_ = steps ? steps : UINT64_MAX; }

  // -sandbox DIR: every file a script reads or writes (Include, Merge, Save, Printf >,
  // ListFromFile, ...) must lie inside `dir` (canonical, absolute); "" for none. Errors
  // name the folder as `shown` (as the user gave it).
  void setSandbox(std::string dir, std::string shown) {
    sandbox_ = std::move(dir), sandboxShown_ = std::move(shown);
  }
  const std::string& sandbox() const { return sandbox_; }
  // A file a script names (`what` says which command, for the error): resolved against
  // the folder of `fromFile` (the running file by default); under a sandbox, a
  // ScriptError unless it lies inside it.
  std::string scriptPath(const std::string& path, const char* what) const {
    return scriptPath(path, currentFile(), what);
  }
  std::string scriptPath(const std::string& path, const std::string& fromFile,
                         const char* what) const;

  // Runs a chunk to its end. Throws ScriptError (with the location of the failing
  // instruction) or ScriptExit. The chunk is kept alive while macros refer to it.
  void run(std::shared_ptr<const Chunk> chunk);

  // Where the running script is: the instruction being executed (for natives).
  SourceLoc currentLoc() const;
  // The file of the running chunk ("" when nothing runs).
  std::string currentFile() const;
  // The text of the running chunk's file when it was handed over (Chunk::text), else "".
  std::string_view currentText() const;

  // Names of slots and natives, for the disassembler.
  const Names& names() const { return names_; }

 private:
  struct Frame {
    const Chunk* chunk;
    const uint32_t* insn;  // the instruction being executed
  };
  void execute(const Chunk& chunk);
  uint32_t dynamicSlot(Value name);
  void callMacro(const std::string& name);
  [[noreturn]] void unknownVariable(uint32_t slot) const;
  // Loop back edges and macro calls: an interrupt request or the step budget spent.
  bool atCheckpoint() { return (interrupt_ && *interrupt_) || ++steps_ > stepLimit_; }
  [[noreturn]] void stopAtCheckpoint() const;
  Value getScalar(uint32_t slot);
  Value getList(uint32_t slot) const;
  Value getIndex(uint32_t slot, const Value& index) const;
  Value getSublist(uint32_t slot, const Value& indices) const;
  double getSize(uint32_t slot) const;
  void assign(uint32_t slot, int op, bool listForm, Value v);
  void append(uint32_t slot, std::span<Value> items);
  void assignIndex(uint32_t slot, int op, const Value& index, const Value& v);
  void assignItems(uint32_t slot, int op, const Value& indices, const Value& values);
  void checkOverwrite(Global& g);

  struct VMNames : Names {
    const VM* vm;
    explicit VMNames(const VM* v) : vm(v) {}
    std::string slot(uint32_t s) const override;
    std::string native(uint32_t i) const override;
  };

  Log& log_;
  VMNames names_{this};
  void* host_ = nullptr;
  std::vector<Global> globals_;
  std::unordered_map<std::string, uint32_t> slots_;
  std::vector<NativeReg> natives_;
  std::unordered_map<std::string, int> nativeIndex_;
  std::unordered_map<std::string, std::shared_ptr<const Chunk>> macros_;
  std::vector<std::shared_ptr<const Chunk>> alive_;
  OptionAccess* options_ = nullptr;
  FileHook includeHook_, mergeHook_;
  NameFallback nameFallback_;
  const volatile std::sig_atomic_t* interrupt_ = nullptr;
  uint64_t steps_ = 0, stepLimit_ = UINT64_MAX;
  std::string sandbox_, sandboxShown_;
  std::vector<Frame> frames_;
  std::vector<Value> stack_;
  Value* sp_ = nullptr;
};

// Helpers for natives and the interpreter: numbers out of values, with clear errors.
double toNumber(const Value& v, const char* what);
const std::string& toString(const Value& v, const char* what);
// All numbers of a list of values (numbers and lists of numbers), flattened.
std::vector<double> flattenNumbers(std::span<const Value> items, const char* what);

}  // namespace geovm::vm
