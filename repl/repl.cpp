// The interactive session (see repl.h): input classification, the read-run-print loop,
// value printing, dot-commands and tab completion.
#include "repl/repl.h"

#include <dirent.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <fmt/format.h>

#include "lang/compiler.h"
#include "lang/lexer.h"
#include "lang/parser.h"
#include "repl/line_editor.h"
#include "stdlib/print.h"
#include "stdlib/session.h"

namespace geovm::repl {
namespace {

// The hidden variable a bare expression is assigned to before it is printed.
constexpr const char* kValueVar = "__repl_value";
constexpr const char* kInputName = "<input>";

std::string trim(std::string_view s) {
  size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return "";
  size_t e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

bool startsWith(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

// Parses `text` without printing anything: true if it parses; `incomplete` tells
// whether the only trouble is that the text ends too early.
bool silentParse(const std::string& text, bool* incomplete = nullptr) {
  Log quiet;
  quiet.setSink([](std::string_view, bool) {});
  return lang::parseString(text, kInputName, quiet, incomplete) != nullptr;
}

// The expression of a bare-expression input: the text without its trailing ';'s.
std::string expressionOf(const std::string& text) {
  std::string e = trim(text);
  while (!e.empty() && e.back() == ';') e = trim(e.substr(0, e.size() - 1));
  return e;
}

std::string numberText(double x) { return fmt::format("{:.16g}", x); }

// Ctrl-C: a signal handler can only set a flag of static storage. The VM polls it
// (vm::VM::setInterruptFlag) and the read loop checks it after an interrupted read.
volatile std::sig_atomic_t interruptRequested = 0;
void onInterrupt(int) { interruptRequested = 1; }

// Installs the Ctrl-C handler for the lifetime of the session and points the VM at it.
class InterruptGuard {
 public:
  explicit InterruptGuard(vm::VM& vm) : vm_(vm) {
    struct sigaction sa = {};
    sa.sa_handler = onInterrupt;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_);
    vm_.setInterruptFlag(&interruptRequested);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_, nullptr);
    vm_.setInterruptFlag(nullptr);
  }

 private:
  vm::VM& vm_;
  struct sigaction old_ = {};
};

}  // namespace

std::string defaultHistoryFile() {
  const char* home = std::getenv("HOME");
  return home && *home ? std::string(home) + "/.geovm_history" : "";
}

InputKind classifyInput(const std::string& text) {
  if (trim(text).empty()) return InputKind::Statements;
  bool incomplete = false;
  if (silentParse(text, &incomplete)) return InputKind::Statements;
  std::string expr = expressionOf(text);
  if (!expr.empty() && silentParse(std::string(kValueVar) + " = " + expr + ";"))
    return InputKind::Expression;
  return incomplete ? InputKind::Incomplete : InputKind::Error;
}

std::string formatValue(const vm::Value& v) {
  switch (v.type()) {
    case vm::Type::Nil: return "(undefined)";
    case vm::Type::Num: return numberText(v.num());
    case vm::Type::Str: return "\"" + v.str() + "\"";
    case vm::Type::NumList: {
      std::string s = "{";
      for (size_t i = 0; i < v.numList().size(); ++i)
        s += (i ? ", " : "") + numberText(v.numList()[i]);
      return s + "}";
    }
    case vm::Type::StrList: {
      std::string s = "{";
      for (size_t i = 0; i < v.strList().size(); ++i)
        s += std::string(i ? ", " : "") + "\"" + v.strList()[i] + "\"";
      return s + "}";
    }
  }
  return "";
}

namespace {

class Repl {
 public:
  Repl(stdlib::Session& s, lang::Runner& r, const ReplConfig& c)
      : session_(s), runner_(r), config_(c), editor_(c.historyFile) {
    editor_.setCompleter([this](std::string_view line, size_t start, std::string_view word) {
      return complete(line, start, word);
    });
  }

  int run();

 private:
  // Runs code; returns false when the session must end (Exit).
  bool execute(const std::string& code);
  bool evaluate(const std::string& expr);
  bool dotCommand(const std::string& line);
  void printVars();
  void printOptions(const std::string& prefix);
  void printBytecode(const std::string& code);
  void printEntities();
  // Runs f (script code, a file, meshing, saving), reporting its errors; returns false
  // when the session must end (Exit).
  template <class F>
  bool guarded(F f) {
    try {
      f();
    } catch (const ScriptError& e) {
      session_.log.error(e.loc(), e.what());
    } catch (const lang::SyntaxErrorReported&) {
    } catch (const vm::ScriptExit& e) {
      if (!e.abort) {
        exitStatus_ = e.status;
        return false;
      }
    }
    return true;
  }
  void out(const std::string& s) {
    std::fputs(s.c_str(), stdout);
    std::fflush(stdout);
  }
  std::vector<std::string> complete(std::string_view line, size_t start, std::string_view word);

