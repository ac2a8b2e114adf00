#include "expr/lexer.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace cuik {

namespace {

bool IsIdentifierStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsIdentifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

}  // namespace

bool Token::IsWord(std::string_view word) const {
  if (kind != TokenKind::kIdentifier || text.size() != word.size()) return false;
  for (size_t i = 0; i < word.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(text[i])) != word[i]) return false;
  return true;
}

std::string ToUpper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string Describe(const Token& token) {
  if (token.kind == TokenKind::kEnd) return "end of file";
  return "'" + std::string(token.text) + "'";
}

Lexer::Lexer(std::string_view text, std::string file, LexerDialect dialect)
    : text_(text), file_(std::move(file)), dialect_(dialect) {}

void Lexer::Fail(int line, int column, const std::string& message) const {
  throw InputError({file_, line, column}, message);
}

void Lexer::Advance() {
  if (text_[pos_] == '\n') {
    ++line_;
    column_ = 1;
  } else {
    ++column_;
  }
  ++pos_;
}

void Lexer::SkipBlanksAndComments() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (std::isspace(static_cast<unsigned char>(c))) {
      Advance();
    } else if (c == '%' || c == '#' || (c == '/' && At(1) == '/')) {
      while (pos_ < text_.size() && text_[pos_] != '\n') Advance();
    } else if (c == '/' && At(1) == '*') {
      const int line = line_, column = column_;
      Advance();
      Advance();
      while (pos_ < text_.size() && !(text_[pos_] == '*' && At(1) == '/')) Advance();
      if (pos_ >= text_.size()) Fail(line, column, "unterminated comment '/*'");
      Advance();
      Advance();
    } else {
      return;
    }
  }
}

Token Lexer::Next() {
  SkipBlanksAndComments();
  if (pos_ >= text_.size()) return Token{TokenKind::kEnd, {}, 0.0, line_, column_};
  const char c = text_[pos_];
  if (IsDigit(c) || (c == '.' && IsDigit(At(1)))) return LexNumber();
  if (IsIdentifierStart(c)) return LexIdentifier();
  if (c == '"' && dialect_ == LexerDialect::kWorld) return LexString();
  return LexSymbol();
}

Token Lexer::LexString() {
  Token t{TokenKind::kString, {}, 0.0, line_, column_};
  Advance();  // the opening quote
  const size_t start = pos_;
  while (pos_ < text_.size() && text_[pos_] != '"' && text_[pos_] != '\n') Advance();
  if (pos_ >= text_.size() || text_[pos_] != '"')
    Fail(t.line, t.column, "unterminated string (a closing '\"' is missing on this line)");
  t.text = text_.substr(start, pos_ - start);
  Advance();  // the closing quote
  if (t.text.empty()) Fail(t.line, t.column, "empty string");
  return t;
}

Token Lexer::LexNumber() {
  Token t{TokenKind::kNumber, {}, 0.0, line_, column_};
  const size_t start = pos_;
  while (IsDigit(At(0))) Advance();
  if (At(0) == '.') {
    Advance();
    while (IsDigit(At(0))) Advance();
  }
  // An exponent only when digits follow, so that `2*e` style text stays two tokens.
  if ((At(0) == 'e' || At(0) == 'E') &&
      (IsDigit(At(1)) || ((At(1) == '+' || At(1) == '-') && IsDigit(At(2))))) {
    Advance();
    if (At(0) == '+' || At(0) == '-') Advance();
    while (IsDigit(At(0))) Advance();
  }
  t.text = text_.substr(start, pos_ - start);
  const char* first = t.text.data();
  const char* last = first + t.text.size();
  auto [end, ec] = std::from_chars(first, last, t.number);
  if (ec != std::errc() || end != last || !std::isfinite(t.number))
    Fail(t.line, t.column, "number out of range: " + std::string(t.text));
  if (IsIdentifierStart(At(0)))
    Fail(line_, column_, "a number must not be followed directly by a letter");
  return t;
}

Token Lexer::LexIdentifier() {
  Token t{TokenKind::kIdentifier, {}, 0.0, line_, column_};
  const size_t start = pos_;
  while (IsIdentifierChar(At(0))) Advance();
  t.text = text_.substr(start, pos_ - start);
  if (t.text.size() > kMaxIdentifierLength)
    Fail(t.line, t.column,
         "identifier longer than " + std::to_string(kMaxIdentifierLength) + " characters");
  return t;
}

Token Lexer::LexSymbol() {
  Token t{TokenKind::kSymbol, {}, 0.0, line_, column_};
  const char c = text_[pos_];
  if (c == '{' && dialect_ == LexerDialect::kCuik)
    Fail(t.line, t.column, "the character '{' is not allowed (it delimits boxes in .sol files)");
  size_t length = 0;
  const char c1 = At(1);
  const bool world_scope = c == ':' && c1 == ':' && dialect_ == LexerDialect::kWorld;
  if (world_scope || (c == ':' && c1 == '=') || (c == '=' && c1 == '=') ||
      (c == '!' && c1 == '=') || (c == '<' && c1 == '=') || (c == '>' && c1 == '=')) {
    length = 2;
  } else if (c == '^' && c1 == '-' && At(2) == '1' && !IsIdentifierChar(At(3)) && At(3) != '.') {
    length = 3;  // the matrix inverse `^-1` (also -1 as a power in constant expressions)
  } else if (std::string_view("=<>+-*/^()[],;:?~").find(c) != std::string_view::npos) {
    length = 1;
  } else if (std::isprint(static_cast<unsigned char>(c))) {
    Fail(t.line, t.column, std::string("unexpected character '") + c + "'");
  } else {
    Fail(t.line, t.column,
         "unexpected byte " + std::to_string(static_cast<unsigned char>(c)) + " in the text");
  }
  t.text = text_.substr(pos_, length);
  for (size_t i = 0; i < length; ++i) Advance();
  return t;
}

const Token& TokenStream::Peek(size_t ahead) {
  while (ahead_.size() <= ahead) ahead_.push_back(lexer_.Next());
  return ahead_[ahead];
}

Token TokenStream::Next() {
  Peek(0);
  Token t = ahead_.front();
  ahead_.pop_front();
  return t;
}

bool TokenStream::Accept(std::string_view s) {
  if (!Peek().Is(s)) return false;
  Next();
  return true;
}

Token TokenStream::Expect(std::string_view s, std::string_view context) {
  if (!Peek().Is(s))
    Fail(Peek(), "expected '" + std::string(s) + "' " + std::string(context) + ", found " +
                     Describe(Peek()));
  return Next();
}

void TokenStream::Fail(const Token& token, const std::string& message) const {
  throw InputError(Where(token), message);
}

}  // namespace cuik
