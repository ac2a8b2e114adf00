#include "client/problem_loader.h"

#include <filesystem>

#include "diag/diagnostic.h"
#include "expr/cuik_parser.h"
#include "io/file_text.h"
#include "param/param_reader.h"

namespace cuik {
namespace {

Params ReadParameters(const ProblemRequest& request, const std::string& base, std::string* used) {
  Params params;
  std::string path = request.param_file;
  if (path.empty() && std::filesystem::exists(base + ".param")) path = base + ".param";
  if (!path.empty()) {
    params = ReadParams(path, params);
    *used = path;
  }
  for (const std::string& o : request.overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos)
      throw InputError({"--set", 0, 0}, "expected KEY=VALUE, got '" + o + "'");
    params = ParseParams(o.substr(0, eq) + " = " + o.substr(eq + 1) + "\n", "--set " + o, params);
  }
  return params;
}

}  // namespace

LoadedProblem LoadParamsAndSystem(const ProblemRequest& request) {
  LoadedProblem p;
  p.base = StripExtension(request.problem, ".cuik");
  p.cuik_path = p.base + ".cuik";
  p.params = ReadParameters(request, p.base, &p.param_path);
  p.original = ReadCuikFile(p.cuik_path, p.params);
  return p;
}

LoadedProblem LoadProblem(const ProblemRequest& request) {
  LoadedProblem p = LoadParamsAndSystem(request);
  p.prepared = Prepare(p.original, p.params);
  return p;
}

}  // namespace cuik