  stdlib::Session& session_;
  lang::Runner& runner_;
  const ReplConfig& config_;
  LineEditor editor_;
  int exitStatus_ = 0;
};

int Repl::run() {
  if (config_.banner) out("geovm interactive session: .help for help, .quit or Ctrl-D to leave\n");
  InterruptGuard guard(session_.vm);
  std::string pending;
  for (;;) {
    interruptRequested = 0;
    auto line = editor_.readLine(pending.empty() ? "geovm> " : "   ... ");
    if (interruptRequested) {  // Ctrl-C at the prompt: drop the unfinished input
      out("^C\n");
      pending.clear();
      continue;
    }
    if (!line) {
      out("\n");
      break;
    }
    if (pending.empty() && startsWith(trim(*line), ".")) {
      editor_.addHistory(trim(*line));
      if (!dotCommand(trim(*line))) break;
      continue;
    }
    pending += *line + "\n";
    InputKind kind = classifyInput(pending);
    if (kind == InputKind::Incomplete) continue;
    editor_.addHistory(trim(pending));
    std::string code = std::move(pending);
    pending.clear();
    bool goOn = kind == InputKind::Expression ? evaluate(expressionOf(code)) : execute(code);
    if (!goOn) break;
  }
  editor_.save();
  return exitStatus_;
}

bool Repl::execute(const std::string& code) {
  return guarded([&] { runner_.runString(code, kInputName); });
}

bool Repl::evaluate(const std::string& expr) {
  int errors = session_.log.errorCount();
  session_.vm.define(kValueVar, vm::Value());  // a fresh variable: not a list left from before
  if (!execute(std::string(kValueVar) + " = " + expr + ";")) return false;
  if (session_.log.errorCount() != errors) return true;
  if (const vm::Value* v = session_.vm.lookup(kValueVar)) out(formatValue(*v) + "\n");
  return true;
}

void Repl::printVars() {
  std::vector<std::pair<std::string, std::string>> vars;
  for (size_t i = 0; i < session_.vm.globalCount(); ++i) {
    const vm::Global& g = session_.vm.global(uint32_t(i));
    if (g.value.isNil() || g.name == kValueVar) continue;
    vars.emplace_back(g.name, formatValue(g.value));
  }
  std::sort(vars.begin(), vars.end());
  if (vars.empty()) out("(no variables)\n");
  for (auto& [n, v] : vars) out(n + " = " + v + "\n");
}

void Repl::printOptions(const std::string& prefix) {
  int shown = 0;
  for (size_t i = 0; i < session_.options.size(); ++i) {
    std::string name = session_.options.name(int(i));
    if (!startsWith(name, prefix)) continue;
    out(name + " = " + formatValue(session_.options.get(int(i), -1)) + "\n");
    ++shown;
  }
  if (!shown) out(fmt::format("(no option starts with '{}')\n", prefix));
}

void Repl::printBytecode(const std::string& code) {
  auto prog = lang::parseString(code, kInputName, session_.log);
  if (!prog) return;
  try {
    auto chunk = lang::compile(*prog, session_.vm);
    std::vector<std::string> lines;
    std::istringstream in(code);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    out(vm::disassemble(*chunk, lines, &session_.vm.names()));
  } catch (const ScriptError& e) {
    session_.log.error(e.loc(), e.what());
  }
}

// Entity tags as "1 2 3 (3)", or "(none)".
std::string tagList(const std::vector<int>& tags) {
  if (tags.empty()) return "(none)";
  std::string s;
  for (int t : tags) s += fmt::format("{} ", t);
  return s + fmt::format("({})", tags.size());
}

void Repl::printEntities() {
  static const char* const kDims[] = {"Points", "Curves", "Surfaces", "Volumes"};
  // Both kernels' (the OpenCASCADE sub-shapes not bound to tags yet are not listed: listing
  // does not synchronise, which would number them).
  const geo::Kernel& k = session_.entityKernel();
  for (int d = 0; d < 4; ++d)
    out(fmt::format("{:<10}{}\n", std::string(kDims[d]) + ":", tagList(k.entityTags(d))));
  static const char* const kKinds[] = {"Point", "Curve", "Surface", "Volume"};
  if (!session_.tables.physicals.all().empty()) out("Physical groups:\n");
  for (const auto& [key, g] : session_.tables.physicals.all()) {
    std::string ents;
    for (int e : g.entities) ents += fmt::format(" {}", e);
    out(fmt::format("  {} {}{}:{}\n", kKinds[g.dim], g.tag,
                    g.name.empty() ? "" : " \"" + g.name + "\"", ents));
  }
  if (session_.meshedDim >= 0)
    out(fmt::format("Mesh (up to {}D): {} nodes, {} elements\n", session_.meshedDim,
                    session_.mesh.numNodes(), session_.mesh.numElements()));
}

constexpr const char* kHelp =
    "Type .geo statements (end them with ';'); For, If and Macro blocks continue on a\n"
    "'...' prompt until closed. A bare expression prints its value: 1+2, l[], Mesh.Algorithm.\n"
    "Commands:\n"
    "  .help              this text\n"
    "  .vars              the variables and their values\n"
    "  .options PREFIX    the options whose names start with PREFIX (e.g. .options Mesh.)\n"
    "  .entities          the model's entities and physical groups (and the mesh's size)\n"
    "  .mesh N            mesh the model up to dimension N\n"
    "  .save FILE         write the mesh (format from the extension or Mesh.Format)\n"
    "  .print FILE        draw the model, mesh and views into a picture (.png .svg .pdf .eps)\n"
    "  .load FILE         run a script file here (like Include)\n"
    "  .bytecode CODE     show the bytecode CODE compiles to, without running it\n"
    "  .reset             start afresh: no variable, no entity, no mesh, default options\n"
    "  .quit              leave (also Ctrl-D)\n"
    "Tab completes keywords, variables, option names (Mesh.<Tab>) and file names in strings.\n";

// Runs a dot-command; returns false for .quit.
bool Repl::dotCommand(const std::string& line) {
  size_t sp = line.find_first_of(" \t");
  std::string cmd = line.substr(0, sp);
  std::string arg = sp == std::string::npos ? "" : trim(line.substr(sp));
  if (cmd == ".quit" || cmd == ".exit") return false;
  if (cmd == ".help")
    out(kHelp);
  else if (cmd == ".vars")
    printVars();
  else if (cmd == ".options")
    printOptions(arg);
  else if (cmd == ".bytecode")
    printBytecode(arg);
  else if (cmd == ".entities")
    printEntities();
  else if (cmd == ".mesh") {
    char* end = nullptr;
    double d = std::strtod(arg.c_str(), &end);
    if (arg.empty() || *end || d < 0 || d > 3 || d != int(d))
      session_.log.error(".mesh needs a dimension: 0, 1, 2 or 3");
    else
      return guarded([&] { session_.meshTo(int(d)); });
  } else if (cmd == ".save") {
    if (arg.empty())
      session_.log.error(".save needs a file name");
    else
      return guarded([&] { session_.save(arg); });
  } else if (cmd == ".print") {
    if (arg.empty())
      session_.log.error(".print needs a file name (.png, .svg, .pdf or .eps)");
    else
      return guarded([&] { stdlib::printPicture(session_, arg); });
  } else if (cmd == ".reset") {
    session_.clearModel();
    return execute("Delete Variables; Delete Options;");
  } else if (cmd == ".load") {
    if (arg.empty()) {
      session_.log.error(".load needs a file name");
      return true;
    }
    return guarded([&] { runner_.runFile(arg); });
  } else {
    session_.log.error(fmt::format("Unknown command '{}' (.help lists the commands)", cmd));
  }
  return true;
}

// Whether offset `at` of `line` is inside a string literal.
bool insideString(std::string_view line, size_t at) {
  bool in = false;
  for (size_t i = 0; i < at && i < line.size(); ++i) {
    if (line[i] == '\\' && in)
      ++i;
    else if (line[i] == '"')
      in = !in;
  }
  return in;
}

// File names starting with `word` (which may hold a folder part).
std::vector<std::string> fileCandidates(std::string_view word) {
  std::string w(word);
  size_t slash = w.rfind('/');
  std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : w.substr(0, slash));
  std::string prefix = slash == std::string::npos ? w : w.substr(slash + 1);
  std::string lead = slash == std::string::npos ? "" : w.substr(0, slash + 1);
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      std::string n = e->d_name;
      if (n == "." || n == ".." || !startsWith(n, prefix)) continue;
      if (prefix.empty() && n[0] == '.') continue;
      bool isDir = e->d_type == DT_DIR;
      out.push_back(lead + n + (isDir ? "/" : ""));
    }
    closedir(d);
  }
  return out;
}

