#include "plan/planner_registry.h"

#include <functional>
#include <utility>

#include "plan/atlas_rrt.h"
#include "plan/atlas_rrt_star.h"
#include "plan/atlas_trrt.h"
#include "plan/atlas_astar.h"
#include "plan/atlas_gbf.h"
#include "plan/cbirrt.h"
#include "plan/ccrrt.h"
#include "plan/tangent_connect.h"

namespace cuik::plan {
namespace {

using Factory = std::function<std::unique_ptr<Planner>()>;

// One line per planner. Keep in the order `--help` should list them.
const std::vector<std::pair<std::string, Factory>>& Table() {
  static const std::vector<std::pair<std::string, Factory>> table = {
      {"atlasrrt", [] { return std::make_unique<AtlasRrt>(); }},
      {"atlasrrtstar", [] { return std::make_unique<AtlasRrtStar>(); }},
      {"atlastrrt", [] { return std::make_unique<AtlasTrrt>(); }},
      {"astar", [] { return std::make_unique<AtlasAStarPlanner>(); }},
      {"gbf", [] { return std::make_unique<AtlasGbfPlanner>(); }},
      {"ccrrt", [] { return std::make_unique<CcRrtPlanner>(); }},
      {"cbirrt", [] { return std::make_unique<CbiRrtPlanner>(); }},
      {"tbrrtconnect", [] { return std::make_unique<TangentRrtConnect>(); }},
  };
  return table;
}

}  // namespace

std::unique_ptr<Planner> MakePlanner(const std::string& name) {
  for (const auto& [n, make] : Table())
    if (n == name) return make();
  return nullptr;
}

std::vector<std::string> PlannerNames() {
  std::vector<std::string> names;
  for (const auto& entry : Table()) names.push_back(entry.first);
  return names;
}

}  // namespace cuik::plan
