#include "prune/fixpoint.h"

namespace cuik {

FixpointContractor::FixpointContractor(std::vector<std::unique_ptr<Contractor>> contractors,
                                       FixpointOptions options)
    : contractors_(std::move(contractors)), options_(std::move(options)) {}

ContractResult FixpointContractor::Contract(Box& box) {
  ++stats_.contractions;
  bool reduced = false;
  last_rounds_ = 0;
  size_t i = 0;
  while (i < contractors_.size() && last_rounds_ < options_.max_rounds) {
    ++last_rounds_;
    round_start_ = box;
    const ContractResult r = contractors_[i]->Contract(box);
    if (r == ContractResult::kEmpty) return ContractResult::kEmpty;
    if (r == ContractResult::kReduced) reduced = true;
    // A large gain sends the cascade back to the cheapest contractor; a stall moves it on.
    i = ShouldRepeat(round_start_, box) ? 0 : i + 1;
    if (MaxWidth(box, options_.watched) <= options_.small_sigma) break;
  }
  return reduced ? ContractResult::kReduced : ContractResult::kUnchanged;
}

bool FixpointContractor::ShouldRepeat(const Box& before, const Box& after) const {
  const bool all = options_.watched.empty();
  bool shrank = false;
  bool large = false;
  for (size_t i = 0; i < after.size(); ++i) {
    if (!all && !options_.watched[i]) continue;
    const double w_after = after[i].Width();
    const double w_before = before[i].Width();
    if (w_after > options_.small_sigma) large = true;
    if (w_before > 0 && w_after < options_.rho * w_before) shrank = true;
  }
  return shrank && large;
}

const PruneStats& FixpointContractor::stats() const {
  PruneStats sum;
  sum.contractions = stats_.contractions;
  for (const auto& c : contractors_) {
    const PruneStats& s = c->stats();
    sum.lps_solved += s.lps_solved;
    sum.simplex_pivots += s.simplex_pivots;
    sum.lp_failures += s.lp_failures;
    sum.empty_proofs += s.empty_proofs;
  }
  stats_ = sum;
  return stats_;
}

}  // namespace cuik
