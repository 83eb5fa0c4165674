// The driver (see driver.h): version and help, input checks, then each input file
// in order, the -N batch meshing and the output, as gmsh does on its command line.
#include "app/driver.h"

#include <unistd.h>

#include <fmt/format.h>
#include <cerrno>
#include <csignal>
#include <cstring>

#include <fstream>
#include <map>
#include <new>

#include "app/version.h"
#include "common/memory_limit.h"
#include "common/paths.h"
#include "common/stopwatch.h"
#include "lang/parser.h"
#include "lang/runner.h"
#include "repl/repl.h"
#include "stdlib/option_settings.h"
#include "stdlib/post_binding.h"
#include "stdlib/print.h"
#include "stdlib/session.h"

namespace geovm {
namespace {

// True if `path` can be opened for reading; otherwise logs why.
bool checkReadable(const std::string& path, Log& log) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    log.errorf("Cannot open file '{}': {}", path, std::strerror(errno));
    return false;
  }
  char c;
  in.read(&c, 1);  // a directory opens but cannot be read
  if (in.bad()) {
    log.errorf("Cannot read file '{}'", path);
    return false;
  }
  return true;
}

// The command line's settings that go into the session before any script runs: the
// option flags (-clscale, -bin, -format...), -setnumber/-setstring, -allow_system_call.
void applyCommandLine(const CommandLine& cl, stdlib::Session& s) {
  for (const auto& [name, v] : cl.numberOptions) s.options.setNumber(name, v);
  for (const auto& [name, v] : cl.stringOptions) s.options.setString(name, v);
  for (const auto& [name, v] : cl.setNumbers) s.setNumberFromCommandLine(name, v);
  for (const auto& [name, v] : cl.setStrings) s.setStringFromCommandLine(name, v);
  s.allowSystemCall = cl.allowSystemCall;
  s.vm.setStepLimit(cl.maxSteps);
  s.vm.setSandbox(cl.sandbox, cl.sandboxShown);
}

// Ctrl-C (SIGINT) or SIGTERM while the scripts run: the first stops the script at its
// next loop iteration or macro call ("Interrupted", with the location, exit status 1).
// A command that runs long without returning to the VM (meshing, a huge file) does not
// see the flag: if the script has not stopped one second after the signal, the process
// says so and ends as the signal ends it (a second signal ends it at once). Nothing is
// left behind either way: output files are unnamed until complete and the TetGen child
// dies with its parent. Signals are the process's, hence these flags outside the session.
volatile std::sig_atomic_t interruptRequested = 0;
volatile std::sig_atomic_t interruptSignal = 0;

// Ends the process as signal `sig` does by default (status 128 + sig for the shell).
[[noreturn]] void dieBySignal(int sig) {
  std::signal(sig, SIG_DFL);
  std::raise(sig);
  _exit(128 + sig);
}

void onInterrupt(int sig) {
  if (interruptRequested) dieBySignal(sig);
  interruptRequested = 1;
  interruptSignal = sig;
  alarm(1);
}

// The grace second is over and the script is still in a command: the message (the
// only async-signal-safe way: write), then the signal's own ending.
void onInterruptTimeout(int) {
  static const char msg[] = "Error   : Interrupted (the running command did not stop within 1 s)\n";
  ssize_t ignored = write(STDERR_FILENO, msg, sizeof msg - 1);
  (void)ignored;
  dieBySignal(interruptSignal ? int(interruptSignal) : SIGTERM);
}

// Installs onInterrupt for SIGINT and SIGTERM (and the grace timer) while it lives.
class InterruptScope {
 public:
  explicit InterruptScope(vm::VM& vm) : vm_(vm) {
    struct sigaction sa {};
    sa.sa_handler = onInterrupt;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &oldInt_);
    sigaction(SIGTERM, &sa, &oldTerm_);
    sa.sa_handler = onInterruptTimeout;
    sigaction(SIGALRM, &sa, &oldAlarm_);
    vm_.setInterruptFlag(&interruptRequested);
  }
  ~InterruptScope() {
    alarm(0);  // the script stopped by itself: no forced end
    sigaction(SIGINT, &oldInt_, nullptr);
    sigaction(SIGTERM, &oldTerm_, nullptr);
    sigaction(SIGALRM, &oldAlarm_, nullptr);
    vm_.setInterruptFlag(nullptr);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  vm::VM& vm_;
  struct sigaction oldInt_ {
  }, oldTerm_{}, oldAlarm_{};
};

