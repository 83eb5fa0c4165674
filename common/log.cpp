// Implementation of the logger (see log.h).
#include "common/log.h"

#include <sys/resource.h>

#include <cstdio>

namespace geovm {

std::string formatLoc(const SourceLoc& loc) {
  std::string s;
  if (!loc.file.empty()) s += fmt::format("'{}'", loc.file);
  if (loc.line > 0) s += fmt::format("{}line {}", s.empty() ? "" : ", ", loc.line);
  if (loc.line > 0 && loc.column > 0) s += fmt::format(", column {}", loc.column);
  if (!s.empty()) s += ": ";
  return s;
}

Log::Log() = default;

Log::~Log() {
  if (!prompt_.empty()) {
    std::fwrite(prompt_.data(), 1, prompt_.size(), stdout);
    std::fflush(stdout);
  }
  if (logFile_) std::fclose(logFile_);
}

bool Log::openLogFile(const std::string& path) {
  if (logFile_) std::fclose(logFile_);
  logFile_ = std::fopen(path.c_str(), "w");
  return logFile_ != nullptr;
}

// A line of the -log file, as Gmsh writes its log: the level's short name ("Info: ",
// "Warning: ", "Error: ", "Debug: ", "Direct: ") and the message without the progress
// meter's "[ 40%] " (Gmsh shows it on the terminal only).
static void writeLogFileLine(std::FILE* f, LogLevel level, std::string_view msg) {
  const char* name = level == LogLevel::Error     ? "Error: "
                     : level == LogLevel::Warning ? "Warning: "
                     : level == LogLevel::Debug   ? "Debug: "
                     : level == LogLevel::Direct  ? "Direct: "
                                                  : "Info: ";
  if (level == LogLevel::Info && msg.size() >= 7 && msg[0] == '[' && msg.substr(4, 3) == "%] ")
    msg.remove_prefix(7);
  std::fputs(name, f);
  std::fwrite(msg.data(), 1, msg.size(), f);
  std::fputc('\n', f);
  std::fflush(f);
}

void Log::emit(LogLevel level, std::string_view prefix, std::string_view msg) {
  bool isErr = level == LogLevel::Error || level == LogLevel::Warning;
  if (verbosity_ < int(level)) return;
  if (logFile_) writeLogFileLine(logFile_, level, msg);
  std::string line;
  line.reserve(prefix.size() + msg.size());
  line.append(prefix).append(msg);
  if (!isErr && !prompt_.empty()) {
    line.insert(0, prompt_);
    prompt_.clear();
  }
  if (sink_) {
    sink_(line, isErr);
    return;
  }
  if (isErr) {
    std::fflush(stdout);  // keep the order of stdout and stderr lines on a terminal
    std::fwrite(line.data(), 1, line.size(), stderr);
    std::fputc('\n', stderr);
    std::fflush(stderr);
  } else {
    std::fwrite(line.data(), 1, line.size(), stdout);
    std::fputc('\n', stdout);
  }
}

void Log::error(std::string_view msg) {
  ++errors_;
  emit(LogLevel::Error, "Error   : ", msg);
}

void Log::error(const SourceLoc& loc, std::string_view msg) {
  error(formatLoc(loc) + std::string(msg));
}

void Log::warning(std::string_view msg) {
  ++warnings_;
  emit(LogLevel::Warning, "Warning : ", msg);
}

void Log::warning(const SourceLoc& loc, std::string_view msg) {
  warning(formatLoc(loc) + std::string(msg));
}

void Log::info(std::string_view msg) {
  if (!notes_) return emit(LogLevel::Info, "Info    : ", msg);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);  // ru_maxrss in kilobytes
  emit(LogLevel::Info, "Info    : ",
       fmt::format("{} ({}, Mem {:g}Mb)", msg, notes_->note(), double(u.ru_maxrss) / 1024));
}

void Log::debug(std::string_view msg) { emit(LogLevel::Debug, "Debug   : ", msg); }

void Log::direct(std::string_view text) { emit(LogLevel::Direct, "", text); }

}  // namespace geovm
