#include "solve/branch_step.h"

#include <algorithm>

#include "prune/fixpoint.h"
#include "prune/krawczyk.h"
#include "prune/lp_relaxation.h"
#include "prune/propagation.h"

namespace cuik {

std::vector<bool> SizeMask(const System& system) {
  std::vector<bool> mask(system.variables.size());
  for (size_t i = 0; i < mask.size(); ++i) {
    const VariableKind k = system.variables[i].kind;
    mask[i] = (k == VariableKind::kSystem || k == VariableKind::kSecondary);
  }
  return mask;
}

namespace {

// LP savings measured on examples/planar_parallel_ws (examples/README.md): a variable narrower
// than this fraction of SIGMA gets no LP of its own, and an LP whose bound an earlier optimum
// nearly attains (within this fraction of the width) is skipped.
constexpr double kLpMinWidthOfSigma = 0.2;
constexpr double kLpAttainedFraction = 0.05;

// The reducer, and in lp the LP contractor it owns.
std::unique_ptr<FixpointContractor> MakeReducer(const System& system, const Params& params,
                                                const std::vector<bool>& size_mask,
                                                LpRelaxationContractor** lp) {
  PropagationOptions propagation;
  propagation.epsilon = params.epsilon;
  LpRelaxationOptions lp_options;
  lp_options.epsilon = params.epsilon;
  lp_options.lr2tm_q = params.lr2tm_q;
  lp_options.lr2tm_s = params.lr2tm_s;
  lp_options.time_limit_s = 0;  // the LP's iteration limit bounds the work
  lp_options.min_width = kLpMinWidthOfSigma * params.sigma;
  lp_options.attained_fraction = kLpAttainedFraction;
  lp_options.propagate_between = true;
  lp_options.optimise.resize(system.variables.size());
  for (size_t i = 0; i < system.variables.size(); ++i)
    lp_options.optimise[i] = system.variables[i].kind != VariableKind::kDummy;

  std::vector<std::unique_ptr<Contractor>> members;
  // Cheap propagation first; the LP only once propagation has stalled within a round.
  members.push_back(std::make_unique<PropagationContractor>(system, propagation));
  auto lp_contractor = std::make_unique<LpRelaxationContractor>(system, lp_options);
  *lp = lp_contractor.get();
  members.push_back(std::move(lp_contractor));
  FixpointOptions fixpoint;
  fixpoint.rho = params.rho;
  fixpoint.small_sigma = params.small_sigma;
  fixpoint.watched = size_mask;
  return std::make_unique<FixpointContractor>(std::move(members), fixpoint);
}

}  // namespace

BranchAndPruneStep::BranchAndPruneStep(const System& system, const Params& params, uint64_t seed)
    : system_(system), params_(params), seed_(seed), size_mask_(SizeMask(system)) {
  reducer_ = MakeReducer(system, params, size_mask_, &lp_);
  certifier_ = std::make_unique<KrawczykContractor>(system);
  bisector_ = std::make_unique<Bisector>(system, size_mask_, static_cast<SplitRule>(params.split_type),
                                         params.epsilon);
}

BranchAndPruneStep::~BranchAndPruneStep() = default;

bool BranchAndPruneStep::IsSolutionSized(const Box& box) const {
  return MaxWidth(box, size_mask_) <= params_.sigma;
}

StepResult BranchAndPruneStep::Process(const SearchNode& node) {
  StepResult result;
  result.box = node.box;
  const uint64_t failures_before = reducer_->stats().lp_failures;
  lp_->StartFrom(node.lp_start);
  if (reducer_->Contract(result.box) == ContractResult::kEmpty) {
    result.outcome = StepOutcome::kEmpty;
    return result;
  }
  result.reductions = reducer_->last_rounds();
  result.lp_error = reducer_->stats().lp_failures > failures_before;

  NodeRandom random(seed_, node.path);
  const bool small = IsSolutionSized(result.box);
  const int split_var = small ? -1 : bisector_->ChooseVariable(result.box, random);
  if (split_var < 0) {
    // A solution box: try to certify it (the certifier may also prove it empty).
    if (certifier_->Contract(result.box) == ContractResult::kEmpty) {
      result.outcome = StepOutcome::kEmpty;
      return result;
    }
    result.verified = certifier_->last_box_verified() || CertifyInflated(node.box, result.box);
    if (result.verified) TightenVerified(result.box);
    result.outcome = StepOutcome::kSolution;
    return result;
  }
  auto [lower, upper] = bisector_->Split(node, result.box, split_var, random);
  lower.lp_start = lp_->FinalBasis();
  upper.lp_start = lower.lp_start;
  result.children = {std::move(lower), std::move(upper)};
  result.outcome = StepOutcome::kSplit;
  return result;
}

// A reduced box can be so thin (or degenerate) that K(X) cannot fit strictly inside it. Retry on
// X inflated by a few ulps-worth, clipped to the node's box: a solution proven in that box is in
// the node's box, hence (pruning loses no solution) in X.
bool BranchAndPruneStep::CertifyInflated(const Box& node_box, Box& box) {
  Box inflated = box;
  for (size_t i = 0; i < box.size(); ++i) {
    const double d = 1e-10 * std::max(1.0, box[i].Magnitude());
    inflated[i] = Intersect(Interval(box[i].lo - d, box[i].hi + d), node_box[i]);
  }
  if (certifier_->Contract(inflated) == ContractResult::kEmpty || !certifier_->last_box_verified()) return false;
  for (size_t i = 0; i < box.size(); ++i) box[i] = Intersect(box[i], inflated[i]);
  return true;
}

// Inside a box where Krawczyk proved a unique solution, X <- X & K(X) is the interval Newton
// iteration: it converges quadratically to that solution, so a few steps take the box from where
// the LPs stalled (their optimum is only as good as the relaxation) to a few ulps. The result is
// then a function of the solution rather than of the LP path. Stops when a step gains less than
// half the width. Every step keeps the solution (K is a contractor), so an "empty" verdict, which
// rounding could give only in a degenerate box, is ignored.
void BranchAndPruneStep::TightenVerified(Box& box) {
  constexpr int kMaxSteps = 8;
  for (int step = 0; step < kMaxSteps; ++step) {
    const double before = MaxWidth(box, size_mask_);
    Box next = box;
    if (certifier_->Contract(next) == ContractResult::kEmpty) return;
    box = std::move(next);
    if (!(MaxWidth(box, size_mask_) < 0.5 * before)) return;
  }
}

const PruneStats& BranchAndPruneStep::stats() const { return reducer_->stats(); }

}  // namespace cuik
