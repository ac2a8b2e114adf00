#include "prune/propagation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cuik {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool UsedByPropagation(const Equation& eq) { return eq.role != EquationRole::kVelocity; }

// A NaN bound (e.g. from inf - inf deep inside an unbounded box) says nothing: widen it to the
// infinite bound so that no NaN is ever mistaken for an empty interval.
Interval Safe(Interval x) {
  if (std::isnan(x.lo)) x.lo = -kInf;
  if (std::isnan(x.hi)) x.hi = kInf;
  return x;
}

// Proven empty: lo > hi with both bounds real numbers (a NaN never proves anything).
bool ProvenEmpty(const Interval& x) { return x.lo > x.hi; }

Interval BaseImage(FactorKind kind, const Interval& x) {
  switch (kind) {
    case FactorKind::kPower:
      return x;
    case FactorKind::kSin:
      return Sin(x);
    case FactorKind::kCos:
      return Cos(x);
    case FactorKind::kTan:
      return Tan(x);
    case FactorKind::kExp:
      return Exp(x);
    case FactorKind::kPwp:
      return Pwp(x);
  }
  return Interval::Entire();
}

Interval LibraryInverseTrig(FactorKind kind, const Interval& y, const Interval& x) {
  return kind == FactorKind::kSin ? InverseSinInto(y, x) : InverseCosInto(y, x);
}

// sin/cos projection that also works when x reaches or crosses a branch end, where the library
// inverse returns x unchanged. x is cut into pieces around the (approximate) branch ends; the
// inner pieces get the library inverse, the small end pieces only a forward check. Any partition
// of x gives a sound hull, so the cut points need no rigour.
Interval InverseTrigInto(FactorKind kind, const Interval& y, const Interval& x) {
  const Interval direct = LibraryInverseTrig(kind, y, x);
  constexpr double kPi = std::numbers::pi;
  if (!(direct == x) || !x.IsBounded() || x.Width() > 4 * kPi) return direct;
  const double offset = kind == FactorKind::kSin ? kPi / 2 : 0.0;  // branch ends: offset + k*pi
  Interval hull = Interval::Empty();
  auto add_piece = [&](const Interval& piece, bool at_branch_end) {
    if (piece.IsEmpty()) return;
    const Interval r = at_branch_end ? piece : LibraryInverseTrig(kind, y, piece);
    if (!(r == piece)) {
      hull = Hull(hull, r);
      return;
    }
    // The library could not help on this piece: keep it unless its image misses y.
    const Interval image = kind == FactorKind::kSin ? Sin(piece) : Cos(piece);
    if (!ProvenEmpty(Intersect(image, y))) hull = Hull(hull, piece);
  };
  double start = x.lo;
  for (double k = std::floor((x.lo - offset) / kPi); offset + k * kPi <= x.hi + 1.0; k += 1.0) {
    const double end = offset + k * kPi;
    const double margin = 1e-8 + 1e-14 * std::fabs(end);
    const double cut_lo = std::max(start, end - margin);
    const double cut_hi = std::min(x.hi, end + margin);
    if (cut_lo > cut_hi) continue;  // this end is outside x
    add_piece({start, cut_lo}, false);
    add_piece({cut_lo, cut_hi}, true);
    start = cut_hi;
  }
  add_piece({start, x.hi}, false);
  return Intersect(hull, x);
}

// Values of x in x_range whose g(x) lies in base_allowed; x_range when g has no inverse here.
Interval InverseBaseInto(FactorKind kind, const Interval& base_allowed, const Interval& x_range) {
  switch (kind) {
    case FactorKind::kPower:
      return Intersect(base_allowed, x_range);
    case FactorKind::kSin:
    case FactorKind::kCos:
      return InverseTrigInto(kind, base_allowed, x_range);
    case FactorKind::kExp:
      return InverseExpInto(base_allowed, x_range);
    case FactorKind::kTan:  // no inverse: the forward check still applies
    case FactorKind::kPwp:
      return x_range;
  }
  return x_range;
}

// True when the side shrank enough to be worth re-propagating.
bool SignificantGain(const Interval& before, const Interval& after, double min_relative_gain) {
  if (before == after) return false;
  if (!before.IsBounded()) return true;
  return after.Width() < (1.0 - min_relative_gain) * before.Width();
}

}  // namespace

