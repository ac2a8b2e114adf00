#include "client/commands.h"
#include "client/problem_loader.h"

namespace cuik {

void AddProblemOptions(CLI::App& command, ProblemRequest& request) {
  command.add_option("problem", request.problem, "Problem file (name, name.cuik or name.world)")->required();
  command.add_option("--param", request.param_file,
                     "Parameter file (default: name.param beside the problem, if present)");
  command.add_option("--set", request.overrides, "Override a parameter, e.g. --set SIGMA=0.05")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);  // one KEY=VALUE per --set: `--set A=1 robot` leaves robot alone
}

}  // namespace cuik
