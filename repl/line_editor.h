// Line editing for the interactive session: a thin wrapper over libedit's readline
// interface (prompt, editing keys, persistent history in a file, tab completion).
// libedit keeps its state in C globals; at most one LineEditor exists at a time and
// the completion callback reaches it through the one pointer libedit allows.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace geovm::repl {

class LineEditor {
 public:
  // Candidates for the word being completed. `line` is the whole input line, `start`
  // the offset where the word begins (`word` = line.substr(start, cursor - start)).
  using Completer = std::function<std::vector<std::string>(std::string_view line, size_t start,
                                                           std::string_view word)>;

  // `historyFile` is read now and written by save() (empty: no history file).
  explicit LineEditor(std::string historyFile);
  ~LineEditor();
  LineEditor(const LineEditor&) = delete;
  LineEditor& operator=(const LineEditor&) = delete;

  // Reads one line; nullopt at end of input (Ctrl-D on an empty line).
  std::optional<std::string> readLine(const std::string& prompt);
  void addHistory(const std::string& entry);
  void setCompleter(Completer c) { completer_ = std::move(c); }
  // Writes the history file.
  void save();

 private:
  static char** complete(const char* text, int start, int end);
  static char* nextMatch(const char* text, int state);

  std::string historyFile_;
  Completer completer_;
  std::vector<std::string> matches_;
  size_t next_ = 0;
};

}  // namespace geovm::repl
