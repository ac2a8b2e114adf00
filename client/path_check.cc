#include "client/path_check.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iostream>
#include <limits>
#include <memory>

#include "client/atlas_problem.h"
#include "client/plan_query.h"
#include "io/file_text.h"
#include "numeric/matrix_equation.h"
#include "plan/path_format.h"

namespace cuik {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

bool IsPathFile(const std::string& file) {
  return EndsWith(file, "_path.sol") || EndsWith(file, "_path_s.sol") || EndsWith(file, "_traj.sol");
}

int CheckPathFile(const ProblemRequest& request, const std::string& file, double tolerance,
                  double max_step_deltas, const SingularMarginOptions* singular) {
  const std::unique_ptr<AtlasProblem> p = LoadAtlasProblem(request, /*with_collisions=*/true);
  const bool measured = singular && !singular->inputs.empty();
  const auto measure = measured ? MakeForwardMeasure(*p, singular->inputs) : nullptr;
  double smallest_sigma = std::numeric_limits<double>::infinity();
  size_t smallest_at = 0;
  const Params& params = p->loaded.ready.params;
  if (tolerance <= 0) tolerance = params.epsilon;
  const double max_step = max_step_deltas * params.delta;
  const auto rows = plan::ParsePathFile(ReadTextFile(file, uint64_t{256} << 20), file);
  int failures = 0;
  double longest = 0;
  Eigen::VectorXd previous;
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double> original = OriginalPointOfPathRow(*p, rows[i]);
    const double residual = MaxResidualWithMatrices(p->loaded.ready.original, original);
    const std::vector<double> y = p->prepared.map.ToSimplified(original);
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
    const bool in_domain = p->equations->InDomain(x, params.epsilon);
    const bool free = !p->options.valid || p->options.valid(x);
    const double step = i == 0 ? 0.0 : p->equations->topology().Distance(x, previous);
    longest = std::max(longest, step);
    previous = x;
    const double sigma = measure ? measure->SmallestSingularValue(x) : 0.0;
    if (measure && sigma < smallest_sigma) smallest_sigma = sigma, smallest_at = i;
    const bool regular = !measure || sigma >= singular->margin;
    const bool ok = residual <= tolerance && in_domain && free && step <= max_step && regular;
    failures += !ok;
    if (!ok)
      std::cout << fmt::format("point {}: residual {:.3g}{}{}{}{}{}\n", i, residual,
                               residual <= tolerance ? "" : " VIOLATES THE EQUATIONS",
                               in_domain ? "" : "; OUTSIDE THE DOMAIN", free ? "" : "; COLLIDES",
                               step <= max_step ? "" : fmt::format("; STEP {:.4g} > {:.4g}", step, max_step),
                               regular ? "" : fmt::format("; NEAR SINGULAR (sigma_min {:.4g} < {:g})", sigma,
                                                          singular->margin));
  }
  std::cout << fmt::format("{}: {} points, {} failing (tolerance {:g}{}); longest step {:.4g} (limit "
                           "{:g} = {:g} DELTA)\n",
                           file, rows.size(), failures, tolerance, p->collisions ? ", collisions checked" : "",
                           longest, max_step, max_step_deltas);
  if (measure && !rows.empty())
    std::cout << fmt::format("smallest sigma_min {:.6g} at point {} (margin {:g}, inputs {})\n", smallest_sigma,
                             smallest_at, singular->margin, fmt::join(singular->inputs, ","));
  return failures == 0 && !rows.empty() ? 0 : 1;
}

}  // namespace cuik
