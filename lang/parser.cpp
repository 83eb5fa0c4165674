// The front end's driver (see parser.h): reads the file, runs the lexer, feeds the
// tokens to the lemon parser and reports the first syntax error with its line, column,
// source line and caret. Two small lexical decisions live here rather than in the
// grammar (see lang/AST.md): ONELAB option names after top-level commas inside
// DefineConstant/DefineNumber/DefineString/Struct brackets become OPTNAME tokens, and
// the opening For/If/Macro keywords are tracked so an unexpected end of file is
// reported at the unclosed block's opening line.
#include "lang/parser.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/printable.h"
#include "lang/ast_builder.h"
#include "lang/grammar.h"
#include "lang/lexer.h"
#include "lang/view_body.h"

// The lemon parser's entry points (generated into grammar.c++ without a header).
void* geoParseAlloc(void* (*mallocProc)(size_t), geovm::lang::AstBuilder* ps);
void geoParseFree(void* p, void (*freeProc)(void*));
void geoParse(void* p, int major, geovm::lang::Token minor);

namespace geovm::lang {
namespace {

// Tracks where the word after a comma is a ONELAB option name (see the file comment).
class OptionNames {
 public:
  // Returns the token code to give the parser for `code`.
  int filter(int code, const Token& t) {
    // Fast path: outside any ONELAB context only the opening keywords matter.
    if (contexts_.empty() && pending_ == kNone) {
      if (code != TK_DEFINECONSTANT && code != TK_UNDEFINECONSTANT && code != TK_DEFINENUMBER &&
          code != TK_DEFINESTRING && code != TK_STRUCT)
        return code;
      delims_.clear();
    }
    bool word = code != TK_STRING && code != TK_NUMBER && t.len > 0 &&
                (std::isalpha(static_cast<unsigned char>(t.p[0])) || t.p[0] == '_');
    int out = nextIsOption_ && word ? TK_OPTNAME : code;
    nextIsOption_ = false;
    switch (code) {
      case TK_DEFINECONSTANT:
      case TK_UNDEFINECONSTANT: pending_ = kDefineConstant; break;
      case TK_DEFINENUMBER:
      case TK_DEFINESTRING: pending_ = kDefineNumber; break;
      case TK_STRUCT: pending_ = kStruct; break;
      case TK_LBRACKET:
        if (pending_) {
          contexts_.push_back({pending_, delims_.size()});
          nextIsOption_ = pending_ == kStruct;
          pending_ = kNone;
        }
        delims_.push_back('[');
        break;
      case TK_LPAREN: delims_.push_back('('); break;
      case TK_LBRACE: delims_.push_back('{'); break;
      case TK_RPAREN:
      case TK_RBRACKET:
      case TK_RBRACE:
        if (!delims_.empty()) delims_.pop_back();
        if (!contexts_.empty() && delims_.size() == contexts_.back().depth) contexts_.pop_back();
        break;
      case TK_COMMA:
        if (!contexts_.empty()) {
          const Context& c = contexts_.back();
          size_t rel = delims_.size() - c.depth;
          if (c.kind == kDefineConstant)
            nextIsOption_ = rel == 2 && delims_.back() == '{';
          else
            nextIsOption_ = rel == 1;
        }
        break;
      default: break;
    }
    return out;
  }

