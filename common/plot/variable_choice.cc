#include "plot/variable_choice.h"

#include <algorithm>
#include <cctype>
#include <charconv>

#include "diag/diagnostic.h"

namespace cuik::plot {
namespace {

bool SameIgnoringCase(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace

std::string VariableLabel(const std::vector<std::string>& names, int i) {
  if (i >= 0 && i < static_cast<int>(names.size()) && !names[i].empty()) return names[i];
  return "x" + std::to_string(i + 1);
}

int ResolveVariable(const std::string& spec, const std::vector<std::string>& names, int count,
                    const std::string& file) {
  int index = 0;
  const auto [end, error] = std::from_chars(spec.data(), spec.data() + spec.size(), index);
  if (error == std::errc() && end == spec.data() + spec.size() && !spec.empty()) {
    if (index < 1 || index > count)
      throw InputError({file, 0, 0},
                       "variable index " + spec + " out of 1.." + std::to_string(count));
    return index - 1;
  }
  for (int i = 0; i < static_cast<int>(names.size()); ++i)
    if (names[i] == spec) return i;
  for (int i = 0; i < static_cast<int>(names.size()); ++i)
    if (SameIgnoringCase(names[i], spec)) return i;
  std::string known;
  for (int i = 0; i < count; ++i) known += (i ? ", " : "") + VariableLabel(names, i);
  throw InputError({file, 0, 0}, "no variable '" + spec + "' (variables: " + known +
                                     "; give a name or a 1-based index)");
}

}  // namespace cuik::plot
