#include "plan/path_format.h"

#include <fmt/format.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>

#include "diag/diagnostic.h"

namespace cuik::plan {

std::string PathFileText(const std::vector<std::vector<double>>& points) {
  const size_t nvs = points.empty() ? 0 : points.front().size();
  std::string out = fmt::format("{} {} 0 0\n", points.size(), nvs);
  for (const auto& p : points) {
    for (size_t i = 0; i < p.size(); ++i) out += fmt::format("{}{:.12f}", i ? " " : "", p[i]);
    out += '\n';
  }
  out += "\n\n\n";
  for (const auto& p : points) {
    out += fmt::format("{{ {}", p.size());
    for (double v : p) out += fmt::format(" [{:.12f},{:.12f}]", v, v);
    out += " }\n";
  }
  return out;
}

namespace {

// Reads whitespace-separated numbers from text, tracking lines and columns for errors.
class NumberReader {
 public:
  NumberReader(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  double Next(const char* what) {
    SkipSpace();
    if (pos_ >= text_.size()) throw InputError(Here(), fmt::format("the file ends before {}", what));
    const char* begin = text_.c_str() + pos_;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (end == begin || errno == ERANGE)
      throw InputError(Here(), fmt::format("expected a number ({})", what));
    column_ += static_cast<int>(end - begin);
    pos_ += static_cast<size_t>(end - begin);
    return v;
  }

  int NextCount(const char* what) {
    const SourceLocation at = (SkipSpace(), Here());
    const double v = Next(what);
    if (v < 0 || v != static_cast<double>(static_cast<long>(v)) || v > 1e9)
      throw InputError(at, fmt::format("{} must be a non-negative integer", what));
    return static_cast<int>(v);
  }

 private:
  void SkipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') {
        ++line_;
        column_ = 1;
      } else {
        ++column_;
      }
      ++pos_;
    }
  }
  SourceLocation Here() const { return {file_, line_, column_}; }

  const std::string& text_;
  const std::string& file_;
  size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

std::vector<std::vector<double>> ParsePathFile(const std::string& text, const std::string& file) {
  NumberReader in(text, file);
  const int ns = in.NextCount("the number of steps");
  const int nvs = in.NextCount("the number of values per step");
  const int da = in.NextCount("the number of actions per step");
  const int has_time = in.NextCount("the time flag");
  std::vector<std::vector<double>> points(ns, std::vector<double>(nvs));
  for (auto& p : points) {
    for (int a = 0; a < da; ++a) in.Next("an action value");
    if (has_time) in.Next("a step time");
    for (double& v : p) v = in.Next("a configuration value");
  }
  return points;
}

}  // namespace cuik::plan