 private:
  enum Kind { kNone, kDefineConstant, kDefineNumber, kStruct };
  struct Context {
    Kind kind;
    size_t depth;  // number of open delimiters before the context's '['
  };
  Kind pending_ = kNone;
  bool nextIsOption_ = false;
  std::vector<char> delims_;
  std::vector<Context> contexts_;
};

// The text of the line holding offset `off`, from `lineStart` on.
std::string_view sourceLine(const Program& p, uint32_t lineStart) {
  const char* b = p.source.data() + lineStart;
  const char* e = p.source.data() + p.source.size() - 1;  // without the NUL
  const char* s = b;
  while (b < e && *b != '\n' && *b != '\r') ++b;
  return {s, size_t(b - s)};
}

// Logs "Error   : 'file', line L, column C: msg", the source line and a caret, for the
// text at `at` (a position already lexed, or the end of the buffer). A long line is cut
// to kExcerpt bytes around the column, and bytes that are not printable are escaped
// (a binary file read as a script shows as \x00..., never raw).
void reportError(const Program& p, const char* at, const std::string& msg, Log& log) {
  constexpr uint32_t kExcerpt = 120;
  uint32_t line, col;
  p.lines.locate(uint32_t(at - p.source.data()), line, col);
  uint32_t lineStart = uint32_t(at - p.source.data()) - (col - 1);
  std::string_view src = sourceLine(p, lineStart);
  size_t from = col > kExcerpt / 2 ? col - 1 - kExcerpt / 2 : 0;
  if (from > src.size()) from = src.size();
  std::string before = printable(src.substr(from, col - 1 - from));
  std::string text = msg + "\n" + (from > 0 ? "..." : "") + before;
  text += printable(src.substr(col - 1 < src.size() ? col - 1 : src.size(), kExcerpt / 2));
  if (col - 1 + kExcerpt / 2 < src.size()) text += "...";
  text += "\n";
  if (from > 0) text += "   ";
  for (char c : before) text += c == '\t' ? '\t' : ' ';
  text += "^";
  log.error(SourceLoc{p.file, int(line), int(col)}, text);
}

// "syntax error near 'TOKEN'" at the token.
void reportNear(const Program& p, const Token& t, Log& log) {
  std::string near(t.raw());
  if (near.size() > 40) near = near.substr(0, 40) + "...";
  reportError(p, t.p, "syntax error near '" + near + "'", log);
}

// The parser's stack is full (%stack_overflow in lang/grammar.y, %stack_size entries):
// reported at the token that did not fit, the same on every run.
void reportTooDeep(const Program& p, const Token& t, Log& log) {
  reportError(p, t.p,
              "nesting too deep: too many open parentheses, braces, blocks or operators "
              "waiting for their right operand",
              log);
}

const char* blockName(int code) {
  switch (code) {
    case TK_FOR: return "For";
    case TK_IF: return "If";
    default: return "Macro";
  }
}

bool closes(int open, int close) {
  return (open == TK_FOR && close == TK_ENDFOR) || (open == TK_IF && close == TK_ENDIF) ||
         (open == TK_MACRO && close == TK_RETURN);
}

// Finds the opening brace of a view definition's body (`View "name" {`, `View
// Sprintf(..) {`) in the token stream, so the driver can try to hand the body over as
// plain data (lang/view_body.h). `View[..]`, `View.X` and commands naming a view are
// not definitions.
class ViewBodies {
 public:
  // True when `code` is the '{' that opens a view body.
  bool opens(int code) {
    switch (state_) {
      case kIdle:
        if (code == TK_VIEW) state_ = kAfterView;
        return false;
      case kAfterView:
        state_ = code == TK_LBRACKET || code == TK_DOT || code == TK_SEMI ? kIdle : kName;
        depth_ = 0;
        return state_ == kName && code == TK_LBRACE;  // never: a name comes first
      case kName:
        if (code == TK_LPAREN || code == TK_LBRACKET) ++depth_;
        if (code == TK_RPAREN || code == TK_RBRACKET) --depth_;
        if (code == TK_SEMI || code == TK_ASSIGN || code == TK_VIEW)
          state_ = code == TK_VIEW ? kAfterView : kIdle;
        if (code == TK_LBRACE && depth_ == 0) {
          state_ = kIdle;
          return true;
        }
        return false;
    }
    return false;
  }

