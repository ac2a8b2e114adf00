// FileParser: sections, names, expressions, [CONSTANTS], [INCLUDE] and [EQUATIONS].
#include "world/world_parser.h"

#include <filesystem>
#include <iomanip>
#include <iostream>

#include "param/param_reader.h"
#include "world/file_access.h"
#include "world/world_keywords.h"
#include "world/world_reader.h"

namespace cuik::world {

FileParser::FileParser(WorldBuild& build, std::string text, std::string file, std::string prefix,
                       int depth)
    : build_(build),
      text_(std::move(text)),
      file_(std::move(file)),
      prefix_(std::move(prefix)),
      depth_(depth),
      first_link_(static_cast<int>(build.world.links.size())),
      first_obstacle_(static_cast<int>(build.world.obstacles.size())),
      tokens_(text_, file_, LexerDialect::kWorld) {
  dialect_.param_language = false;
  dialect_.resolve = [this](TokenStream& ts, const Token& name) { return Resolve(ts, name); };
}

void FileParser::Fail(const Token& at, const std::string& message) const {
  tokens_.Fail(at, message);
}

bool FileParser::AtSectionStart() {
  return tokens_.Peek().Is("[") && tokens_.Peek(1).kind == TokenKind::kIdentifier &&
         tokens_.Peek(2).Is("]");
}

bool FileParser::AcceptWord(const char* word) {
  if (!tokens_.Peek().IsWord(word)) return false;
  tokens_.Next();
  return true;
}

Token FileParser::ExpectWord(const char* word, const std::string& context) {
  if (!tokens_.Peek().IsWord(word))
    Fail(tokens_.Peek(),
         "expected '" + ToUpper(word) + "' " + context + ", found " + Describe(tokens_.Peek()));
  return tokens_.Next();
}

Token FileParser::ExpectString(const std::string& context) {
  if (tokens_.Peek().kind != TokenKind::kString)
    Fail(tokens_.Peek(),
         "expected a quoted file name " + context + ", found " + Describe(tokens_.Peek()));
  return tokens_.Next();
}

void FileParser::Parse() {
  while (!AtEnd()) {
    if (!AtSectionStart())
      Fail(tokens_.Peek(),
           "expected a section header such as [LINKS], found " + Describe(tokens_.Peek()));
    const Token open = tokens_.Next();
    const Token name = tokens_.Next();
    tokens_.Next();  // ']'
    const std::string section = ToUpper(name.text);
    if (section == "CONSTANTS") {
      ParseConstants();
    } else if (section == "LINKS") {
      ParseLinks();
    } else if (section == "JOINTS") {
      ParseJoints();
    } else if (section == "OBSTACLES") {
      ParseObstacles();
    } else if (section == "COLLISIONS") {
      ParseCollisions();
    } else if (section == "INCLUDE") {
      ParseIncludes();
    } else if (section == "EQUATIONS") {
      ParseEquations();
    } else {
      Fail(open, "unknown section '[" + std::string(name.text) +
                     "]' (expected CONSTANTS, LINKS, JOINTS, OBSTACLES, COLLISIONS, INCLUDE or "
                     "EQUATIONS)");
    }
  }
}

// --- names

std::string FileParser::ReadReference(const Token& first) {
  std::string name(first.text);
  while (tokens_.Peek().Is("::")) {
    tokens_.Next();
    const Token part = tokens_.Next();
    if (part.kind != TokenKind::kIdentifier)
      Fail(part, "expected a name after '::', found " + Describe(part));
    name += "__" + std::string(part.text);
  }
  return prefix_ + name;
}

std::string FileParser::ReadDeclaredName(const Token& name, const char* what) {
  if (name.kind != TokenKind::kIdentifier)
    Fail(name, std::string("expected ") + what + " name, found " + Describe(name));
  if (IsWorldKeyword(name.text))
    Fail(name, "'" + std::string(name.text) + "' is a reserved keyword and cannot be used as " +
                   what + " name");
  if (tokens_.Peek().Is("::"))
    Fail(tokens_.Peek(), std::string("a new ") + what + " name cannot contain '::'");
  const std::string full = prefix_ + std::string(name.text);
  const World& w = build_.world;
  if (w.FindLink(full) >= 0) Fail(name, "'" + full + "' is already the name of a link");
  if (w.FindObstacle(full) >= 0) Fail(name, "'" + full + "' is already the name of an obstacle");
  if (build_.constants.count(full)) Fail(name, "'" + full + "' is already defined as a constant");
  return full;
}

int FileParser::FindLinkOrFail(const Token& at, const std::string& name, const char* role) {
  const int index = build_.world.FindLink(name);
  if (index < 0) {
    std::string hint;
    if (build_.world.FindObstacle(name) >= 0) hint = " (it is an obstacle)";
    Fail(at, std::string("unknown link '") + name + "'" + (role[0] ? " " : "") + role + hint);
  }
  return index;
}

std::string FileParser::Resolved(const std::string& name) const {
  const std::string top_dir = ParentDir(build_.top_file);
  return ResolveWorldPath(name, file_, top_dir);
}

// --- expressions

double FileParser::Expr() { return ConstantExpressionParser(tokens_, dialect_).Parse(); }

double FileParser::Resolve(TokenStream& ts, const Token& name) {
  if (name.IsWord("PARAMETER")) {
    ts.Expect("(", "after PARAMETER");
    const Token key = ts.Next();
    if (key.kind != TokenKind::kIdentifier)
      ts.Fail(key, "expected a parameter name, found " + Describe(key));
    double value = 0.0;
    if (!LookupParameter(build_.params, ToUpper(key.text), &value))
      ts.Fail(key, "unknown parameter '" + std::string(key.text) + "'");
    ts.Expect(")", "after the parameter name");
    return value;
  }
  if (IsWorldKeyword(name.text))
    ts.Fail(name, "keyword '" + std::string(name.text) + "' cannot appear in an expression");
  const std::string full = ReadReference(name);
  auto it = build_.constants.find(full);
  if (it == build_.constants.end()) ts.Fail(name, "unknown constant '" + full + "'");
  return it->second;
}

bool FileParser::StartsExpression(const Token& t) {
  if (t.kind == TokenKind::kNumber) return true;
  if (t.Is("(") || t.Is("-") || t.Is("+")) return true;
  if (t.kind != TokenKind::kIdentifier) return false;
  return !IsWorldKeyword(t.text) || t.IsWord("PI") || t.IsWord("PARAMETER") ||
         IsExpressionFunction(t.text, false);
}

Interval FileParser::Range(const char* what) {
  const Token open = tokens_.Expect("[", std::string("to open ") + what);
  const double lo = Expr();
  tokens_.Expect(",", std::string("between the bounds of ") + what);
  const double hi = Expr();
  tokens_.Expect("]", std::string("to close ") + what);
  if (!(lo <= hi)) Fail(open, std::string("empty range for ") + what + " (lower > upper)");
  return Interval(lo, hi);
}

// --- [CONSTANTS]

void FileParser::ParseConstants() {
  while (!AtStatementEnd()) {
    const Token name = tokens_.Next();
    if (name.IsWord("PRINT")) {
      const Token which = tokens_.Next();
      if (which.kind != TokenKind::kIdentifier)
        Fail(which, "expected a constant name after PRINT, found " + Describe(which));
      const std::string full = ReadReference(which);
      auto it = build_.constants.find(full);
      if (it == build_.constants.end()) Fail(which, "unknown constant '" + full + "'");
      std::cerr << "  " << full << " = " << std::fixed << std::setprecision(12) << it->second
                << std::defaultfloat << "\n";
      continue;
    }
    if (name.kind != TokenKind::kIdentifier)
      Fail(name, "expected 'name := value' or 'PRINT name', found " + Describe(name));
    const std::string full = ReadDeclaredName(name, "a constant");
    tokens_.Expect(":=", "after the constant name");
    const double value = Expr();
    build_.constants.emplace(full, value);
    build_.world.constants.emplace_back(full, value);
  }
}

// --- [INCLUDE]

void FileParser::ParseIncludes() {
  while (!AtStatementEnd()) ParseInclude();
}

void FileParser::ParseInclude() {
  const Token name = tokens_.Next();
  if (name.kind != TokenKind::kIdentifier)
    Fail(name, "expected 'prefix : \"file.world\"', found " + Describe(name));
  if (IsWorldKeyword(name.text))
    Fail(name, "'" + std::string(name.text) + "' is a reserved keyword and cannot be a prefix");
  const std::string prefix = prefix_ + std::string(name.text) + "__";
  tokens_.Expect(":", "after the include prefix");
  const Token file = ExpectString("after the include prefix");
  if (!build_.include_prefixes.insert(prefix).second)
    Fail(name, "include prefix '" + std::string(name.text) + "' is already used");
  if (depth_ + 1 > kMaxIncludeDepth)
    Fail(file,
         "includes nested too deeply (more than " + std::to_string(kMaxIncludeDepth) + " levels)");
  if (++build_.includes > kMaxIncludes)
    Fail(file, "too many included files (at most " + std::to_string(kMaxIncludes) + ")");
  const std::string path = Resolved(std::string(file.text));
  std::error_code ec;
  const std::string canonical = std::filesystem::weakly_canonical(path, ec).string();
  for (const std::string& open : build_.include_stack)
    if (open == canonical) Fail(file, "include cycle: '" + path + "' is already being read");
  std::string text = ReadFileLimited(path, kMaxWorldFileBytes, "included world", Where(file));
  build_.include_stack.push_back(canonical);
  try {
    FileParser(build_, std::move(text), path, prefix, depth_ + 1).Parse();
  } catch (const InputError& e) {
    if (e.where().file != path) throw;  // already annotated by a deeper include
    throw InputError(e.where(),
                     e.message() + " (in the file included at " + ToString(Where(file)) + ")");
  }
  build_.include_stack.pop_back();
}

// --- [EQUATIONS]

void FileParser::ParseEquations() {
  while (!AtStatementEnd()) {
    const Token word = tokens_.Next();
    if (!word.IsWord("EQFILE"))
      Fail(word, "expected 'eqfile : \"file.cuik\"', found " + Describe(word));
    tokens_.Expect(":", "after EQFILE");
    const Token file = ExpectString("after 'eqfile :'");
    if (!build_.world.equations_file.empty())
      Fail(word, "only one equations file can be given (the first is at " +
                     ToString(build_.world.equations_where) + ")");
    const std::string path = Resolved(std::string(file.text));
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      Fail(file, "equations file '" + path + "' not found");
    build_.world.equations_file = path;
    build_.world.equations_where = Where(word);
  }
}

}  // namespace cuik::world
