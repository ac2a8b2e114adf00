#include "problem/problem_texts.h"

#include "diag/diagnostic.h"
#include "expr/cuik_parser.h"
#include "param/param_reader.h"

namespace cuik {

Params ParamsFromTexts(const ProblemTexts& texts) {
  Params params;
  if (!texts.param_text.empty()) params = ParseParams(texts.param_text, texts.param_file, params);
  for (const std::string& o : texts.overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos) throw InputError({"--set", 0, 0}, "expected KEY=VALUE, got '" + o + "'");
    params = ParseParams(o.substr(0, eq) + " = " + o.substr(eq + 1) + "\n", "--set " + o, params);
  }
  return params;
}

ReadyProblem ReadyFromTexts(const ProblemTexts& texts, bool prepare) {
  ReadyProblem p;
  p.params = ParamsFromTexts(texts);
  p.original = ParseCuik(texts.cuik_text, texts.cuik_file, p.params);
  if (prepare) p.prepared = Prepare(p.original, p.params);
  return p;
}

std::function<double(const Box&)> CriterionOf(const ReadyProblem& p) {
  if (p.original.search != SearchOrder::kMinimize) return {};
  const System* original = &p.original;
  const VariableMap* map = &p.prepared.map;
  return [original, map](const Box& box) {
    const Box full = map->ToOriginal(box);
    Interval v(original->objective_constant);
    for (const Monomial& m : original->objective) v = v + Evaluate(m, full);
    return v.Mid();
  };
}

}  // namespace cuik
