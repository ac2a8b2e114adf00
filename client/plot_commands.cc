// `cuik plot`, `cuik plot3d`, `cuik plot-atlas`, `cuik plot-tree`, `cuik plot-path`: projections
// of boxes, atlases, trees and paths on two or three variables (common/plot), written as SVG/PNG
// images, mesh files (PLY, OBJ, OFF, glTF) or Geomview `.gcl` files.
#include <fmt/format.h>

#include <array>
#include <iostream>
#include <memory>

#include "atlas/atlas_format.h"
#include "client/commands.h"
#include "client/problem_loader.h"
#include "client/sort_command.h"
#include "diag/diagnostic.h"
#include "io/file_text.h"
#include "plan/path_format.h"
#include "plan/tree_format.h"
#include "plot/atlas_scene.h"
#include "plot/box_plots.h"
#include "plot/figure_render.h"
#include "plot/plan_scenes.h"
#include "plot/scene_files.h"
#include "plot/variable_choice.h"

namespace cuik {
namespace {

constexpr uint64_t kMaxInput = 1ULL << 32;

// What every projection command takes.
struct ProjectionOptions {
  std::string input;              ///< the file plotted
  std::vector<std::string> axes;  ///< X Y [Z] as names or 1-based indices
  std::string output;             ///< output file (default from the input's name)
  std::string cost;               ///< `.cost` file (boxes)
  std::string colour_by;          ///< colour boxes by the midpoint of this variable
  std::string problem;            ///< plot-path: the problem naming the path's variables
  plot::SceneFileOptions scene;   ///< mesh and image settings
  std::vector<double> view;       ///< --view AZ,EL (degrees)
};

// "dir/name.ext" -> "dir/name" for the known extensions, keeping other names whole.
std::string Base(const std::string& path) {
  for (const char* ext : {"_path.sol", ".sol", ".atlas", ".rrt"}) {
    const std::string stripped = StripExtension(path, ext);
    if (stripped != path) return stripped;
  }
  return path;
}

std::string Name(const std::string& path) {
  const std::string base = Base(path);
  const size_t slash = base.find_last_of('/');
  return slash == std::string::npos ? base : base.substr(slash + 1);
}

std::array<int, 3> ResolveAxes(const ProjectionOptions& o, const std::vector<std::string>& names,
                               int count) {
  std::array<int, 3> v{0, 0, 0};
  for (size_t a = 0; a < o.axes.size() && a < 3; ++a)
    v[a] = plot::ResolveVariable(o.axes[a], names, count, o.input);
  return v;
}

std::string CommandLine(const std::string& command, const ProjectionOptions& o) {
  std::string line = "cuik " + command + " " + o.input;
  for (const std::string& a : o.axes) line += " " + a;
  return line;
}

int Finish(const std::string& what, const std::string& output) {
  std::cout << fmt::format("{} -> {}\n", what, output);
  return 0;
}

// Costs from --cost, or the midpoints of the --colour-by variable.
plot::BoxPlotOptions Colouring(const ProjectionOptions& o, const plot::BoxSet& set) {
  plot::BoxPlotOptions options;
  if (!o.cost.empty() && !o.colour_by.empty())
    throw InputError({o.cost, 0, 0}, "give --cost or --colour-by, not both");
  if (!o.cost.empty()) {
    options.costs = plot::ReadCostFile(o.cost, set.boxes.size());
    options.cost_label = "cost";
  } else if (!o.colour_by.empty()) {
    const int v = plot::ResolveVariable(o.colour_by, set.names, set.dimension, o.input);
    for (const SolFileBox& b : set.boxes) options.costs.push_back(b.box[v].Mid());
    options.cost_label = plot::VariableLabel(set.names, v);
  }
  return options;
}

int RunPlot(ProjectionOptions o) {
  const plot::BoxSet set = plot::ReadBoxSet(o.input);
  const std::array<int, 3> v = ResolveAxes(o, set.names, set.dimension);
  plot::BoxPlotOptions options = Colouring(o, set);
  options.title = Name(o.input);
  const std::string out = o.output.empty() ? Base(o.input) + ".svg" : o.output;
  if (!plot::IsImagePath(out))
    throw InputError({out, 0, 0}, "cuik plot writes .svg or .png (plot3d writes meshes)");
  plot::WriteFigure(plot::BoxFigure(set, v[0], v[1], options), o.scene.image, out);
  return Finish(
      fmt::format("{} boxes on {} x {}", set.boxes.size(), plot::VariableLabel(set.names, v[0]),
                  plot::VariableLabel(set.names, v[1])),
      out);
}

int WriteSceneFile(const plot::Scene& scene, ProjectionOptions& o, const std::string& command,
                   const std::string& default_suffix) {
  o.scene.name = Name(o.input);
  if (o.view.size() == 2) o.scene.view = plot::ViewAngles{o.view[0], o.view[1]};
  o.scene.command_line = CommandLine(command, o);
  const std::string out = o.output.empty() ? Base(o.input) + default_suffix : o.output;
  return Finish(plot::WriteScene(scene, out, o.scene), out);
}

int RunPlot3d(ProjectionOptions o) {
  const plot::BoxSet set = plot::ReadBoxSet(o.input);
  const plot::BoxPlotOptions options = Colouring(o, set);
  return WriteSceneFile(plot::BoxScene(set, ResolveAxes(o, set.names, set.dimension), options), o,
                        "plot3d", ".gcl");
}

int RunPlotAtlas(ProjectionOptions o) {
  const atlas::AtlasFile file = atlas::ParseAtlasText(ReadTextFile(o.input, kMaxInput), o.input);
  const std::array<int, 3> v = ResolveAxes(o, file.variables, file.atlas.ambient_dim());
  try {
    return WriteSceneFile(plot::AtlasScene(file.atlas, file.variables, v), o, "plot-atlas",
                          "_atlas.gcl");
  } catch (const std::invalid_argument& e) {
    throw InputError({o.input, 0, 0}, e.what());
  }
}

int RunPlotTree(ProjectionOptions o) {
  const plan::TreeFile file = plan::ParseTreeFile(ReadTextFile(o.input, kMaxInput), o.input);
  const std::array<int, 3> v =
      ResolveAxes(o, file.variables, static_cast<int>(file.variables.size()));
  return WriteSceneFile(plot::TreeScene(file.tree, file.variables, v), o, "plot-tree", "_rrt.gcl");
}

// A path file has no names: the problem's SYSTEM variables, in declaration order, are its columns.
std::vector<std::string> PathVariableNames(const std::string& problem) {
  if (problem.empty()) return {};
  ProblemRequest request;
  request.problem = problem;
  const LoadedProblem loaded = LoadProblem(request, /*prepare=*/false);
  std::vector<std::string> names;
  for (const Variable& v : loaded.ready.original.variables)
    if (v.kind == VariableKind::kSystem) names.push_back(v.name);
  return names;
}

int RunPlotPath(ProjectionOptions o) {
  const std::vector<std::vector<double>> points =
      plan::ParsePathFile(ReadTextFile(o.input, kMaxInput), o.input);
  if (points.empty()) throw InputError({o.input, 0, 0}, "the path has no points");
  const int count = static_cast<int>(points[0].size());
  const std::vector<std::string> names = PathVariableNames(o.problem);
  if (!names.empty() && static_cast<int>(names.size()) != count)
    throw InputError({o.input, 0, 0},
                     fmt::format("has {} values per point but {} has {} system variables", count,
                                 o.problem, names.size()));
  return WriteSceneFile(plot::PathScene(points, names, ResolveAxes(o, names, count)), o,
                        "plot-path", "_path.gcl");
}

// The options shared by every projection command; n_axes is 2 or 3.
CLI::App* AddProjection(CLI::App& app, const std::string& name, const std::string& help,
                        const std::string& input_help, int n_axes,
                        std::shared_ptr<ProjectionOptions> o) {
  CLI::App* cmd = app.add_subcommand(name, help);
  cmd->add_option("input", o->input, input_help)->required();
  cmd->add_option("variables", o->axes,
                  n_axes == 2 ? "X Y: the variables (names or 1-based indices)"
                              : "X Y Z: the variables (names or 1-based indices)")
      ->required()
      ->expected(n_axes);
  cmd->add_option("--width", o->scene.image.width, "Image width in pixels (.svg, .png)")
      ->check(CLI::Range(100, 8000));
  cmd->add_option("--height", o->scene.image.height, "Image height in pixels (.svg, .png)")
      ->check(CLI::Range(100, 8000));
  if (n_axes == 3) {
    cmd->add_option("--radius", o->scene.mesh.tube_radius,
                    "Radius of the tubes drawn for segments and paths in meshes (default 0.3% of "
                    "the plot's size)");
    cmd->add_option(
        "--min-side", o->scene.mesh.min_side,
        "Boxes thinner than this are thickened in meshes (default 0.1% of the plot's size)");
    cmd->add_option("--view", o->view,
                    "With --out .svg/.png: a shaded 3-D view of X, Y, Z from azimuth,elevation in "
                    "degrees (e.g. "
                    "35,25) instead of the 2-D view of X, Y")
        ->expected(2)
        ->delimiter(',');
  }
  return cmd;
}

template <typename Run>
void Bind(CLI::App* cmd, std::shared_ptr<ProjectionOptions> o, int* exit_code, Run run) {
  cmd->callback([o, exit_code, run] { *exit_code = run(*o); });
}

}  // namespace

void RegisterPlotCommands(CLI::App& app, int* exit_code) {
  auto plot2 = std::make_shared<ProjectionOptions>();
  CLI::App* cmd =
      AddProjection(app, "plot", "2-D projection of the boxes of a .sol file, as SVG or PNG",
                    "Box file (.sol)", 2, plot2);
  cmd->add_option("-o,--out", plot2->output, "Image file, .svg or .png (default NAME.svg)");
  cmd->add_option("--cost", plot2->cost, "Colour the boxes by a .cost file (one number per box)");
  cmd->add_option("--colour-by", plot2->colour_by,
                  "Colour the boxes by the midpoint of this variable (name or index)");
  Bind(cmd, plot2, exit_code, RunPlot);

  auto plot3 = std::make_shared<ProjectionOptions>();
  cmd = AddProjection(app, "plot3d", "3-D projection of the boxes of a .sol file as box meshes",
                      "Box file (.sol)", 3, plot3);
  cmd->add_option("-o,--out", plot3->output,
                  std::string("Output: ") + plot::kSceneExtensions + " (default NAME.gcl)");
  cmd->add_option("--cost", plot3->cost, "Colour the boxes by a .cost file (one number per box)");
  cmd->add_option("--colour-by", plot3->colour_by,
                  "Colour the boxes by the midpoint of this variable (name or index)");
  Bind(cmd, plot3, exit_code, RunPlot3d);

  auto atlas = std::make_shared<ProjectionOptions>();
  cmd = AddProjection(
      app, "plot-atlas",
      "3-D projection of an atlas: chart polygons (2-D manifolds) or segments (1-D), coloured by "
      "state (closed, open, frontier, singular)",
      "Atlas file (.atlas)", 3, atlas);
  cmd->add_option("-o,--out", atlas->output,
                  std::string("Output: ") + plot::kSceneExtensions + " (default NAME_atlas.gcl)");
  Bind(cmd, atlas, exit_code, RunPlotAtlas);

  auto tree = std::make_shared<ProjectionOptions>();
  cmd = AddProjection(
      app, "plot-tree",
      "3-D projection of a planner's tree (.rrt): a segment from each node to its parent",
      "Tree file (.rrt)", 3, tree);
  cmd->add_option("-o,--out", tree->output,
                  std::string("Output: ") + plot::kSceneExtensions + " (default NAME_rrt.gcl)");
  Bind(cmd, tree, exit_code, RunPlotTree);

  auto path = std::make_shared<ProjectionOptions>();
  cmd = AddProjection(app, "plot-path", "3-D projection of a path (_path.sol) as a tube",
                      "Path file (NAME_path.sol)", 3, path);
  cmd->add_option("-o,--out", path->output,
                  std::string("Output: ") + plot::kSceneExtensions + " (default NAME_path.gcl)");
  cmd->add_option(
      "--problem", path->problem,
      "The problem (.cuik or .world) whose system variables the path holds, to name variables");
  Bind(cmd, path, exit_code, RunPlotPath);

  RegisterSortCommand(app, exit_code);
}

}  // namespace cuik