PropagationContractor::PropagationContractor(const System& system, PropagationOptions options)
    : options_(options), num_vars_(static_cast<int>(system.variables.size())) {
  std::vector<std::vector<int>> eqs_of_var(num_vars_);
  size_t longest = 1;
  eq_term_start_.push_back(0);
  term_factor_start_.push_back(0);
  for (const Equation& eq : system.equations) {
    if (!UsedByPropagation(eq)) continue;
    const int e = static_cast<int>(eq_relation_.size());
    eq_relation_.push_back(AllowedRange(eq));
    longest = std::max(longest, eq.terms.size());
    for (const Monomial& m : eq.terms) {
      term_coefficient_.push_back(m.coefficient);
      longest = std::max(longest, m.factors.size());
      for (const Factor& f : m.factors) {
        factors_.push_back({f.var, f.kind, f.exponent});
        auto& list = eqs_of_var[f.var];
        if (list.empty() || list.back() != e) list.push_back(e);
      }
      term_factor_start_.push_back(static_cast<int>(factors_.size()));
    }
    eq_term_start_.push_back(static_cast<int>(term_coefficient_.size()));
  }
  var_eq_start_.push_back(0);
  for (const auto& list : eqs_of_var) {
    var_eqs_.insert(var_eqs_.end(), list.begin(), list.end());
    var_eq_start_.push_back(static_cast<int>(var_eqs_.size()));
  }
  const size_t num_eqs = eq_relation_.size();
  factor_base_.resize(factors_.size());
  factor_image_.resize(factors_.size());
  term_image_.resize(term_coefficient_.size());
  prefix_.resize(longest + 1);
  suffix_.resize(longest + 1);
  before_.resize(num_vars_);
  touched_.reserve(num_vars_);
  touched_mark_.assign(num_vars_, 0);
  queue_.resize(num_eqs);
  queued_.assign(num_eqs, 0);
}

void PropagationContractor::Enqueue(int e) {
  if (queued_[e]) return;
  queued_[e] = 1;
  queue_[(queue_head_ + queue_size_) % queue_.size()] = e;
  ++queue_size_;
}

bool PropagationContractor::Forward(int e, const Box& box) {
  Interval sum(0.0);
  for (int t = eq_term_start_[e]; t < eq_term_start_[e + 1]; ++t) {
    Interval product(term_coefficient_[t]);
    for (int f = term_factor_start_[t]; f < term_factor_start_[t + 1]; ++f) {
      const FlatFactor& factor = factors_[f];
      factor_base_[f] = Safe(BaseImage(factor.kind, box[factor.var]));
      factor_image_[f] = Safe(Pow(factor_base_[f], factor.exponent));
      product = Safe(product * factor_image_[f]);
    }
    term_image_[t] = product;
    sum = Safe(sum + product);
  }
  return !ProvenEmpty(Intersect(sum, eq_relation_[e]));
}

PropagationContractor::Revise PropagationContractor::NarrowFactor(int f, const Interval& allowed,
                                                                  Box& box) {
  const FlatFactor& factor = factors_[f];
  const Interval image = Intersect(allowed, factor_image_[f]);
  if (ProvenEmpty(image)) return Revise::kEmpty;
  const Interval x = box[factor.var];
  Interval narrowed;
  if (factor.kind == FactorKind::kPower) {
    narrowed = Safe(InversePowInto(image, factor.exponent, x));
  } else {
    // g(x)^n: first the allowed values of g(x), then of x.
    const Interval base = Safe(InversePowInto(image, factor.exponent, factor_base_[f]));
    if (ProvenEmpty(base)) return Revise::kEmpty;
    narrowed = Safe(InverseBaseInto(factor.kind, base, x));
  }
  narrowed = Intersect(x, narrowed);
  if (ProvenEmpty(narrowed)) return Revise::kEmpty;
  if (narrowed == x || x.Width() < options_.epsilon) return Revise::kDone;
  if (!touched_mark_[factor.var]) {
    touched_mark_[factor.var] = 1;
    touched_.push_back(factor.var);
    before_[factor.var] = x;
  }
  box[factor.var] = narrowed;
  return Revise::kDone;
}