// -dump_bytecode: the disassembly of every input file; nothing runs.
int dumpBytecode(const CommandLine& cl, lang::Runner& runner) {
  for (const auto& f : cl.files) std::fputs(runner.dumpBytecode(f).c_str(), stdout);
  return 0;
}

// One input file (its reader prints Gmsh's "Reading" lines); -new clears the model first,
// -open the model and the scripts' variables and macros (Session::openProject).
void readInput(const std::string& f, CommandLine::Read how, lang::Runner& runner,
               stdlib::Session& session) {
  if (how == CommandLine::Read::Open) session.openProject();
  if (how == CommandLine::Read::NewModel) session.clearModel();
  if (how != CommandLine::Read::Merge) session.modelName.clear();
  session.nameModelAfter(f);
  runner.mergeFile(f);
}

// The scripts, in Gmsh's order: -option files, -string code, then the files (scripts
// run, data files are merged), or the standard input when it is not a terminal; the
// model is named after the first file. Then -combine.
void runInputs(const CommandLine& cl, lang::Runner& runner, stdlib::Session& session) {
  for (const auto& f : cl.optionFiles) readInput(f, CommandLine::Read::Merge, runner, session);
  for (size_t i = 0; i < cl.strings.size(); ++i) runner.runString(cl.strings[i], "<string>");
  for (size_t i = 0; i < cl.files.size(); ++i)
    readInput(cl.files[i], i < cl.fileReads.size() ? cl.fileReads[i] : CommandLine::Read::Merge,
              runner, session);
  if (!cl.bgm.empty())  // as Gmsh: after the files, its last view sizes the mesh
    runner.runString(
        fmt::format("Merge \"{}\";\nBackground Mesh View[PostProcessing.NbViews - 1];", cl.bgm),
        "<-bgm>");
  if (cl.combineViews) runner.runString("Combine TimeStepsByViewName;", "<-combine>");
  if (cl.files.empty() && cl.strings.empty() && !isatty(0)) {
    std::string code;
    char buf[65536];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, stdin)) > 0;) code.append(buf, n);
    runner.runString(code, "<stdin>");
  }
}

// What comes after the scripts: -0/-1/-2/-3 and the output file (the session API,
// stdlib/session.h), as gmsh's batch mode does.
// The output file of the batch run: -o, or the first file's name with the format's
// extension.
std::string outputPath(const CommandLine& cl, const stdlib::Session& session) {
  if (!cl.output.empty()) return cl.output;
  const std::string first = cl.files.empty() ? "untitled.geo" : cl.files[0];
  if (cl.meshDim == 0)  // -0: the unrolled model, whatever -format says (as Gmsh)
    return first.substr(0, first.size() - extensionOf(first).size()) + ".geo_unrolled";
  if (isPictureFormat(cl.format))
    return first.substr(0, first.size() - extensionOf(first).size()) + "." + cl.format;
  const std::string out = session.defaultOutputPath(first);
  if (extensionOf(out) != ".unknown") return out;
  return first.substr(0, first.size() - extensionOf(first).size()) + "." + cl.format;
}

// -check's list of the script variables, as Gmsh's PrintParserSymbols: numbers, then
// strings, each by name; a list as `a[] = {..}`, several strings as `t[] = Str({..})`.
std::vector<std::string> variableLines(const stdlib::Session& s) {
  std::map<std::string, const vm::Value*> nums, strs;
  for (size_t i = 0; i < s.vm.globalCount(); ++i) {
    const vm::Global& g = s.vm.global(uint32_t(i));
    if (g.value.isNumeric()) nums[g.name] = &g.value;
    if (g.value.isString()) strs[g.name] = &g.value;
  }
  std::vector<std::string> out;
  for (const auto& [name, v] : nums) {
    if (!v->isNumList()) {
      out.push_back(fmt::format("{} = {:.12g};", name, v->num()));
      continue;
    }
    std::string line = name + "[] = {";
    for (size_t i = 0; i < v->numList().size(); ++i)
      line += fmt::format("{}{:.12g}", i ? ", " : "", v->numList()[i]);
    out.push_back(line + "};");
  }
  for (const auto& [name, v] : strs) {
    const std::vector<std::string> l = v->toStrVector();
    if (l.size() == 1) {
      out.push_back(fmt::format("{} = \"{}\";", name, l[0]));
      continue;
    }
    std::string line = name + "[] = Str({";
    for (size_t i = 0; i < l.size(); ++i) line += fmt::format("{}\"{}\"", i ? ", " : "", l[i]);
    out.push_back(line + "});");
  }
  return out;
}

