// The `cuik` subcommands. Each Register* adds a subcommand to the CLI11 app and arranges for its
// Run* to be called; Run* return the process exit code (0 ok, 2 bad input).
#pragma once

#include <CLI/CLI.hpp>

namespace cuik {

/// `cuik solve problem[.cuik]`: branch-and-prune, writes problem.sol.
void RegisterSolveCommand(CLI::App& app, int* exit_code);
/// `cuik simplify problem[.cuik]`: writes the prepared system as problem_simp.cuik.
void RegisterSimplifyCommand(CLI::App& app, int* exit_code);
/// `cuik newton problem[.cuik]`: refines the centres of problem.sol's boxes with Newton.
void RegisterNewtonCommand(CLI::App& app, int* exit_code);

/// `cuik atlas problem`: atlas by continuation from a start configuration; writes problem.atlas.
void RegisterAtlasCommand(CLI::App& app, int* exit_code);
/// `cuik plan|smooth|path-length`: planning on the solution set (writes problem_path.sol).
void RegisterPlanCommands(CLI::App& app, int* exit_code);

/// `cuik equations|fk|check`: commands on `.world` files.
void RegisterWorldCommands(CLI::App& app, int* exit_code);

/// `cuik singular-equations|add-jacobian|workspace|singularities`: singular sets.
void RegisterSingularCommands(CLI::App& app, int* exit_code);

/// `cuik view`: a self-contained HTML WebGL viewer of results and the mechanism.
void RegisterViewCommand(CLI::App& app, int* exit_code);
/// `cuik plot|plot3d|plot-atlas|plot-tree|plot-path|sort`: plots and connected components.
void RegisterPlotCommands(CLI::App& app, int* exit_code);

/// `cuik submit|watch|result|jobs|cancel`: remote job commands.
void RegisterRemoteCommands(CLI::App& app, int* exit_code);

/// Adds the options every problem-reading command shares (--param, --set).
struct ProblemRequest;
void AddProblemOptions(CLI::App& command, ProblemRequest& request);

}  // namespace cuik
