// Times equation generation for large mechanisms: a ladder of planar four-bar loops with
// `links` links (about links/2 loops), from the world model to a prepared system.
//
//   cuik_world_bench [--links N] [--repeat R]
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "expr/cuik_parser.h"
#include "kinematics/mechanism.h"
#include "kinematics/world_system.h"
#include "prepare/prepare.h"
#include "world/world_reader.h"

namespace {

using Clock = std::chrono::steady_clock;
using cuik::world::JointKind;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

cuik::world::Joint RevoluteZ(int a, const Eigen::Vector3d& pa, int b, const Eigen::Vector3d& pb) {
  cuik::world::Joint j;
  j.kind = JointKind::kRevolute;
  j.link_a = a, j.link_b = b;
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  j.points = {pa, pa + z, pb, pb + z};
  return j;
}

// Rungs stacked on the ground: each storey adds two uprights (left, right) and a rung joining
// them, closing one four-bar loop per storey.
cuik::world::World Ladder(int links) {
  cuik::world::World w;
  w.links.push_back({});
  w.links[0].name = "ground";
  int left = 0, right = 0;
  for (int storey = 0; static_cast<int>(w.links.size()) + 3 <= links; ++storey) {
    const int l = static_cast<int>(w.links.size());
    for (const char* side : {"left", "right", "rung"}) {
      cuik::world::Link link;
      link.name = std::string(side) + std::to_string(storey);
      w.links.push_back(link);
    }
    const Eigen::Vector3d top(0, 1, 0), origin(0, 0, 0), rung_end(2, 0, 0);
    w.joints.push_back(RevoluteZ(left, storey ? top : origin, l, origin));
    w.joints.push_back(RevoluteZ(right, storey ? top : rung_end, l + 1, origin));
    w.joints.push_back(RevoluteZ(l, top, l + 2, origin));
    w.joints.push_back(RevoluteZ(l + 2, rung_end, l + 1, top));
    left = l, right = l + 1;
  }
  return w;
}

std::string Point(const Eigen::Vector3d& p) {
  return "(" + std::to_string(p.x()) + "," + std::to_string(p.y()) + "," + std::to_string(p.z()) + ")";
}

// The same mechanism as `.world` text, with a cylinder per link, for timing the reader.
std::string LadderText(const cuik::world::World& w) {
  std::string text = "[LINKS]\n ground\n";
  for (size_t l = 1; l < w.links.size(); ++l)
    text += " " + w.links[l].name + " : cylinder 0.05 (0,0,0) (1,0,0)\n";
  text += "[JOINTS]\n";
  for (const cuik::world::Joint& j : w.joints)
    text += " revolute: " + w.links[j.link_a].name + " " + Point(j.points[0]) + " " +
            Point(j.points[1]) + " " + w.links[j.link_b].name + " " + Point(j.points[2]) + " " +
            Point(j.points[3]) + "\n";
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Equation generation benchmark"};
  int links = 50, repeat = 5;
  app.add_option("--links", links, "Links in the mechanism")->capture_default_str();
  app.add_option("--repeat", repeat, "Repetitions (the best is reported)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const cuik::world::World world = Ladder(links);
  const std::string world_text = LadderText(world);
  double best_read = 1e9, best_generate = 1e9, best_text = 1e9, best_prepare = 1e9;
  size_t variables = 0, equations = 0, prepared_vars = 0;
  for (int r = 0; r < repeat; ++r) {
    const cuik::Params params;
    auto t0 = Clock::now();
    const cuik::world::World read = cuik::world::ParseWorld(world_text, "ladder.world", params);
    best_read = std::min(best_read, Seconds(t0));
    if (read.joints.size() != world.joints.size()) return 1;
    t0 = Clock::now();
    const cuik::kinematics::Mechanism mechanism(world);
    const auto generated =
        cuik::kinematics::GenerateSystem(mechanism, cuik::Representation::kLinks, params);
    best_generate = std::min(best_generate, Seconds(t0));
    t0 = Clock::now();
    const std::string text = cuik::kinematics::GeneratedCuikText(generated);
    const cuik::System parsed = cuik::ParseCuik(text, "ladder.cuik", params);
    best_text = std::min(best_text, Seconds(t0));
    t0 = Clock::now();
    const cuik::PreparedSystem prepared = cuik::Prepare(parsed, params);
    best_prepare = std::min(best_prepare, Seconds(t0));
    variables = parsed.variables.size(), equations = parsed.equations.size();
    prepared_vars = prepared.system.variables.size();
  }
  std::printf("ladder of %zu links, %zu joints, %zu loops: %zu variables, %zu equations "
              "(%zu variables after preparation)\n",
              world.links.size(), world.joints.size(), world.joints.size() - world.links.size() + 1,
              variables, equations, prepared_vars);
  std::printf("  read the .world text (%zu bytes):      %8.3f ms\n", world_text.size(), best_read * 1e3);
  std::printf("  generate (tree, geometry, equations): %8.3f ms\n", best_generate * 1e3);
  std::printf("  write .cuik text and parse it back:  %8.3f ms\n", best_text * 1e3);
  std::printf("  prepare (simplify, dummify):          %8.3f ms\n", best_prepare * 1e3);
  std::printf("  total:                                %8.3f ms (best of %d)\n",
              (best_read + best_generate + best_text + best_prepare) * 1e3, repeat);
  return 0;
}
