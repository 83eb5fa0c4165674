// The logger: one object, owned by the session and passed explicitly, that prints
// Gmsh-style messages ("Info    : ", "Warning : ", "Error   : ") filtered by the
// verbosity level (General.Verbosity, -v), bare Printf output, and counts errors.
#pragma once
#include <fmt/format.h>

#include <cstdio>
#include <functional>
#include <string>
#include <string_view>

#include "common/source_loc.h"
#include "common/stopwatch.h"

namespace geovm {

// Gmsh's verbosity scale: a message is printed when verbosity >= its level.
enum class LogLevel { Error = 1, Warning = 2, Direct = 3, Info = 4, Status = 5, Debug = 99 };

class Log {
 public:
  // Where a finished line goes; tests capture lines with this. `isErr` selects
  // stderr (warnings, errors) or stdout (everything else).
  using Sink = std::function<void(std::string_view line, bool isErr)>;

  Log();
  ~Log();
  Log(const Log&) = delete;
  Log& operator=(const Log&) = delete;

  void setVerbosity(int v) { verbosity_ = v; }
  int verbosity() const { return verbosity_; }
  void setSink(Sink s) { sink_ = std::move(s); }
  // -cpu: every Info line ends with the time since `clock` started and the memory used,
  // as Gmsh's ("(Wall 0.1s, CPU 0.1s, Mem 12.5Mb)"); null: no notes.
  void setResourceNotes(const Stopwatch* clock) { notes_ = clock; }
  // Copy every message to this file as well (-log FILE). Returns false if it cannot be opened.
  bool openLogFile(const std::string& path);

  void error(std::string_view msg);
  void error(const SourceLoc& loc, std::string_view msg);
  void warning(std::string_view msg);
  void warning(const SourceLoc& loc, std::string_view msg);
  void info(std::string_view msg);
  void debug(std::string_view msg);
  // Printf output: printed bare on stdout (a newline is added).
  void direct(std::string_view text);
  // A prompt without a newline (GetValue, GetStringValue): as with Gmsh's printf, it
  // begins the next line written to stdout (or is written alone when the log ends).
  void prompt(std::string_view text) { prompt_ += text; }

  template <class... A>
  void errorf(fmt::format_string<A...> f, A&&... a) {
    error(fmt::format(f, std::forward<A>(a)...));
  }
  template <class... A>
  void warningf(fmt::format_string<A...> f, A&&... a) {
    warning(fmt::format(f, std::forward<A>(a)...));
  }
  template <class... A>
  void infof(fmt::format_string<A...> f, A&&... a) {
    if (verbosity_ >= int(LogLevel::Info)) info(fmt::format(f, std::forward<A>(a)...));
  }

  int errorCount() const { return errors_; }
  int warningCount() const { return warnings_; }
  void resetCounts() { errors_ = warnings_ = 0; }

 private:
  void emit(LogLevel level, std::string_view prefix, std::string_view msg);

  int verbosity_ = 5;
  int errors_ = 0;
  int warnings_ = 0;
  Sink sink_;
  std::FILE* logFile_ = nullptr;
  std::string prompt_;
  const Stopwatch* notes_ = nullptr;
};

}  // namespace geovm
