// Source locations and the error type that carries one: every diagnostic geovm
// prints about a script names the file, the line and the column.
#pragma once
#include <stdexcept>
#include <string>

namespace geovm {

struct SourceLoc {
  std::string file;  // as the user named it (or "<string>", "<stdin>")
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown

  bool known() const { return line > 0; }
};

// "'file.geo', line 12, column 5: " (or less when parts are unknown).
std::string formatLoc(const SourceLoc& loc);

// An error that stops the current script. `what()` is the message without location.
class ScriptError : public std::runtime_error {
 public:
  ScriptError(SourceLoc loc, const std::string& msg)
      : std::runtime_error(msg), loc_(std::move(loc)) {}
  explicit ScriptError(const std::string& msg) : std::runtime_error(msg) {}
  const SourceLoc& loc() const { return loc_; }
  void setLocIfUnknown(const SourceLoc& l) {
    if (!loc_.known()) loc_ = l;
  }

 private:
  SourceLoc loc_;
};

}  // namespace geovm