// -check: the mesh's consistency checks (Session::checkMesh), then the variables on
// standard output.
void runChecks(stdlib::Session& session, Log& log) {
  session.checkMesh();
  for (const std::string& line : variableLines(session)) log.direct(line);
}

int finishBatch(const CommandLine& cl, stdlib::Session& session, Log& log) {
  if (cl.check) {  // errors found make the exit status 1, as gmsh's
    runChecks(session, log);
    return log.errorCount() ? 1 : 0;
  }
  if (cl.exitAfterParse || (cl.meshDim < 0 && !cl.save)) return 0;
  try {
    const std::string out = outputPath(cl, session);
    // -0 writing the model as a script meshes nothing (as Gmsh's -0)
    if (cl.meshDim > 0 || (cl.meshDim == 0 && extensionOf(out) != ".geo_unrolled"))
      session.meshTo(cl.meshDim, cl.meshDim > 0);
    if (cl.refine) session.refineMesh(cl.barycentric);
    // -part N: the number of parts a script may have changed (Mesh.NbPartitions), as gmsh
    const int parts = int(session.options.number("Mesh.NbPartitions"));
    if (cl.partitions > 0 && parts > 1) session.partitionMesh(parts);
    if (isPictureFormat(cl.format))  // -format png: a picture, whatever the -o extension
      stdlib::printPicture(session, out, cl.format);
    else if (stdlib::isPicturePath(out))
      stdlib::printPicture(session, out);
    else
      session.save(out);
  } catch (const ScriptError& e) {
    log.error(e.what());
    return 1;
  }
  return 0;
}

// Whether the interactive session starts after the scripts: -repl, or nothing to run
// while the standard input is a terminal.
bool wantsRepl(const CommandLine& cl) {
  return cl.repl || (cl.files.empty() && cl.strings.empty() && isatty(0));
}

// -help_options: every option with its value, as a script would set it.
int showOptions(const stdlib::Session& s) {
  for (size_t i = 0; i < s.options.size(); ++i) {
    const stdlib::OptionDef& d = s.options.def(int(i));
    if (s.options.isViewOption(int(i))) continue;
    switch (d.type) {
      case stdlib::OptType::Number:
        std::printf("%s = %.16g;\n", d.name, s.options.number(d.name));
        break;
      case stdlib::OptType::String:
        std::printf("%s = \"%s\";\n", d.name, s.options.string(d.name).c_str());
        break;
      default: break;
    }
  }
  return 0;
}

// Runs the command line's scripts against one session; errors stop everything with
// exit status 1 (after the message with its location), Exit with its own status.
int runScripts(const CommandLine& cl, Log& log) {
  stdlib::Session session(log);
  lang::Runner runner(session.vm, log);
  runner.setDataFileHandler([&session](const std::string& path) { session.mergeDataFile(path); });
  try {
    applyCommandLine(cl, session);
    if (cl.dumpBytecode) return dumpBytecode(cl, runner);
    if (cl.showOptions) return showOptions(session);
    // A format geovm does not write is refused before anything runs.
    if (!cl.exitAfterParse && (cl.meshDim >= 0 || cl.save) && !wantsRepl(cl)) {
      const std::string out = outputPath(cl, session);
      if (stdlib::isUnsupportedPicturePath(out)) stdlib::checkPicturePath(out);
      if (!stdlib::isPicturePath(out) && !isPictureFormat(cl.format)) session.checkWritable(out);
    }
    InterruptScope interrupts(session.vm);
    runInputs(cl, runner, session);
  } catch (const ScriptError& e) {
    log.error(e.loc(), e.what());
    if (!wantsRepl(cl)) return 1;
  } catch (const lang::SyntaxErrorReported&) {
    if (!wantsRepl(cl)) return 1;
  } catch (const vm::ScriptExit& e) {
    if (!e.abort) return e.status;
  }
  // After the scripts (even failed ones: their state is there to inspect), the session.
  if (wantsRepl(cl)) return repl::runRepl(session, runner, {repl::defaultHistoryFile(), true});
  if (log.errorCount()) return 1;
  return finishBatch(cl, session, log);
}

