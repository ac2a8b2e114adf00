// `cuik newton`: refines the centre of every box of NAME.sol to a point on the solution set with
// Newton's method, and writes the points as degenerate boxes to NAME_newton.sol.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <sstream>

#include "client/commands.h"
#include "client/problem_loader.h"
#include "diag/diagnostic.h"
#include "io/file_text.h"
#include "io/sol_format.h"
#include "numeric/newton.h"

namespace cuik {
namespace {

struct NewtonOptions {
  ProblemRequest request;
  std::string boxes;
  int iterations = 0;
};

const char* StatusName(NewtonStatus s) {
  switch (s) {
    case NewtonStatus::kConvergedInBox: return "converged in box";
    case NewtonStatus::kConvergedInDomain: return "converged in domain";
    case NewtonStatus::kConvergedOutside: return "converged outside the domain";
    case NewtonStatus::kDiverged: return "diverged";
  }
  return "?";
}

// Start point and box over all original variables from a reported box (dummies: range centre).
void StartFrom(const System& original, const SolFileBox& b, std::vector<double>* start, Box* box) {
  const std::vector<int> reported = ReportedVariables(original);
  if (b.box.size() != reported.size())
    throw InputError({}, fmt::format("a box has {} intervals but the problem reports {} variables",
                                     b.box.size(), reported.size()));
  box->resize(original.variables.size());
  for (size_t i = 0; i < original.variables.size(); ++i) (*box)[i] = original.variables[i].range;
  for (size_t k = 0; k < reported.size(); ++k) (*box)[reported[k]] = b.box[k];
  *start = Center(*box);
}

int RunNewton(const NewtonOptions& o) {
  LoadedProblem p = LoadProblem(o.request, /*prepare=*/false);
  const int iterations = o.iterations > 0 ? o.iterations
                         : p.ready.params.max_newton_iterations > 0 ? p.ready.params.max_newton_iterations : 100;
  const std::string boxes_path = o.boxes.empty() ? p.base + ".sol" : o.boxes;
  const std::vector<SolFileBox> boxes = ReadSolFile(boxes_path);
  const std::vector<int> reported = ReportedVariables(p.ready.original);
  std::ostringstream out;
  int converged = 0;
  for (size_t k = 0; k < boxes.size(); ++k) {
    std::vector<double> start;
    Box box;
    StartFrom(p.ready.original, boxes[k], &start, &box);
    const NewtonResult r = RefineWithNewton(p.ready.original, start, box, p.ready.params.epsilon, iterations);
    const bool ok = r.status == NewtonStatus::kConvergedInBox || r.status == NewtonStatus::kConvergedInDomain;
    converged += ok;
    out << (k + 1) << " (err:" << r.residual << " it:" << r.iterations << " " << StatusName(r.status) << "):{ "
        << reported.size();
    for (int v : reported) out << ' ' << p.ready.original.variables[v].name << '[' << fmt::format("{:.15g}", r.point[v]) << ','
                               << fmt::format("{:.15g}", r.point[v]) << ']';
    out << " }\n";
  }
  const std::string out_path = p.base + "_newton.sol";
  WriteTextFileAtomically(out_path, out.str());
  std::cerr << fmt::format("{}: {} of {} boxes converged (EPSILON {:g}, at most {} iterations) -> {}\n",
                           boxes_path, converged, boxes.size(), p.ready.params.epsilon, iterations, out_path);
  return 0;
}

}  // namespace

void RegisterNewtonCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<NewtonOptions>();
  CLI::App* cmd = app.add_subcommand("newton", "Refine the centres of NAME.sol's boxes to points with Newton's method");
  AddProblemOptions(*cmd, options->request);
  cmd->add_option("--boxes", options->boxes, "Box file to refine (default NAME.sol)");
  cmd->add_option("--iterations", options->iterations,
                  "Newton iterations (default MAX_NEWTON_ITERATIONS, or 100 when it is 0)");
  cmd->callback([options, exit_code] { *exit_code = RunNewton(*options); });
}

}  // namespace cuik
