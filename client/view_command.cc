// `cuik view`: writes one self-contained HTML file with a WebGL viewer of boxes, atlases, trees,
// paths and the mechanism of a world animated along a path or through the solutions
// (docs/viewer.md).
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <sstream>

#include "client/commands.h"
#include "client/view_data.h"
#include "client/view_page.h"
#include "diag/diagnostic.h"
#include "io/file_text.h"

namespace cuik {
namespace {

struct ViewOptions {
  ViewRequest request;
  std::string vars;  ///< --vars X,Y,Z
  std::string out;   ///< --out
};

std::vector<std::string> SplitNames(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');)
    if (!name.empty()) names.push_back(name);
  if (names.size() > 3) throw InputError({}, "--vars takes at most three names, X,Y,Z");
  return names;
}

int RunView(ViewOptions& o) {
  o.request.variables = SplitNames(o.vars);
  const nlohmann::json data = ViewData(o.request);
  for (const std::string& v : o.request.variables) {
    bool known = false;
    for (const char* layer : {"boxes", "atlas", "tree", "path"})
      if (data.contains(layer))
        for (const auto& name : data[layer]["variables"]) known = known || name == v;
    if (!known) throw InputError({}, fmt::format("--vars: no layer has a variable '{}'", v));
  }
  const std::string page = ViewerPage(data, ViewTitle(o.request));
  WriteTextFileAtomically(o.out, page);
  std::string summary;
  for (const char* layer : {"boxes", "atlas", "tree", "path"})
    if (data.contains(layer)) summary += std::string(summary.empty() ? "" : ", ") + layer;
  if (data.contains("mechanism"))
    summary += fmt::format("{}mechanism ({} frames)", summary.empty() ? "" : ", ",
                           data["mechanism"]["frames"].size());
  std::cerr << fmt::format("{}: {} ({:.1f} MB)\n", o.out, summary, page.size() / 1e6);
  return 0;
}

}  // namespace

void RegisterViewCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Write a self-contained HTML file with a WebGL viewer: boxes, atlas, tree and path projected "
      "on three variables, and a world's mechanism animated along the path or through the boxes");
  cmd->add_option("--world", o->request.world,
                  "World file: draw its mechanism (NAME.param beside it is read)");
  cmd->add_option("--param", o->request.param_file, "Parameter file for the world");
  cmd->add_option("--set", o->request.overrides, "Override a parameter of the world")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  cmd->add_option("--boxes", o->request.boxes,
                  "Box file (.sol): solutions, drawn as boxes; "
                  "with --world and no --path, the animation frames");
  cmd->add_option("--atlas", o->request.atlas, "Atlas (.atlas): its charts");
  cmd->add_option("--tree", o->request.tree, "Planner tree (.rrt)");
  cmd->add_option("--path", o->request.path, "Path (_path.sol): drawn, and with --world animated");
  cmd->add_option("--vars", o->vars, "The variables projected first, by name: X,Y,Z");
  cmd->add_option("-o,--out", o->out, "Output HTML file")->required();
  cmd->callback([o, exit_code] { *exit_code = RunView(*o); });
}

}  // namespace cuik
