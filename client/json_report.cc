#include "client/json_report.h"

#include "prepare/prepare.h"

namespace cuik {
namespace {

nlohmann::json StatisticsJson(const SolveStatistics& st) {
  return {{"boxes_processed", st.boxes_processed}, {"empty_boxes", st.empty_boxes},
          {"bisections", st.bisections},           {"solutions", st.solutions},
          {"verified", st.verified},               {"lp_error_boxes", st.lp_error_boxes},
          {"reductions", st.reductions},           {"lps_solved", st.lps_solved},
          {"simplex_pivots", st.simplex_pivots},
          {"lp_failures", st.lp_failures},         {"max_depth", st.max_depth},
          {"threads", st.threads},                 {"wall_seconds", st.wall_seconds},
          {"cpu_seconds", st.cpu_seconds},         {"search_volume", st.search_volume},
          {"solution_volume", st.solution_volume}, {"stopped_early", st.stopped_early}};
}

}  // namespace

nlohmann::json JsonReport(const SolReport& r) {
  nlohmann::json j;
  j["problem"] = r.input_name;
  j["seed"] = r.seed;
  nlohmann::json names = nlohmann::json::array();
  const std::vector<int> reported = ReportedVariables(*r.original);
  for (int v : reported) names.push_back(r.original->variables[v].name);
  j["variables"] = names;
  nlohmann::json sols = nlohmann::json::array();
  int k = 0;
  for (const SolutionBox& s : r.result->solutions) {
    const ReportedBox b = ReportBox(*r.original, reported, *r.prepared, s);
    nlohmann::json box = nlohmann::json::array();
    for (const Interval& x : b.box) box.push_back({x.lo, x.hi});
    nlohmann::json entry = {{"index", ++k},         {"box", box},
                            {"error", b.error},     {"verified", b.verified},
                            {"lp_error", b.lp_error}, {"seconds", b.seconds}};
    if (r.original->search == SearchOrder::kMinimize) entry["criterion"] = b.criterion;
    sols.push_back(entry);
  }
  j["solutions"] = sols;
  j["statistics"] = StatisticsJson(r.result->statistics);
  return j;
}

}  // namespace cuik
