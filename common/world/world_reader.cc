#include "world/world_reader.h"

#include <filesystem>
#include <queue>

#include "world/file_access.h"
#include "world/world_parser.h"

namespace cuik::world {

namespace {

// A free joint from the ground to every link no joint chain reaches (connection links excepted:
// their pose follows from the links they join), as the original's kinematic tree builder does.
void AddFreeJoints(World& w) {
  const int n = static_cast<int>(w.links.size());
  std::vector<std::vector<int>> neighbours(n);
  for (const Joint& j : w.joints) {
    neighbours[j.link_a].push_back(j.link_b);
    neighbours[j.link_b].push_back(j.link_a);
  }
  std::vector<bool> reached(n, false);
  std::queue<int> frontier;
  reached[0] = true;
  frontier.push(0);
  while (!frontier.empty()) {
    const int l = frontier.front();
    frontier.pop();
    for (int next : neighbours[l])
      if (!reached[next]) {
        reached[next] = true;
        frontier.push(next);
      }
  }
  for (int l = 1; l < n; ++l) {
    if (reached[l] || w.links[l].kind == LinkKind::kConnection) continue;
    Joint free;
    free.kind = JointKind::kFree;
    free.link_a = 0;
    free.link_b = l;
    free.where = w.links[l].where;
    w.joints.push_back(std::move(free));
  }
}

}  // namespace

World ParseWorld(std::string_view text, const std::string& file, const Params& params) {
  if (text.size() > kMaxWorldFileBytes)
    throw InputError({file, 0, 0}, "world text too large (" + std::to_string(text.size()) +
                                       " bytes; at most " + std::to_string(kMaxWorldFileBytes) +
                                       ")");
  WorldBuild build(params, file);
  std::error_code ec;
  build.include_stack.push_back(std::filesystem::weakly_canonical(file, ec).string());
  FileParser(build, std::string(text), file, "", 0).Parse();
  World& w = build.world;
  if (w.links.empty())
    throw InputError({file, 1, 1}, "the world declares no link (the first link is the ground)");
  AddFreeJoints(w);
  w.collisions = build.collisions.Pairs();
  w.source_file = file;
  w.source_text = std::string(text);
  return std::move(w);
}

World ReadWorldFile(const std::string& path, const Params& params) {
  const std::string text = ReadFileLimited(path, kMaxWorldFileBytes, "world", {path, 0, 0});
  return ParseWorld(text, path, params);
}

}  // namespace cuik::world
