#include "client/solve_output.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "client/json_report.h"
#include "io/file_text.h"
#include "io/sol_format.h"
#include "kinematics/samples.h"
#include "proto/convert.h"
#include "solve/branch_step.h"
#include "solve/local_driver.h"

namespace cuik {

SolveProgress ProgressOf(const v1::JobStatistics& st) {
  SolveProgress p;
  p.processed = st.boxes_processed();
  p.pending = st.pending_boxes() + st.leased_boxes();
  p.solutions = st.solutions();
  p.elapsed_seconds = st.wall_seconds();
  p.remaining_fraction = st.remaining_fraction();
  return p;
}

SolveResult ResultOfJob(const ReadyProblem& problem, WatchedJob&& job) {
  SolveResult r;
  r.solutions = std::move(job.solutions);
  r.statistics = FromProto(job.final_info.statistics());
  const System& system = problem.prepared.system;
  const std::vector<bool> mask = SizeMask(system);
  Box root(system.variables.size());
  for (size_t i = 0; i < root.size(); ++i) root[i] = system.variables[i].range;
  r.statistics.search_volume = Volume(root, mask);
  r.statistics.solutions = r.solutions.size();
  r.statistics.verified = 0;
  for (const SolutionBox& s : r.solutions) {
    r.statistics.verified += s.verified;
    r.statistics.solution_volume += Volume(s.box, mask);
    double d2 = 0;
    for (size_t i = 0; i < s.box.size(); ++i)
      if (mask[i]) d2 += s.box[i].Width() * s.box[i].Width();
    r.statistics.max_solution_diagonal = std::max(r.statistics.max_solution_diagonal, std::sqrt(d2));
  }
  SortCanonically(r.solutions, system.search, CriterionOf(problem));
  return r;
}

void WriteSolOutput(const LoadedProblem& p, const SolveResult& result, uint64_t seed, const std::string& out_path,
                    bool json) {
  SolReport report{&p.ready.original, &p.ready.prepared, &p.ready.params, &result, seed, p.cuik_path()};
  WriteTextFileAtomically(out_path, SolFileText(report));
  if (json) std::cout << JsonReport(report).dump(2) << "\n";
}

void WriteJointsOutput(const LoadedProblem& p, const SolveResult& result, const std::string& path) {
  if (!p.world) return;
  std::vector<std::vector<double>> samples;
  for (const SolutionBox& s : result.solutions)
    samples.push_back(p.world->JointsOfPoint(p.ready.prepared.map.ToOriginal(Center(s.box))));
  kinematics::WriteSamples(path, samples);
}

void PrintSummary(const LoadedProblem& p, const SolveResult& result, const std::string& out_path) {
  const SolveStatistics& st = result.statistics;
  if (p.ready.prepared.inconsistent) std::cerr << "no solution: " << p.ready.prepared.inconsistency << "\n";
  std::cerr << fmt::format("{}: {} solution boxes ({} verified), {} boxes processed, {} LPs, {:.3f} s -> {}\n",
                           p.cuik_path(), st.solutions, st.verified, st.boxes_processed, st.lps_solved,
                           st.wall_seconds, out_path);
}

}  // namespace cuik
