#include "client/problem_loader.h"

#include <filesystem>

#include "io/file_text.h"

namespace cuik {

constexpr uint64_t kMaxInputBytes = 64ULL << 20;

ProblemTexts ReadProblemTexts(const ProblemRequest& request, std::string* base,
                              std::shared_ptr<const WorldProblem>* world) {
  const bool is_world = IsWorldProblem(request.problem);
  *base = StripExtension(request.problem, is_world ? ".world" : ".cuik");
  ProblemTexts t;
  t.param_file = request.param_file;
  if (t.param_file.empty() && std::filesystem::exists(*base + ".param")) t.param_file = *base + ".param";
  if (!t.param_file.empty()) t.param_text = ReadTextFile(t.param_file, kMaxInputBytes);
  t.overrides = request.overrides;
  t.cuik_file = *base + ".cuik";
  if (!is_world) {
    t.cuik_text = ReadTextFile(t.cuik_file, kMaxInputBytes);
    return t;
  }
  const Params params = ParamsFromTexts(t);
  const bool joints = request.keep_joints && params.representation == Representation::kJoints;
  auto loaded = LoadWorldProblem(*base + ".world", params,
                                 joints ? Representation::kJoints
                                        : kinematics::SolvableRepresentation(params.representation));
  t.cuik_text = kinematics::GeneratedCuikText(loaded->generated);
  if (world) *world = std::move(loaded);
  return t;
}

LoadedProblem LoadProblem(const ProblemRequest& request, bool prepare) {
  LoadedProblem p;
  p.texts = ReadProblemTexts(request, &p.base, &p.world);
  p.ready = ReadyFromTexts(p.texts, prepare);
  p.ready.original.source_file = p.texts.cuik_file;
  return p;
}

}  // namespace cuik
