// Tokens, locations and comments of the shared lexer.
#include "expr/lexer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace cuik {
namespace {

std::vector<Token> LexAll(std::string_view text) {
  Lexer lexer(text, "f");
  std::vector<Token> out;
  for (Token t = lexer.Next(); t.kind != TokenKind::kEnd; t = lexer.Next()) out.push_back(t);
  return out;
}

TEST(Lexer, NumbersIdentifiersAndSymbolsWithLocations) {
  const auto t = LexAll("x1_a := .5 + 2.5e-3*1E2\n  <= >= == != < > ^-1 ^-12 ~");
  ASSERT_EQ(t.size(), 18u);
  EXPECT_EQ(t[0].kind, TokenKind::kIdentifier);
  EXPECT_EQ(t[0].text, "x1_a");
  EXPECT_TRUE(t[1].Is(":="));
  EXPECT_EQ(t[1].column, 6);
  EXPECT_EQ(t[2].kind, TokenKind::kNumber);
  EXPECT_EQ(t[2].number, 0.5);
  EXPECT_EQ(t[4].number, 2.5e-3);
  EXPECT_EQ(t[6].number, 100.0);
  EXPECT_TRUE(t[7].Is("<="));
  EXPECT_EQ(t[7].line, 2);
  EXPECT_EQ(t[7].column, 3);
  EXPECT_TRUE(t[8].Is(">="));
  EXPECT_TRUE(t[9].Is("=="));
  EXPECT_TRUE(t[10].Is("!="));
  EXPECT_TRUE(t[11].Is("<"));
  EXPECT_TRUE(t[12].Is(">"));
  EXPECT_TRUE(t[13].Is("^-1"));
  EXPECT_TRUE(t[14].Is("^"));  // ^-12 is not the inverse token
  EXPECT_TRUE(t[15].Is("-"));
  EXPECT_EQ(t[16].number, 12.0);
  EXPECT_TRUE(t[17].Is("~"));
}

TEST(Lexer, NumberFollowedByIdentifierIsAnError) {
  EXPECT_THROW(LexAll("2x"), InputError);
  // An 'e' without digits is not an exponent: 2*e lexes as three tokens.
  EXPECT_EQ(LexAll("2*e").size(), 3u);
}

TEST(Lexer, CommentsAreSkippedAndLinesCounted) {
  const auto t = LexAll("% a\n# b\n// c\n/* d\n e */ x /* */ y");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].line, 5);
  EXPECT_EQ(t[0].column, 7);
  EXPECT_EQ(t[1].column, 15);
}

TEST(Lexer, KeywordComparisonIgnoresCase) {
  const auto t = LexAll("Sin sIN sine");
  EXPECT_TRUE(t[0].IsWord("SIN"));
  EXPECT_TRUE(t[1].IsWord("SIN"));
  EXPECT_FALSE(t[2].IsWord("SIN"));
  EXPECT_EQ(ToUpper("dPa_u"), "DPA_U");
}

void ExpectLexError(std::string_view text, int line, int column, const std::string& fragment) {
  try {
    LexAll(text);
    FAIL() << "no error for: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, line) << text;
    EXPECT_EQ(e.where().column, column) << text;
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("f:", 0), 0u) << e.what();
  }
}

TEST(Lexer, Errors) {
  ExpectLexError("x\n  /* never closed", 2, 3, "unterminated comment");
  ExpectLexError("a { b", 1, 3, "'{'");
  ExpectLexError("a $", 1, 3, "unexpected character");
  ExpectLexError("1e999", 1, 1, "out of range");
  ExpectLexError(" " + std::string(101, 'a'), 1, 2, "longer than 100");
  EXPECT_NO_THROW(LexAll(std::string(100, 'a')));
}

TEST(TokenStream, PeekAheadAndExpect) {
  TokenStream ts("a ( b )", "f");
  EXPECT_EQ(ts.Peek(2).text, "b");
  EXPECT_EQ(ts.Next().text, "a");
  EXPECT_TRUE(ts.Accept("("));
  EXPECT_FALSE(ts.Accept("("));
  EXPECT_THROW(ts.Expect(")", "here"), InputError);
  EXPECT_EQ(ts.Next().text, "b");
  EXPECT_EQ(ts.Expect(")", "here").column, 7);
  EXPECT_EQ(ts.Next().kind, TokenKind::kEnd);
  EXPECT_EQ(ts.Next().kind, TokenKind::kEnd);
}

}  // namespace
}  // namespace cuik
