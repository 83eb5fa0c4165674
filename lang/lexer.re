// The re2c lexer of the .geo/.pos language (see lexer.h). Comments (C and C++),
// strings ("..." and '...', a backslash keeps the next character from closing the
// string), numbers (1, 1., .5, 1e-3, 2.5E+3), words (looked up in the keyword table)
// and operators. The start of every line is recorded in the LineTable, which gives
// any token's line and column.
#include "lang/lexer.h"

#include <cstddef>
#include <cstring>

#include "common/printable.h"
#include "lang/grammar.h"

namespace geovm::lang {

namespace {

// Writes a token with two 8-byte stores: the parser reads it back as two 8-byte words,
// and a word assembled from smaller stores would stall the load (store forwarding).
inline void setToken(Token& t, const char* p, uint32_t len, uint16_t keyword, char quote) {
  static_assert(offsetof(Token, keyword) == offsetof(Token, len) + 4 &&
                offsetof(Token, quote) == offsetof(Token, len) + 6 && sizeof(Token) == 16);
  uint64_t w = len | uint64_t(keyword) << 32 | uint64_t(uint8_t(quote)) << 48;
  t.p = p;
  std::memcpy(&t.len, &w, sizeof w);
}

}  // namespace

int Lexer::fail(Token& t, const char* at, std::string msg) {
  setToken(t, at, 1, 0, 0);
  error_ = std::move(msg);
  return -1;
}

int Lexer::next(Token& t) {
  const char* YYMARKER = nullptr;
  for (;;) {
    const char* start = cur_;
#define TOK(code)                                      \
  do {                                                 \
    setToken(t, start, uint32_t(cur_ - start), 0, 0); \
    return code;                                       \
  } while (0)
    /*!re2c
      re2c:define:YYCTYPE = "unsigned char";
      re2c:define:YYCURSOR = cur_;
      re2c:define:YYMARKER = YYMARKER;
      re2c:yyfill:enable = 0;

      digit = [0-9];
      exp = [eE] [+-]? digit+;
      number = digit+ | digit+ "." digit* exp? | digit* "." digit+ exp? | digit+ exp;
      word = [a-zA-Z_] [a-zA-Z0-9_]*;

      "\x00" {
        if (cur_ > lim_) { cur_ = lim_; return 0; }
        return fail(t, start, "unexpected character (NUL byte)");
      }
      [ \t\r\f\v]+ { continue; }
      "\n" { newline(cur_ - 1); continue; }
      "//" [^\n\x00]* { continue; }
      "/*" {
        for (;;) {
          if (cur_ >= lim_) return fail(t, start, "unterminated comment");
          if (*cur_ == 0) return fail(t, cur_, "unexpected character (NUL byte)");
          if (*cur_ == '\n') newline(cur_);
          if (cur_[0] == '*' && cur_ + 1 < lim_ && cur_[1] == '/') { cur_ += 2; break; }
          ++cur_;
        }
        continue;
      }
      ["'] {
        char q = start[0];
        for (;;) {
          if (cur_ >= lim_) return fail(t, start, "unterminated string");
          char c = *cur_;
          if (c == q) break;
          if (c == 0) return fail(t, cur_, "unexpected character (NUL byte)");
          if (c == '\\' && cur_ + 1 < lim_) { if (cur_[1] == '\n') newline(cur_ + 1); cur_ += 2; continue; }
          if (c == '\n') newline(cur_);
          ++cur_;
        }
        ++cur_;
        setToken(t, start, uint32_t(cur_ - start), 0, q);
        return TK_STRING;
      }
      number { TOK(TK_NUMBER); }
      word {
        uint32_t len = uint32_t(cur_ - start);
        if (const Keyword* k = findKeyword(std::string_view(start, len))) {
          setToken(t, start, len, uint16_t(k - keywordTable().data() + 1), 0);
          return k->token;
        }
        setToken(t, start, len, 0, 0);
        return TK_IDENT;
      }
      ";" { TOK(TK_SEMI); }
      "," { TOK(TK_COMMA); }
      "(" { TOK(TK_LPAREN); }
      ")" { TOK(TK_RPAREN); }
      "[" { TOK(TK_LBRACKET); }
      "]" { TOK(TK_RBRACKET); }
      "{" { TOK(TK_LBRACE); }
      "}" { TOK(TK_RBRACE); }
      "~{" { TOK(TK_TILDEBRACE); }
      "." { TOK(TK_DOT); }
      ":" | "..." { TOK(TK_COLON); }
      "::" { TOK(TK_SCOPE); }
      "#" { TOK(TK_HASH); }
      "?" { TOK(TK_QUESTION); }
      "=" { TOK(TK_ASSIGN); }
      "+=" { TOK(TK_PLUSASSIGN); }
      "-=" { TOK(TK_MINUSASSIGN); }
      "*=" { TOK(TK_TIMESASSIGN); }
      "/=" { TOK(TK_DIVASSIGN); }
      "++" { TOK(TK_PLUSPLUS); }
      "--" { TOK(TK_MINUSMINUS); }
      "+" { TOK(TK_PLUS); }
      "-" { TOK(TK_MINUS); }
      "*" { TOK(TK_TIMES); }
      "/" { TOK(TK_DIVIDE); }
      "%" { TOK(TK_MOD); }
      "^" { TOK(TK_POW); }
      "!" { TOK(TK_NOT); }
      "&&" { TOK(TK_AND); }
      "||" { TOK(TK_OR); }
      "==" { TOK(TK_EQ); }
      "!=" { TOK(TK_NE); }
      "<" { TOK(TK_LT); }
      ">" { TOK(TK_GT); }
      "<=" { TOK(TK_LE); }
      ">=" { TOK(TK_GE); }
      ">>" { TOK(TK_GTGT); }
      "<<" { TOK(TK_LTLT); }
      "|" { TOK(TK_PIPE); }
      "&" { TOK(TK_AMP); }
      * {
        return fail(t, start, "unexpected character '" + printable(std::string_view(start, 1)) + "'");
      }
    */
#undef TOK
  }
}

}  // namespace geovm::lang
