// Tokens of the `.cuik`, `.param` and `.world` languages, with their 1-based line and column. The
// lexer is streaming (a 64 MiB input is never turned into one big token vector) and shared by the
// readers: `.cuik` and `.param` differ only in which identifiers they reserve, which is decided by
// the parsers; `.world` adds "quoted strings" and the `::` of extended identifiers.
#pragma once

#include <cstddef>
#include <deque>
#include <string>
#include <string_view>

#include "diag/diagnostic.h"

namespace cuik {

/// Longest identifier accepted (FORMATS.md §1.1).
inline constexpr size_t kMaxIdentifierLength = 100;

/// What a token is.
enum class TokenKind { kNumber, kIdentifier, kSymbol, kEnd, kString };

/// Which language is lexed. kWorld adds "quoted strings" (kString tokens whose text is the content
/// between the quotes) and the symbol `::`; `{` is then an ordinary unexpected character.
enum class LexerDialect { kCuik, kWorld };

/// One token. `text` views the lexer's input, which must outlive the token.
struct Token {
  TokenKind kind = TokenKind::kEnd;  ///< category
  std::string_view text;             ///< spelling (operator text for symbols, "" at the end)
  double number = 0.0;               ///< value of a number token
  int line = 0;                      ///< 1-based line of the first character
  int column = 0;                    ///< 1-based column of the first character

  /// True for the symbol spelled s.
  bool Is(std::string_view s) const { return kind == TokenKind::kSymbol && text == s; }
  /// True for an identifier equal to word ignoring case (word given in upper case).
  bool IsWord(std::string_view word) const;
};

/// Upper-case copy of an identifier (ASCII).
std::string ToUpper(std::string_view s);

/// Splits text into tokens, skipping blanks and comments (`%`, `#`, `//` to end of line and
/// `/* */` blocks). Throws InputError on `{`, unknown characters, unterminated comments,
/// over-long identifiers and out-of-range numbers.
class Lexer {
 public:
  /// Lexes text (not copied: it must outlive the lexer); file names error locations.
  Lexer(std::string_view text, std::string file, LexerDialect dialect = LexerDialect::kCuik);
  /// The next token (kEnd forever once the input is exhausted).
  Token Next();
  /// Location of a token in this lexer's file.
  SourceLocation Where(const Token& token) const { return {file_, token.line, token.column}; }
  /// The file name used in locations.
  const std::string& file() const { return file_; }

 private:
  void SkipBlanksAndComments();
  void Advance();
  char At(size_t offset) const {
    return pos_ + offset < text_.size() ? text_[pos_ + offset] : '\0';
  }
  Token LexNumber();
  Token LexIdentifier();
  Token LexSymbol();
  Token LexString();
  [[noreturn]] void Fail(int line, int column, const std::string& message) const;

  std::string_view text_;
  std::string file_;
  LexerDialect dialect_ = LexerDialect::kCuik;
  size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

/// A Lexer with unbounded look-ahead, the interface the parsers use.
class TokenStream {
 public:
  /// Streams tokens of text (not copied).
  TokenStream(std::string_view text, std::string file, LexerDialect dialect = LexerDialect::kCuik)
      : lexer_(text, std::move(file), dialect) {}
  /// The token `ahead` positions after the current one (0 = current).
  const Token& Peek(size_t ahead = 0);
  /// Consumes and returns the current token.
  Token Next();
  /// Consumes the current token if it is the symbol s.
  bool Accept(std::string_view s);
  /// Consumes the symbol s or throws "expected `s` <context>".
  Token Expect(std::string_view s, std::string_view context);
  /// Location of a token.
  SourceLocation Where(const Token& token) const { return lexer_.Where(token); }
  /// Throws an InputError located at token.
  [[noreturn]] void Fail(const Token& token, const std::string& message) const;
  /// The file name used in locations.
  const std::string& file() const { return lexer_.file(); }

 private:
  Lexer lexer_;
  std::deque<Token> ahead_;
};

/// How a token is shown in messages: `'x'`, or "end of file".
std::string Describe(const Token& token);

}  // namespace cuik
