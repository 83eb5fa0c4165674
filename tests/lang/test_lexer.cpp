// Lexer tests: number forms, comments, strings with escapes, keywords (table order,
// canonical spellings), operators, and the line and column of every token.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lang/grammar.h"
#include "lang/lexer.h"

using namespace geovm::lang;

namespace {

struct Lexed {
  int code;
  std::string text;
  uint32_t line, col;
};

std::vector<Lexed> lexAll(const std::string& src, std::string* error = nullptr) {
  LineTable lines;
  Lexer lx(src.c_str(), src.size(), lines);
  std::vector<Lexed> out;
  Token t{};
  for (;;) {
    int c = lx.next(t);
    uint32_t line = 0, col = 0;
    if (c != 0) lx.locate(t.p, line, col);
    if (c < 0) {
      if (error) *error = lx.error() + " at " + std::to_string(line) + ":" + std::to_string(col);
      break;
    }
    if (c == 0) break;
    out.push_back({c, std::string(t.view()), line, col});
  }
  return out;
}

}  // namespace

TEST(Lexer, NumberForms) {
  auto t = lexAll("1 1. .5 1e-3 2.5E+3 10e2 0.25");
  ASSERT_EQ(t.size(), 7u);
  for (const auto& x : t) EXPECT_EQ(x.code, TK_NUMBER) << x.text;
  EXPECT_EQ(t[1].text, "1.");
  EXPECT_EQ(t[2].text, ".5");
  EXPECT_EQ(t[3].text, "1e-3");
  EXPECT_EQ(t[4].text, "2.5E+3");
}

TEST(Lexer, CommentsAreSkippedAndLinesCounted) {
  auto t = lexAll("a /* x\n y */ b // c\n  d");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].text, "a");
  EXPECT_EQ(t[1].text, "b");
  EXPECT_EQ(t[1].line, 2u);
  EXPECT_EQ(t[1].col, 7u);
  EXPECT_EQ(t[2].text, "d");
  EXPECT_EQ(t[2].line, 3u);
  EXPECT_EQ(t[2].col, 3u);
}

TEST(Lexer, StringsKeepTheirTextAndEscapes) {
  auto t = lexAll(R"("a\"b" 'c' "x\ny")");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].code, TK_STRING);
  EXPECT_EQ(t[0].text, R"(a\"b)");
  EXPECT_EQ(t[1].text, "c");
  EXPECT_EQ(t[2].text, R"(x\ny)");
}

TEST(Lexer, UnterminatedStringAndComment) {
  std::string err;
  lexAll("x = 1;\ny = \"abc\n", &err);
  EXPECT_EQ(err, "unterminated string at 2:5");
  lexAll("x /* never\nclosed", &err);
  EXPECT_EQ(err, "unterminated comment at 1:3");
}

TEST(Lexer, Operators) {
  auto t = lexAll("+= -= *= /= ++ -- ^ % && || ! ? : == != <= >= < > >> ~{ :: ... #");
  std::vector<int> want = {TK_PLUSASSIGN, TK_MINUSASSIGN, TK_TIMESASSIGN, TK_DIVASSIGN, TK_PLUSPLUS,
                           TK_MINUSMINUS, TK_POW,         TK_MOD,         TK_AND,       TK_OR,
                           TK_NOT,        TK_QUESTION,    TK_COLON,       TK_EQ,        TK_NE,
                           TK_LE,         TK_GE,          TK_LT,          TK_GT,        TK_GTGT,
                           TK_TILDEBRACE, TK_SCOPE,       TK_COLON,       TK_HASH};
  ASSERT_EQ(t.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(t[i].code, want[i]) << t[i].text;
}

TEST(Lexer, KeywordsAreCaseSensitive) {
  auto t = lexAll("Point point Line Loop newll For EndFor Sin");
  EXPECT_EQ(t[0].code, TK_ENT);
  EXPECT_EQ(t[1].code, TK_IDENT);
  EXPECT_EQ(t[2].code, TK_ENT);
  EXPECT_EQ(t[3].code, TK_LOOP);
  EXPECT_EQ(t[4].code, TK_IDENT);  // predefined names are identifiers
  EXPECT_EQ(t[5].code, TK_FOR);
  EXPECT_EQ(t[6].code, TK_ENDFOR);
  EXPECT_EQ(t[7].code, TK_FUNC);
}

TEST(Lexer, KeywordTableIsSortedAndCanonical) {
  auto table = keywordTable();
  ASSERT_GT(table.size(), 200u);
  for (size_t i = 1; i < table.size(); ++i)
    EXPECT_LT(std::string_view(table[i - 1].spelling), std::string_view(table[i].spelling));
  for (const auto& k : table) EXPECT_EQ(findKeyword(k.spelling), &k);
  EXPECT_STREQ(findKeyword("Line")->canonical, "Curve");
  EXPECT_STREQ(findKeyword("Ellipsis")->canonical, "Ellipse");
  EXPECT_EQ(findKeyword("Lines"), nullptr);
}

TEST(Lexer, UnexpectedCharacter) {
  std::string err;
  lexAll("x = 1;\n  y = $;", &err);
  EXPECT_EQ(err, "unexpected character '$' at 2:7");
}
