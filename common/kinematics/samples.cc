#include "kinematics/samples.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "diag/diagnostic.h"
#include "io/file_text.h"

namespace cuik::kinematics {

std::vector<std::vector<double>> ParseSamples(const std::string& text, const std::string& file,
                                              int dimension) {
  if (dimension <= 0)
    throw InputError({file, 0, 0}, "this mechanism has no degrees of freedom to sample");
  std::vector<std::vector<double>> samples;
  std::vector<double> current;
  int line = 1, column = 1;
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') { ++line, column = 1, ++i; continue; }
    if (std::isspace(static_cast<unsigned char>(c))) { ++column, ++i; continue; }
    size_t end = i;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
    double value = 0.0;
    const char* first = text.data() + i;
    const auto [ptr, ec] = std::from_chars(first, text.data() + end, value);
    if (ec != std::errc() || ptr != text.data() + end || !std::isfinite(value))
      throw InputError({file, line, column},
                       "expected a number, found '" + text.substr(i, end - i) + "'");
    current.push_back(value);
    if (static_cast<int>(current.size()) == dimension) samples.push_back(std::move(current)), current.clear();
    column += static_cast<int>(end - i);
    i = end;
  }
  if (!current.empty())
    throw InputError({file, line, column},
                     fmt::format("{} values left over: each sample has {} values", current.size(),
                                 dimension));
  return samples;
}

std::vector<std::vector<double>> ReadSamples(const std::string& path, int dimension) {
  return ParseSamples(ReadTextFile(path, uint64_t{256} << 20), path, dimension);
}

void WriteSamples(const std::string& path, const std::vector<std::vector<double>>& samples) {
  std::string text;
  for (const std::vector<double>& s : samples) {
    for (size_t i = 0; i < s.size(); ++i) text += (i ? " " : "") + fmt::format("{:.12g}", s[i]);
    text += '\n';
  }
  WriteTextFileAtomically(path, text);
}

}  // namespace cuik::kinematics
