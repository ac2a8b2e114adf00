// The `cuik` command-line front door.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "client/commands.h"
#include "client/job_client.h"
#include "diag/diagnostic.h"

int main(int argc, char** argv) {
  CLI::App app{"Cuik: kinematic analysis of closed-chain multibody systems by branch-and-prune"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Log more detail to stderr");
  int exit_code = 0;
  cuik::RegisterSolveCommand(app, &exit_code);
  cuik::RegisterSimplifyCommand(app, &exit_code);
  cuik::RegisterNewtonCommand(app, &exit_code);
  cuik::RegisterWorldCommands(app, &exit_code);
  cuik::RegisterAtlasCommand(app, &exit_code);
  cuik::RegisterPlanCommands(app, &exit_code);
  cuik::RegisterRemoteCommands(app, &exit_code);
  cuik::RegisterSingularCommands(app, &exit_code);
  cuik::RegisterViewCommand(app, &exit_code);
  cuik::RegisterPlotCommands(app, &exit_code);
  app.parse_complete_callback([&] { spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::warn); });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const cuik::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const cuik::ClientError& e) {
    std::cerr << "cuik: " << e.what() << "\n";
    return e.code() == grpc::StatusCode::INVALID_ARGUMENT ? 2 : 1;
  } catch (const std::exception& e) {
    std::cerr << "cuik: internal error: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
