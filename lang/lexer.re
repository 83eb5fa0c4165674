// The re2c lexer of the .geo/.pos language (see lexer.h). Comments (C and C++),
// strings ("..." and '...', a backslash keeps the next character from closing the
// string), numbers (1, 1., .5, 1e-3, 2.5E+3), words (looked up in the keyword table)
// and operators. Lines and columns are tracked for every token.
#include "lang/lexer.h"

#include "lang/grammar.h"

namespace geovm::lang {

void Lexer::countNewlines(const char* from, const char* to) {
  for (const char* q = from; q < to; ++q)
    if (*q == '\n') newline(q);
}

int Lexer::fail(Token& t, const char* at, std::string msg) {
  t.p = at;
  t.len = 1;
  t.text = at;
  t.textLen = 1;
  error_ = std::move(msg);
  return -1;
}

void Lexer::endPosition(uint32_t& line, uint32_t& col) const {
  line = line_;
  col = uint32_t(lim_ - lineStart_) + 1;
}

int Lexer::next(Token& t) {
  const char* YYMARKER = nullptr;
  for (;;) {
    const char* start = cur_;
    t.p = start;
    t.line = line_;
    t.col = uint32_t(start - lineStart_) + 1;
    t.singleQuoted = false;
#define TOK(code)                                     \
  do {                                                \
    t.len = uint32_t(cur_ - start);                   \
    t.text = t.canon = start;                         \
    t.textLen = t.canonLen = t.len;                   \
    return code;                                      \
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
          if (*cur_ == '\n') newline(cur_);
          if (cur_[0] == '*' && cur_ + 1 < lim_ && cur_[1] == '/') { cur_ += 2; break; }
          ++cur_;
        }
        continue;
      }
      ["'] {
        char q = start[0];
        uint32_t line0 = line_, col0 = t.col;
        const char* ls0 = lineStart_;
        for (;;) {
          if (cur_ >= lim_) {
            line_ = line0; lineStart_ = ls0;
            t.line = line0; t.col = col0;
            return fail(t, start, "unterminated string");
          }
          char c = *cur_;
          if (c == q) break;
          if (c == '\\' && cur_ + 1 < lim_) { if (cur_[1] == '\n') newline(cur_ + 1); cur_ += 2; continue; }
          if (c == '\n') newline(cur_);
          ++cur_;
        }
        ++cur_;
        t.len = uint32_t(cur_ - start);
        t.text = t.canon = start + 1;
        t.textLen = t.canonLen = t.len - 2;
        t.singleQuoted = q == '\'';
        return TK_STRING;
      }
      number { TOK(TK_NUMBER); }
      word {
        t.len = uint32_t(cur_ - start);
        t.text = start;
        t.textLen = t.len;
        if (const Keyword* k = findKeyword(std::string_view(start, t.len))) {
          t.canon = k->canonical;
          t.canonLen = uint32_t(std::char_traits<char>::length(k->canonical));
          return k->token;
        }
        t.canon = start;
        t.canonLen = t.len;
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
      * {
        t.len = 1;
        t.text = t.canon = start;
        t.textLen = t.canonLen = 1;
        return fail(t, start, std::string("unexpected character '") + std::string(start, 1) + "'");
      }
    */
#undef TOK
  }
}

}  // namespace geovm::lang
