// The interactive session (REPL): reads statements at a prompt with line editing and
// history, runs each input against the same session (VM, options, model, mesh), prints
// the value of a bare expression, continues unfinished blocks on a "..." prompt, and
// keeps going after errors. Dot-commands (.help, .vars, .options, ...) inspect and
// drive the session.
#pragma once
#include <string>

#include "lang/runner.h"
#include "stdlib/session.h"

namespace geovm::repl {

struct ReplConfig {
  std::string historyFile;  // empty: no persistent history
  bool banner = true;       // print the greeting line
};

// The history file of the user: $HOME/.geovm_history (empty without HOME).
std::string defaultHistoryFile();

// Runs the session until .quit or end of input; returns the exit status (that of
// `Exit n;` if the user ran one, else 0).
int runRepl(stdlib::Session& session, lang::Runner& runner, const ReplConfig& config);

// How a piece of input reads (exposed for the tests).
enum class InputKind {
  Statements,  // complete statements: run them
  Expression,  // a bare expression: print its value
  Incomplete,  // an unfinished statement or block: read more lines
  Error,       // a syntax error that more lines cannot fix
};
InputKind classifyInput(const std::string& text);

// The REPL's rendering of a value: 3, {1, 2, 3}, "text", {"a", "b"}.
std::string formatValue(const vm::Value& v);

}  // namespace geovm::repl