PropagationContractor::Revise PropagationContractor::Backward(int e, Box& box) {
  const int first = eq_term_start_[e];
  const int count = eq_term_start_[e + 1] - first;
  // Sum of the other terms of term i = prefix_[i] + suffix_[i + 1], without the cancellation loss
  // of subtracting term i from the total.
  prefix_[0] = Interval(0.0);
  for (int i = 0; i < count; ++i) prefix_[i + 1] = Safe(prefix_[i] + term_image_[first + i]);
  suffix_[count] = Interval(0.0);
  for (int i = count - 1; i >= 0; --i) suffix_[i] = Safe(term_image_[first + i] + suffix_[i + 1]);
  for (int i = 0; i < count; ++i) {
    const Interval others = Safe(prefix_[i] + suffix_[i + 1]);
    const Interval allowed = Safe(eq_relation_[e] - others);
    const Interval image = term_image_[first + i];
    const Interval narrowed = Intersect(image, allowed);
    if (ProvenEmpty(narrowed)) return Revise::kEmpty;
    // Keep the narrowed image; a term whose image did not shrink cannot narrow its factors.
    term_image_[first + i] = narrowed == image ? Interval::Empty() : narrowed;
  }
  for (int t = first; t < first + count; ++t) {
    const Interval allowed = term_image_[t];
    if (allowed.IsEmpty()) continue;  // marker: not narrowed
    const int f0 = term_factor_start_[t];
    const int k = term_factor_start_[t + 1] - f0;
    // Product of the coefficient and the other factors of factor j = prefix_[j] * suffix_[j + 1].
    prefix_[0] = Interval(term_coefficient_[t]);
    for (int j = 0; j < k; ++j) prefix_[j + 1] = Safe(prefix_[j] * factor_image_[f0 + j]);
    suffix_[k] = Interval(1.0);
    for (int j = k - 1; j >= 0; --j) suffix_[j] = Safe(factor_image_[f0 + j] * suffix_[j + 1]);
    for (int j = 0; j < k; ++j) {
      const Interval divisor = Safe(prefix_[j] * suffix_[j + 1]);
      if (divisor.lo <= 0.0 && divisor.hi >= 0.0) continue;
      if (NarrowFactor(f0 + j, Safe(allowed / divisor), box) == Revise::kEmpty)
        return Revise::kEmpty;
    }
  }
  return Revise::kDone;
}

PropagationContractor::Revise PropagationContractor::ReviseEquation(int e, Box& box) {
  if (!Forward(e, box)) return Revise::kEmpty;
  return Backward(e, box);
}

ContractResult PropagationContractor::Contract(Box& box) {
  ++stats_.contractions;
  for (int v = 0; v < num_vars_; ++v) {
    if (ProvenEmpty(box[v])) {
      ++stats_.empty_proofs;
      return ContractResult::kEmpty;
    }
  }
  const int num_eqs = static_cast<int>(eq_relation_.size());
  queue_head_ = 0;
  queue_size_ = 0;
  std::fill(queued_.begin(), queued_.end(), 0);
  for (int e = 0; e < num_eqs; ++e) Enqueue(e);
  const long long budget = static_cast<long long>(std::max(options_.max_sweeps, 1)) * num_eqs;
  bool changed = false;
  Revise outcome = Revise::kDone;
  for (long long step = 0; queue_size_ > 0 && step < budget; ++step) {
    const int e = queue_[queue_head_];
    queue_head_ = (queue_head_ + 1) % num_eqs;
    --queue_size_;
    queued_[e] = 0;
    touched_.clear();
    outcome = ReviseEquation(e, box);
    for (int v : touched_) {
      touched_mark_[v] = 0;
      changed = true;
      if (outcome == Revise::kDone &&
          SignificantGain(before_[v], box[v], options_.min_relative_gain))
        for (int k = var_eq_start_[v]; k < var_eq_start_[v + 1]; ++k) Enqueue(var_eqs_[k]);
    }
    if (outcome == Revise::kEmpty) break;
  }
  if (outcome == Revise::kEmpty) {
    ++stats_.empty_proofs;
    return ContractResult::kEmpty;
  }
  return changed ? ContractResult::kReduced : ContractResult::kUnchanged;
}

}  // namespace cuik