std::vector<std::string> Repl::complete(std::string_view line, size_t start,
                                        std::string_view word) {
  std::vector<std::string> c;
  auto add = [&](std::string s) {
    if (startsWith(s, word)) c.push_back(std::move(s));
  };
  if (insideString(line, start)) {
    c = fileCandidates(word);
  } else if (start == 0 && startsWith(word, ".")) {
    for (auto n : {".help", ".vars", ".options", ".entities", ".mesh", ".save", ".print", ".load",
                   ".bytecode", ".reset", ".quit"})
      add(n);
  } else if (word.find('.') != std::string_view::npos) {
    for (size_t i = 0; i < session_.options.size(); ++i) add(session_.options.name(int(i)));
  } else {
    for (const auto& k : lang::keywordTable()) add(k.spelling);
    for (size_t i = 0; i < session_.vm.globalCount(); ++i) {
      const vm::Global& g = session_.vm.global(uint32_t(i));
      if (!g.value.isNil() && g.name != kValueVar) add(g.name);
    }
    for (auto cat :
         {"General.", "Geometry.", "Mesh.", "PostProcessing.", "Print.", "Solver.", "View."})
      add(cat);
  }
  std::sort(c.begin(), c.end());
  c.erase(std::unique(c.begin(), c.end()), c.end());
  return c;
}

}  // namespace

int runRepl(stdlib::Session& session, lang::Runner& runner, const ReplConfig& config) {
  Repl r(session, runner, config);
  return r.run();
}

}  // namespace geovm::repl
