// `cuik simplify`: prints the system the solver works on, as a valid `.cuik` file.
#include <iostream>
#include <memory>
#include <sstream>

#include "client/commands.h"
#include "client/problem_loader.h"
#include "expr/cuik_writer.h"
#include "io/file_text.h"

namespace cuik {
namespace {

struct SimplifyOptions {
  ProblemRequest request;
  std::string output;
};

int RunSimplify(const SimplifyOptions& o) {
  LoadedProblem p = LoadProblem(o.request);
  std::ostringstream text;
  text << "% Simplified from " << p.cuik_path() << " (SIMPLIFICATION_LEVEL " << p.ready.params.simplification_level
       << ", DUMMIFY " << p.ready.params.dummify << ")\n";
  if (p.ready.prepared.inconsistent) text << "% INCONSISTENT: " << p.ready.prepared.inconsistency << "\n";
  text << p.ready.prepared.DescribeMapping(p.ready.original);
  WriteCuik(p.ready.prepared.system, text);
  const std::string out = o.output.empty() ? p.base + "_simp.cuik" : o.output;
  if (out == "-") {
    std::cout << text.str();
  } else {
    WriteTextFileAtomically(out, text.str());
    std::cerr << p.cuik_path() << ": " << p.ready.original.variables.size() << " variables, "
              << p.ready.original.equations.size() << " equations -> " << p.ready.prepared.system.variables.size()
              << " variables, " << p.ready.prepared.system.equations.size() << " equations in " << out << "\n";
  }
  return 0;
}

}  // namespace

void RegisterSimplifyCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<SimplifyOptions>();
  CLI::App* cmd = app.add_subcommand("simplify", "Write the simplified, dummified system as NAME_simp.cuik");
  AddProblemOptions(*cmd, options->request);
  cmd->add_option("-o,--output", options->output, "Output path ('-' for stdout; default NAME_simp.cuik)");
  cmd->callback([options, exit_code] { *exit_code = RunSimplify(*options); });
}

}  // namespace cuik