// -convert FILES, as gmsh's: each file opened in turn (the model cleared first, the views
// kept), the views it added written to FILE_new in binary POS 1.3 (appended after the
// first), then its mesh, if it has elements, to FILE_new as binary MSH 4.1 (replacing
// the views, as gmsh does). An error stops the file, not the others; the status is 1
// when there was one.
int convertFiles(const CommandLine& cl, Log& log) {
  stdlib::Session session(log);
  lang::Runner runner(session.vm, log);
  runner.setDataFileHandler([&session](const std::string& path) { session.mergeDataFile(path); });
  applyCommandLine(cl, session);
  for (const std::string& f : cl.convertFiles) {
    const std::string out = f + "_new";
    try {
      const int before = session.views.size();
      readInput(f, CommandLine::Read::Open, runner, session);
      for (int j = before; j < session.views.size(); j++)
        stdlib::saveView(session, j, out, 1, j > before);
      if (session.mesh.numElements() > 0) {
        mesh::WriteSettings w = stdlib::writeSettings(session);
        w.format = 1;  // MSH, whatever the name
        w.mshVersion = 4.1;
        w.binary = true;
        session.save(out, w);
      }
    } catch (const ScriptError& e) {
      log.error(e.loc(), e.what());
    } catch (const lang::SyntaxErrorReported&) {
    } catch (const vm::ScriptExit& e) {
      if (e.status != 0) return e.status;
    }
  }
  return log.errorCount() ? 1 : 0;
}

// -check_syntax and -dump_ast: parse every input file and run nothing. Returns 1 if
// any file has a syntax error.
int checkSyntax(const CommandLine& cl, Log& log) {
  int status = 0;
  for (const auto& f : cl.files) {
    if (!lang::isScriptFile(f)) continue;  // a data file (mesh, MSH post format)
    auto program = lang::parseFile(f, log);
    if (!program) {
      status = 1;
      continue;
    }
    if (cl.dumpAst) std::fputs(lang::dumpAst(*program).c_str(), stdout);
  }
  return status;
}

}  // namespace

int runDriver(const CommandLine& cl, Log& log) {
  if (cl.verbosity) log.setVerbosity(*cl.verbosity);
  if (!cl.logFile.empty() && !log.openLogFile(cl.logFile)) {
    log.errorf("Cannot open log file '{}': {}", cl.logFile, std::strerror(errno));
    return 1;
  }
  if (cl.showHelp) {
    std::fputs(usageText().c_str(), stdout);
    return 0;
  }
  if (cl.showVersion) {  // on stderr, as gmsh
    std::fprintf(stderr, "%s\n", GEOVM_GMSH_VERSION);
    return 0;
  }
  if (cl.showInfo) {
    std::printf("Version       : %s (geovm %s)\n", GEOVM_GMSH_VERSION, GEOVM_VERSION);
    std::printf("License       : see the geovm README\n");
    std::printf("Build OS      : Linux64\n");
    std::printf("Build options : 64Bit Eigen Fmt Re2c Lemon TetGen\n");
    return 0;
  }

  for (const auto& f : cl.files)
    if (!checkReadable(f, log)) return 1;
  if (cl.checkSyntax || cl.dumpAst) return checkSyntax(cl, log);

  if (cl.convert) return convertFiles(cl, log);  // no Running/Stopped lines, as gmsh
  if (cl.printPid) {
    std::printf("%d\n", int(getpid()));
    std::fflush(stdout);
  }
  // Gmsh's first and last lines around a run (not around an interactive session).
  const Stopwatch clock;
  if (cl.cpuNotes) log.setResourceNotes(&clock);
  const bool batch = !wantsRepl(cl) && !cl.dumpBytecode && !cl.showOptions;
  if (batch) {
    std::string line;
    for (const auto& a : cl.args) line += (line.empty() ? "" : " ") + a;
    log.infof("Running '{}' [geovm {}, Gmsh {} compatible, 1 node, max. 1 thread]", line,
              GEOVM_VERSION, GEOVM_GMSH_VERSION);
    log.infof("Started on {}", gmshDate());
  }
  for (const auto& w : cl.warnings) log.warning(w);
  int status;
  try {
    status = runScripts(cl, log);
  } catch (const stdlib::NativeTableError& e) {  // from the session's start-up check
    status = stdlib::reportNativeTableError(e, log);
  } catch (const std::bad_alloc&) {  // meshing or saving after the scripts
    log.error(kOutOfMemoryMessage);
    status = 1;
  }
  log.setResourceNotes(nullptr);
  if (batch) log.infof("Stopped on {} (From start: {})", gmshDate(), clock.note());
  return status;
}

}  // namespace geovm
