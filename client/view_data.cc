#include "client/view_data.h"

#include <fmt/format.h>

#include <filesystem>

#include "client/world_problem.h"
#include "diag/diagnostic.h"
#include "io/file_text.h"
#include "io/sol_format.h"
#include "kinematics/samples.h"
#include "kinematics/scalar_formulation.h"
#include "kinematics/world_system.h"
#include "plan/path_format.h"
#include "problem/problem_texts.h"
#include "view/view_layers.h"
#include "view/view_mechanism.h"

namespace cuik {
namespace {

using nlohmann::json;

constexpr uint64_t kMaxInput = 1ULL << 30;
constexpr size_t kMaxFrames = 5000;  // a seven-link robot: about 8 MB of poses

std::shared_ptr<const WorldProblem> LoadWorld(const ViewRequest& r) {
  const std::string base = StripExtension(r.world, ".world");
  ProblemTexts t;
  t.param_file = r.param_file;
  if (t.param_file.empty() && std::filesystem::exists(base + ".param"))
    t.param_file = base + ".param";
  if (!t.param_file.empty()) t.param_text = ReadTextFile(t.param_file, 64ULL << 20);
  t.overrides = r.overrides;
  const Params params = ParamsFromTexts(t);
  return LoadWorldProblem(base + ".world", params,
                          kinematics::SolvableRepresentation(params.representation));
}

// A single frame when nothing gives configurations: the first sample of NAME.joints beside the
// world, else every joint at 0 (the loops then need not close).
json RestFrame(const WorldProblem& p, const std::string& world_file) {
  const kinematics::Mechanism& m = *p.mechanism;
  std::vector<double> q(m.dofs().size, 0.0);
  const std::string joints = StripExtension(world_file, ".world") + ".joints";
  if (std::filesystem::exists(joints)) {
    const auto samples = kinematics::ReadSamples(joints, m.dofs().size);
    if (!samples.empty()) q = samples.front();
  }
  return view::FramePoses(p.world, m.PosesFromJoints(q), m.LinkLengths(q));
}

// The items (path steps or boxes) that get a frame: all of them up to kMaxFrames, else evenly
// spaced ones, the last included, so that huge box files still give a page of sensible size.
std::vector<size_t> FrameItems(size_t count) {
  std::vector<size_t> items;
  if (count <= kMaxFrames) {
    for (size_t i = 0; i < count; ++i) items.push_back(i);
    return items;
  }
  for (size_t k = 0; k < kMaxFrames; ++k) items.push_back(k * (count - 1) / (kMaxFrames - 1));
  return items;
}

json Mechanism(const WorldProblem& p, const ViewRequest& r, const json& data,
               const std::vector<SolFileBox>& boxes, const std::vector<std::vector<double>>& path) {
  const kinematics::ScalarFormulation& f = *p.generated.scalar;
  json mech = view::MechanismShapes(p.world);
  json frames = json::array();
  std::vector<size_t> items;
  if (data.contains("path")) {
    mech["frame_source"] = "path";
    items = FrameItems(path.size());
    for (size_t i : items)
      frames.push_back(
          view::FrameOfPoint(f, *p.mechanism, view::PointFromLinksSample(f, path[i], r.path)));
  } else if (data.contains("boxes")) {
    mech["frame_source"] = "boxes";
    items = FrameItems(boxes.size());
    for (size_t i : items)
      frames.push_back(view::FrameOfPoint(
          f, *p.mechanism,
          view::PointFromNamedValues(f, boxes[i].names, Center(boxes[i].box), r.boxes)));
  } else {
    mech["frame_source"] = "rest";
    frames.push_back(RestFrame(p, r.world));
    items.push_back(0);
  }
  mech["frames"] = std::move(frames);
  mech["frame_items"] = items;
  return mech;
}

}  // namespace

std::string ViewTitle(const ViewRequest& r) {
  for (const std::string* f : {&r.world, &r.boxes, &r.path, &r.atlas, &r.tree})
    if (!f->empty()) return std::filesystem::path(*f).stem().string();
  return "cuik view";
}

json ViewData(const ViewRequest& r) {
  if (r.world.empty() && r.boxes.empty() && r.atlas.empty() && r.tree.empty() && r.path.empty())
    throw InputError({},
                     "cuik view: give at least one of --world, --boxes, --atlas, --tree, --path");
  json data = {{"title", ViewTitle(r)}, {"defaults", r.variables}};
  std::shared_ptr<const WorldProblem> world;
  if (!r.world.empty()) world = LoadWorld(r);

  std::vector<SolFileBox> boxes;
  if (!r.boxes.empty()) {
    boxes = ReadSolFile(r.boxes);
    data["boxes"] = view::BoxesLayer(boxes, r.boxes);
  }
  if (!r.atlas.empty())
    data["atlas"] =
        view::AtlasLayer(atlas::ParseAtlasText(ReadTextFile(r.atlas, kMaxInput), r.atlas));
  if (!r.tree.empty())
    data["tree"] = view::TreeLayer(plan::ParseTreeFile(ReadTextFile(r.tree, kMaxInput), r.tree));
  std::vector<std::vector<double>> path;
  if (!r.path.empty()) {
    path = plan::ParsePathFile(ReadTextFile(r.path, kMaxInput), r.path);
    std::vector<std::string> names;
    if (world) {
      names = view::SystemVariableNames(*world->generated.scalar);
    } else {
      for (size_t i = 0; i < (path.empty() ? 0 : path[0].size()); ++i)
        names.push_back(fmt::format("x{}", i + 1));
    }
    data["path"] = view::PathLayer(path, names, r.path);
  }
  if (world) data["mechanism"] = Mechanism(*world, r, data, boxes, path);
  return data;
}

}  // namespace cuik
