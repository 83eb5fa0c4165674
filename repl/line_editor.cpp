// Implementation of the line editor over libedit (see line_editor.h).
#include "repl/line_editor.h"

#include <editline/readline.h>

#include <cstdlib>
#include <cstring>

namespace geovm::repl {
namespace {
// libedit calls completion functions without a context pointer: the active editor.
LineEditor* active = nullptr;
}  // namespace

LineEditor::LineEditor(std::string historyFile) : historyFile_(std::move(historyFile)) {
  active = this;
  rl_readline_name = "geovm";
  rl_attempted_completion_function = &LineEditor::complete;
  // Words break at spaces and the language's punctuation, not at '.' (option names:
  // Mesh.Algorithm) nor '/' (file names).
  static char breaks[] = " \t\n\"'(){}[],;=+-*^%<>!&|:#";
  rl_completer_word_break_characters = breaks;
  using_history();
  if (!historyFile_.empty()) read_history(historyFile_.c_str());
}

LineEditor::~LineEditor() {
  save();
  if (active == this) {
    active = nullptr;
    rl_attempted_completion_function = nullptr;
  }
}

std::optional<std::string> LineEditor::readLine(const std::string& prompt) {
  char* line = readline(prompt.c_str());
  if (!line) return std::nullopt;
  std::string s(line);
  std::free(line);
  return s;
}

void LineEditor::addHistory(const std::string& entry) {
  if (entry.find_first_not_of(" \t\n") == std::string::npos) return;
  add_history(entry.c_str());
}

void LineEditor::save() {
  if (!historyFile_.empty()) write_history(historyFile_.c_str());
}

// libedit's completion entry: collect the candidates once, then hand them out.
char** LineEditor::complete(const char* text, int start, int end) {
  rl_attempted_completion_over = 1;  // no fallback to file names outside our completer
  if (!active || !active->completer_) return nullptr;
  std::string_view line(rl_line_buffer ? rl_line_buffer : "");
  std::string_view word(text);
  active->matches_ = active->completer_(line.substr(0, size_t(end)), size_t(start), word);
  if (active->matches_.empty()) return nullptr;
  // Option names and file names go on after completion: no space after a '.' or '/'.
  const std::string& only = active->matches_.front();
  rl_completion_append_character =
      (active->matches_.size() == 1 && !only.empty() && (only.back() == '/' || only.back() == '.'))
          ? '\0'
          : ' ';
  return rl_completion_matches(text, &LineEditor::nextMatch);
}

char* LineEditor::nextMatch(const char* /*text*/, int state) {
  if (!active) return nullptr;
  if (state == 0) active->next_ = 0;  // libedit's generator protocol: state 0 restarts
  if (active->next_ >= active->matches_.size()) return nullptr;
  return strdup(active->matches_[active->next_++].c_str());
}

}  // namespace geovm::repl
