#include "unison/protocol/sexpr.hpp"

#include <gtest/gtest.h>

#include "unison/protocol/number.hpp"

namespace unison::protocol {
namespace {

TEST(Lexer, TokensWithOffsets) {
  Lexer lex("(see 12 ((p \"HELIOS B\" 3) 1.5 -20))");
  std::vector<Token> toks;
  for (Token t = lex.next(); t.kind != TokenKind::End; t = lex.next()) toks.push_back(t);
  ASSERT_EQ(toks.size(), 13u);
  EXPECT_EQ(toks[0].kind, TokenKind::Open);
  EXPECT_EQ(toks[1].text, "see");
  EXPECT_EQ(toks[1].offset, 1u);
  EXPECT_EQ(toks[6].kind, TokenKind::String);
  EXPECT_EQ(toks[6].text, "HELIOS B");
  EXPECT_EQ(toks[6].offset, 12u);
}

TEST(Lexer, StopsAtNul) {
  const std::string s("(think)\0\0garbage", 16);
  SExprTree t;
  ASSERT_TRUE(t.parse(s));
  EXPECT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].head(), "think");
}

TEST(SExprTree, Errors) {
  EXPECT_EQ(parse_sexpr("(a b))").error().message, "unexpected ')' at offset 5");
  EXPECT_EQ(parse_sexpr("(say \"abc").error().message, "unterminated string at offset 5");
  EXPECT_EQ(parse_sexpr("((a)(b").error().message,
            "unbalanced: 2 '(' not closed at end (first open at offset 0)");
  std::string deep(200, '(');
  EXPECT_FALSE(parse_sexpr(deep));
}

TEST(SExprTree, TreeNavigation) {
  auto t = parse_sexpr("(turn 0)(dash 100 -20.5)(done)");
  ASSERT_TRUE(t);
  ASSERT_EQ(t->size(), 3u);
  EXPECT_EQ((*t)[1].head(), "dash");
  EXPECT_EQ((*t)[1][2].as_double(), -20.5);
  EXPECT_EQ((*t)[1].source(), "(dash 100 -20.5)");
  EXPECT_EQ((*t)[2].size(), 1u);
}

TEST(Numbers, ParseExactly) {
  EXPECT_EQ(parse_double("0.0008"), 0.0008);
  EXPECT_EQ(parse_double("-1.01894e-59"), -1.01894e-59);
  EXPECT_EQ(parse_double("125.096"), 125.096);
  EXPECT_EQ(parse_double("1797142896"), 1797142896.0);
  EXPECT_FALSE(parse_double("1.2.3"));
  EXPECT_FALSE(parse_double("abc"));
  EXPECT_FALSE(parse_double(""));
  EXPECT_FALSE(parse_double("-"));
  EXPECT_EQ(parse_int("-17"), -17);
  EXPECT_FALSE(parse_int("1.5"));
}

TEST(Numbers, FormatLikeOstream) {
  EXPECT_EQ(format_number(0.0008), "0.0008");
  EXPECT_EQ(format_number(1e-5), "1e-05");
  EXPECT_EQ(format_number(130600), "130600");
  EXPECT_EQ(format_number(1234567), "1.23457e+06");
  EXPECT_EQ(format_number(125.0963), "125.096");
  EXPECT_EQ(format_number(-0.0), "-0");
  EXPECT_EQ(format_number(49.4), "49.4");
  EXPECT_EQ(format_number(-1.01894e-59), "-1.01894e-59");
  EXPECT_EQ(format_number(1797142896.0), "1.79714e+09");
}

}  // namespace
}  // namespace unison::protocol
