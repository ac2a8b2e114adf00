// `cuik sort problem.sol [--tolerance t] [--circular a,b]`: writes problem_1.sol, problem_2.sol,
// ... (one per connected component, in the order of their first box; boxes in depth-first order
// of a spanning tree, see components.h) and prints how many boxes each has. Circular variables
// are those the echoed problem declares with `~` (FORMATS.md §1.2), plus any given with
// --circular.
#include "client/sort_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <iostream>
#include <memory>
#include <regex>
#include <set>
#include <sstream>

#include "diag/diagnostic.h"
#include "io/file_text.h"
#include "plot/box_plots.h"
#include "plot/components.h"
#include "plot/variable_choice.h"

namespace cuik {
namespace {

struct SortOptions {
  std::string input;                  ///< the `.sol` file
  double tolerance = 1e-3;            ///< widening of the intervals
  std::vector<std::string> circular;  ///< extra circular variables (names or indices)
  bool no_circular = false;           ///< ignore the `~` declarations
};

// Shortest text that reads back as the same double, so sorting never widens a box.
std::string Exact(double v) {
  char text[64];
  const auto [end, error] = std::to_chars(text, text + sizeof text, v);
  return error == std::errc() ? std::string(text, end) : fmt::format("{}", v);
}

std::string BoxLine(const SolFileBox& b, int index) {
  std::string line = fmt::format("{}:{}{{ {}", index, b.verified ? "<S> " : "", b.box.size());
  for (size_t i = 0; i < b.box.size(); ++i)
    line += fmt::format(" {}[{},{}]", i < b.names.size() ? b.names[i] : "", Exact(b.box[i].lo),
                        Exact(b.box[i].hi));
  return line + " }\n";
}

int RunSort(const SortOptions& o) {
  const std::string text = ReadTextFile(o.input, 1ULL << 32);
  const plot::BoxSet set = plot::ParseBoxSet(text, o.input);
  if (!(o.tolerance >= 0)) throw InputError({o.input, 0, 0}, "the tolerance must be >= 0");
  plot::ComponentOptions options;
  options.tolerance = o.tolerance;
  options.circular.assign(set.dimension, false);
  if (!o.no_circular)
    for (const std::string& name : CircularVariablesInSol(text))
      for (int i = 0; i < set.dimension; ++i)
        if (i < static_cast<int>(set.names.size()) && set.names[i] == name)
          options.circular[i] = true;
  for (const std::string& spec : o.circular)
    options.circular[plot::ResolveVariable(spec, set.names, set.dimension, o.input)] = true;

  std::vector<Box> boxes;
  boxes.reserve(set.boxes.size());
  for (const SolFileBox& b : set.boxes) boxes.push_back(b.box);
  const plot::Components c = plot::ConnectedComponents(boxes, options);

  std::string circular_list;
  for (int i = 0; i < set.dimension; ++i)
    if (options.circular[i])
      circular_list += (circular_list.empty() ? "" : ", ") + plot::VariableLabel(set.names, i);
  std::cout << fmt::format(
      "{}: {} boxes, {} connected component{} (tolerance {:g}, circular variables: {})\n", o.input,
      boxes.size(), c.count, c.count == 1 ? "" : "s", o.tolerance,
      circular_list.empty() ? "none" : circular_list);
  const std::string base = StripExtension(o.input, ".sol");
  const std::vector<std::vector<int>>& members = c.members;
  for (int k = 0; k < c.count; ++k) {
    std::string out = fmt::format(
        "% Component {} of {} of {} (cuik sort, tolerance {:g}): {} boxes.\n"
        "% Each line starts with the box's index in {}.\n",
        k + 1, c.count, o.input, o.tolerance, members[k].size(), o.input);
    for (int b : members[k]) out += BoxLine(set.boxes[b], b + 1);
    const std::string path = fmt::format("{}_{}.sol", base, k + 1);
    WriteTextFileAtomically(path, out);
    std::cout << fmt::format("  {}: {} boxes\n", path, members[k].size());
  }
  return 0;
}

}  // namespace

std::vector<std::string> CircularVariablesInSol(const std::string& sol_text) {
  const size_t end = sol_text.find("\nSOLUTIONS");
  std::istringstream in(sol_text.substr(0, end));
  static const std::regex kDeclaration(R"(^\s*([A-Za-z_][A-Za-z0-9_]*)\s*~\s*\[)");
  std::set<std::string> names;
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, kDeclaration)) names.insert(m[1]);
  return {names.begin(), names.end()};
}

void RegisterSortCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<SortOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sort",
      "Connected components of the boxes of a .sol file; writes NAME_1.sol, NAME_2.sol, ...");
  cmd->add_option("input", o->input, "Box file (.sol)")->required();
  cmd->add_option("--tolerance", o->tolerance,
                  "Boxes closer than this on every variable are connected (default 1e-3)");
  cmd->add_option("--circular", o->circular,
                  "Also treat these variables (names or 1-based indices) as angles of period 2*pi; "
                  "variables "
                  "declared with `~` in the problem the .sol echoes are circular anyway")
      ->delimiter(',');
  cmd->add_flag("--no-circular", o->no_circular, "Ignore the `~` declarations in the .sol");
  cmd->callback([o, exit_code] { *exit_code = RunSort(*o); });
}

}  // namespace cuik