 private:
  enum State { kIdle, kAfterView, kName };
  State state_ = kIdle;
  int depth_ = 0;
};

// Runs the lexer and the parser over prog->source. Returns false after logging the
// first error.
bool runParser(Program* prog, Log& log, bool* incomplete) {
  if (incomplete) *incomplete = false;
  // About a quarter of the text's size for the first blocks (a tree takes a few bytes
  // per byte of text), one line start per 24 bytes.
  prog->arena.expect(prog->source.size() / 4);
  prog->lines.starts.reserve(prog->source.size() / 24 + 16);
  AstBuilder ps(prog);
  Lexer lex(prog->source.data(), prog->source.size() - 1, prog->lines);
  void* parser = geoParseAlloc(std::malloc, &ps);
  OptionNames options;
  ViewBodies views;
  struct Open {
    int code;
    const char* at;
    std::string_view spelling;
  };
  std::vector<Open> open;
  Token t{};
  bool ok = true;
  for (;;) {
    int code = lex.next(t);
    if (code < 0) {
      if (incomplete)
        *incomplete = lex.error() == "unterminated string" || lex.error() == "unterminated comment";
      reportError(*prog, t.p, lex.error(), log);
      ok = false;
      break;
    }
    if (code == 0) {
      t = Token{};
      t.p = prog->source.data() + prog->source.size() - 1;
      geoParse(parser, 0, t);
      if (ps.failed && ps.tooDeep) {
        reportTooDeep(*prog, t, log);
        ok = false;
      } else if (ps.failed) {
        if (ps.errMajor == AstBuilder::kBuilderError)
          reportNear(*prog, ps.errTok, log);
        else if (!open.empty())
          reportError(*prog, open.back().at,
                      std::string("unclosed ") + std::string(open.back().spelling), log);
        else
          reportError(*prog, t.p, "unexpected end of file", log);
        if (incomplete) *incomplete = ps.errMajor != AstBuilder::kBuilderError;
        ok = false;
      }
      break;
    }
    code = options.filter(code, t);
    if (code == TK_FOR || code == TK_IF || code == TK_MACRO)
      open.push_back({code, t.p, code == TK_MACRO ? t.view() : blockName(code)});
    else if (!open.empty() && closes(open.back().code, code))
      open.pop_back();
    geoParse(parser, code, t);
    if (!ps.failed && views.opens(code)) {
      const char* begin = t.p + 1;
      const char* lim = prog->source.data() + prog->source.size() - 1;
      const char* end = scanPlainViewBody(begin, lim);
      if (end && end > begin) {
        Token body{};
        body.p = begin;
        body.len = uint32_t(end - begin);
        lex.resumeAt(end);
        geoParse(parser, TK_VIEWDATA, body);
      }
    }
    if (ps.failed && ps.tooDeep) {  // reported at the token that did not fit
      reportTooDeep(*prog, t, log);
      ok = false;
      break;
    }
    if (ps.failed) {
      // A closing keyword that does not close the innermost open block: report the
      // block left open, at its opening line.
      bool closing = code == TK_ENDFOR || code == TK_ENDIF || code == TK_RETURN;
      if (ps.errMajor == code && closing && !open.empty() && !closes(open.back().code, code))
        reportError(*prog, open.back().at,
                    std::string("unclosed ") + std::string(open.back().spelling), log);
      else
        reportNear(*prog, ps.errTok, log);
      ok = false;
      break;
    }
  }
  geoParseFree(parser, std::free);
  return ok;
}

}  // namespace

bool isScriptFile(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return true;  // let parseFile report it
  int c;
  while ((c = std::fgetc(f)) != EOF && std::isspace(c)) {
  }
  std::fclose(f);
  return c != '$';
}

std::unique_ptr<Program> parseString(std::string_view text, const std::string& name, Log& log,
                                     bool* incomplete) {
  auto prog = std::make_unique<Program>();
  prog->file = name;
  prog->source.assign(text);
  if (!runParser(prog.get(), log, incomplete)) return nullptr;
  return prog;
}

std::unique_ptr<Program> parseFile(const std::string& path, Log& log) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) {
    log.errorf("Cannot open file '{}'", path);
    return nullptr;
  }
  auto prog = std::make_unique<Program>();
  prog->file = path;
  std::string why;
  bool ok = prog->source.read(fd, &why);
  ::close(fd);
  if (!ok) {
    log.errorf("Cannot read file '{}': {}", path, why);
    return nullptr;
  }
  prog->onDisk = true;
  prog->fileSize = prog->source.size() - 1;
  if (!runParser(prog.get(), log, nullptr)) return nullptr;
  return prog;
}

}  // namespace geovm::lang
