#include "prune/lp_relaxation.h"

#include <glpk.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

namespace cuik {
namespace {

LpRowOptions RowOptions(const LpRelaxationOptions& o) { return {o.epsilon, o.lr2tm_q, o.lr2tm_s}; }

// GLPK's bound type for an interval (GLPK rejects infinities, so they become missing sides).
void BoundsToGlpk(const Interval& b, int& type, double& lo, double& hi) {
  const bool has_lo = std::isfinite(b.lo), has_hi = std::isfinite(b.hi);
  lo = has_lo ? b.lo : 0.0;
  hi = has_hi ? b.hi : 0.0;
  if (has_lo && has_hi) {
    type = lo == hi ? GLP_FX : GLP_DB;
  } else if (has_lo) {
    type = GLP_LO;
  } else if (has_hi) {
    type = GLP_UP;
  } else {
    type = GLP_FR;
  }
}

// glp_simplex, its iterations counted in stats.
int Simplex(glp_prob* lp, const glp_smcp& parm, PruneStats& stats) {
  const int before = glp_get_it_cnt(lp);
  const int ret = glp_simplex(lp, &parm);
  stats.simplex_pivots += static_cast<uint64_t>(std::max(0, glp_get_it_cnt(lp) - before));
  return ret;
}

}  // namespace

LpRelaxationContractor::LpRelaxationContractor(const System& system, LpRelaxationOptions options)
    : system_(system), options_(std::move(options)), relaxation_(system, RowOptions(options_)) {
  const int n = relaxation_.num_vars();
  num_structural_ = relaxation_.num_columns();
  const int rows = relaxation_.num_rows();
  for (int v = 0; v < n; ++v) {
    const bool wanted =
        options_.optimise.empty()
            ? system_.variables[v].kind != VariableKind::kDummy && relaxation_.IsUsed(v)
            : (v < static_cast<int>(options_.optimise.size()) && options_.optimise[v]);
    if (wanted) targets_.push_back(v);
  }
  need_min_.assign(targets_.size(), 1);
  need_max_.assign(targets_.size(), 1);

  if (options_.propagate_between) {
    PropagationOptions propagation;
    propagation.epsilon = options_.epsilon;
    propagation_ = std::make_unique<PropagationContractor>(system_, propagation);
  }
  glp_term_out(GLP_OFF);
  lp_ = glp_create_prob();
  ResetProblem();

  const size_t capacity = static_cast<size_t>(rows) * (relaxation_.max_row_length() + 2) + 1;
  ia_.reserve(capacity);
  ja_.reserve(capacity);
  ar_.reserve(capacity);
  objective_.assign(num_structural_, 0.0);
  duals_.assign(rows, 0.0);
  active_rows_.reserve(rows);
  col_in_rows_.assign(num_structural_, 0);
  reduced_.reserve(num_structural_);
}

LpRelaxationContractor::~LpRelaxationContractor() {
  if (lp_ != nullptr) glp_delete_prob(lp_);
}

// Loads the rows of the last Build() into GLPK as one whole matrix. Rebuilding it (rather than
// updating changed rows) keeps GLPK's internal element order, and so its pivoting, a function of
// this box alone; every box also starts from the standard basis (the identity). Otherwise the
// duals, and so the safe bounds, would depend on which boxes this thread saw before, and results
// would differ between thread and worker counts. The LPs of one box warm-start from each other.
void LpRelaxationContractor::ResetProblem() {
  const int rows = static_cast<int>(active_rows_.size());
  glp_erase_prob(lp_);
  glp_set_obj_dir(lp_, GLP_MIN);
  glp_add_cols(lp_, num_structural_ + 2 * rows);
  if (rows > 0) glp_add_rows(lp_, rows);
  for (int c = 1; c <= num_structural_ + 2 * rows; ++c) glp_set_col_bnds(lp_, c, GLP_FX, 0, 0);
  std::fill(objective_.begin(), objective_.end(), 0.0);
  objective_col_ = -1;
}

// Only the rows that constrain something on this box go to GLPK: a free row (entire bounds, or
// no column left) would only enlarge the basis GLPK factorises and prices at every iteration,
// and below LR2TM_Q / LR2TM_S most McCormick and secant rows are free (their auxiliary columns
// are unused). The LP is the same, so its optimum is; the dropped rows get dual 0 in the safe
// bound. The choice depends on this box alone (see ResetProblem).
void LpRelaxationContractor::LoadRows() {
  const auto rows = relaxation_.rows();
  active_rows_.clear();
  std::fill(col_in_rows_.begin(), col_in_rows_.end(), 0);
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const SparseLpRow& row = rows[r];
    if (row.cols.empty() || (std::isinf(row.bounds.lo) && std::isinf(row.bounds.hi) &&
                             row.bounds.lo < 0 && row.bounds.hi > 0))
      continue;
    active_rows_.push_back(r);
    for (int c : row.cols) col_in_rows_[c] = 1;
  }
  ResetProblem();
  ia_.assign(1, 0);  // GLPK arrays are 1-based
  ja_.assign(1, 0);
  ar_.assign(1, 0.0);
  for (int a = 0; a < static_cast<int>(active_rows_.size()); ++a) {
    const SparseLpRow& row = rows[active_rows_[a]];
    auto add = [&](int col, double value) {
      ia_.push_back(a + 1);
      ja_.push_back(col);
      ar_.push_back(value);
    };
    for (size_t k = 0; k < row.cols.size(); ++k) add(row.cols[k] + 1, row.coefs[k]);
    // The elastic pair of this row: + s_plus - s_minus.
    add(num_structural_ + 2 * a + 1, 1.0);
    add(num_structural_ + 2 * a + 2, -1.0);
    int type;
    double lo, hi;
    BoundsToGlpk(row.bounds, type, lo, hi);
    glp_set_row_bnds(lp_, a + 1, type, lo, hi);
  }
  glp_load_matrix(lp_, static_cast<int>(ia_.size()) - 1, ia_.data(), ja_.data(), ar_.data());
  glp_std_basis(lp_);
  dual_next_ = true;
}

void LpRelaxationContractor::SetColumn(int col, const Interval& bounds) {
  int type;
  double lo, hi;
  BoundsToGlpk(bounds, type, lo, hi);
  glp_set_col_bnds(lp_, col + 1, type, lo, hi);
}

void LpRelaxationContractor::SetObjective(int col, double sense) {
  if (objective_col_ >= 0) {
    glp_set_obj_coef(lp_, objective_col_ + 1, 0.0);
    objective_[objective_col_] = 0.0;
  }
  objective_col_ = col;
  if (col >= 0) {
    glp_set_obj_coef(lp_, col + 1, sense);
    objective_[col] = sense;
  }
}

// Primal simplex from the current basis: after a change of objective the previous optimum stays
// primal feasible. The first LP of a box starts from the standard basis (all rows basic, every
// column at a bound), which is dual feasible for a single-variable objective when that variable
// sits at the bound it is optimised towards, so the dual simplex needs no phase 1 there (GLP_DUALP
// falls back to the primal when it is not). A basis GLPK cannot factorise, and a solve that fails
// (GLPK can loop on "numerical instability" until a limit on nearly degenerate LPs), are retried
// once from the standard basis, which is always non-singular.
bool LpRelaxationContractor::RunSimplex() {
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.meth = dual_next_ ? GLP_DUALP : GLP_PRIMAL;
  dual_next_ = false;
  parm.presolve = GLP_OFF;
  // A time limit makes GLPK read the clock at every iteration (measurably slow on LPs this small):
  // use it only when asked for; the iteration limit below always bounds the work.
  const double ms = options_.time_limit_s * 1000.0;
  parm.tm_lim = (options_.time_limit_s <= 0 || ms >= INT_MAX) ? INT_MAX : std::max(1, static_cast<int>(ms));
  parm.it_lim = 50 * (glp_get_num_rows(lp_) + glp_get_num_cols(lp_)) + 1000;
  ++stats_.lps_solved;
  int ret = Simplex(lp_, parm, stats_);
  if (ret != 0) {
    glp_std_basis(lp_);
    parm.meth = GLP_DUALP;
    ret = Simplex(lp_, parm, stats_);
  }
  if (ret != 0) {
    glp_std_basis(lp_);  // do not warm-start the next LP from a basis that failed
    dual_next_ = true;
    return false;
  }
  return true;
}

LpRelaxationContractor::LpOutcome LpRelaxationContractor::Optimise(int var, double sense,
                                                                   double& bound) {
  SetObjective(var, sense);
  if (!RunSimplex()) return LpOutcome::kFailed;
  const int status = glp_get_status(lp_);
  if (status == GLP_NOFEAS)
    return CertifyInfeasible() ? LpOutcome::kInfeasible : LpOutcome::kFailed;
  if (status != GLP_OPT) return LpOutcome::kFailed;
  ReadDuals();
  bound =
      SafeLowerBound(relaxation_.rows(), relaxation_.col_bounds(), objective_, duals_, reduced_);
  return LpOutcome::kBound;
}

// GLPK's row duals in the relaxation's row order; 0 for the rows not loaded.
void LpRelaxationContractor::ReadDuals() {
  std::fill(duals_.begin(), duals_.end(), 0.0);
  for (size_t a = 0; a < active_rows_.size(); ++a)
    duals_[active_rows_[a]] = glp_get_row_dual(lp_, static_cast<int>(a) + 1);
}

void LpRelaxationContractor::SetElastic(bool open) {
  const int first = num_structural_ + 1;
  const int last = num_structural_ + 2 * static_cast<int>(active_rows_.size());
  for (int c = first; c <= last; ++c) {
    glp_set_col_bnds(lp_, c, open ? GLP_LO : GLP_FX, 0.0, 0.0);
    glp_set_obj_coef(lp_, c, open ? 1.0 : 0.0);
  }
}

// GLPK's "infeasible" is only a floating-point verdict: minimise the total violation with the
// elastic columns open and accept the verdict only if the duals give a Farkas certificate.
bool LpRelaxationContractor::CertifyInfeasible() {
  SetObjective(-1, 0.0);
  SetElastic(true);
  bool proved = false;
  if (RunSimplex() && glp_get_status(lp_) == GLP_OPT) {
    ReadDuals();
    proved = ProvesInfeasible(relaxation_.rows(), relaxation_.col_bounds(), duals_, reduced_);
  }
  SetElastic(false);
  return proved;
}

// Applies bound (a safe lower bound of sense * x_var) to the box; false when it empties it.
bool LpRelaxationContractor::Tighten(Box& box, int var, double bound, double sense) {
  Interval& x = box[var];
  if (std::isnan(bound)) return true;
  if (sense > 0) {
    if (bound > x.hi) return false;
    if (bound <= x.lo) return true;
    x.lo = bound;
  } else {
    if (-bound < x.lo) return false;
    if (-bound >= x.hi) return true;
    x.hi = -bound;
  }
  relaxation_.TightenVariable(var, x);
  SetColumn(var, relaxation_.col_bounds()[var]);
  for (int col : relaxation_.AuxColumnsOf(var)) SetColumn(col, relaxation_.col_bounds()[col]);
  return true;
}

ContractResult LpRelaxationContractor::Contract(Box& box) {
  ++stats_.contractions;
  if (IsEmpty(box)) return ContractResult::kEmpty;
  if (!relaxation_.Build(box)) {
    ++stats_.empty_proofs;
    return ContractResult::kEmpty;
  }
  LoadRows();
  for (int c = 0; c < num_structural_; ++c) SetColumn(c, relaxation_.col_bounds()[c]);
  bool reduced = false;
  std::fill(need_min_.begin(), need_min_.end(), 1);
  std::fill(need_max_.begin(), need_max_.end(), 1);
  at_optimum_ = false;
  int solved = 0;
  size_t t = 0;
  double sense = 1.0;
  // A restored basis is optimal, hence dual feasible, for its own objective on any box: that LP
  // goes first, with the dual simplex (LoadRows asked for it).
  const bool warm = carry_ && has_start_ && RestoreStart();
  bool next = (warm && StartObjective(box, t, sense)) || NextLp(box, t, sense);
  for (; next; next = NextLp(box, t, sense)) {
    ++solved;
    (sense > 0 ? need_min_ : need_max_)[t] = 0;
    bool narrowed = false;
    if (!SolveTarget(box, t, sense, narrowed)) return ContractResult::kEmpty;
    reduced = reduced || narrowed;
    if (narrowed && propagation_ && !Propagate(box)) return ContractResult::kEmpty;
  }
  const size_t n = targets_.size();
  // Every target was narrower than min_width: one LP still tests the relaxation's feasibility.
  for (size_t u = 0; solved == 0 && u < n; ++u) {
    if (!WantsLp(box, u, 1.0, true)) continue;
    ++solved;
    if (!SolveTarget(box, u, 1.0, reduced)) return ContractResult::kEmpty;
  }
  if (carry_ && at_optimum_) SaveStart();
  return reduced ? ContractResult::kReduced : ContractResult::kUnchanged;
}

void LpRelaxationContractor::StartFrom(std::string_view lp_start) {
  carry_ = true;
  has_start_ = start_.Decode(lp_start, static_cast<size_t>(relaxation_.num_rows()), num_structural_);
}

std::string LpRelaxationContractor::FinalBasis() const {
  return has_start_ ? start_.Encode() : std::string();
}

// The optimum GLPK holds, by relaxation row and structural column.
void LpRelaxationContractor::SaveStart() {
  auto status = [](int glpk) {
    return glpk == GLP_BS ? BasisStatus::kBasic
                          : glpk == GLP_NU ? BasisStatus::kAtUpper : BasisStatus::kAtLower;
  };
  start_.rows.assign(static_cast<size_t>(relaxation_.num_rows()), BasisStatus::kBasic);
  for (size_t a = 0; a < active_rows_.size(); ++a)
    start_.rows[active_rows_[a]] = status(glp_get_row_stat(lp_, static_cast<int>(a) + 1));
  start_.cols.resize(num_structural_);
  for (int c = 0; c < num_structural_; ++c) start_.cols[c] = status(glp_get_col_stat(lp_, c + 1));
  start_.objective_col = objective_col_;
  start_.minimise = objective_[objective_col_] > 0;
  has_start_ = true;
}

// Loads start_ into GLPK for the rows of this box. The rows differ from those the basis was taken
// on (a smaller box frees some rows and, below LR2TM_Q / LR2TM_S, swaps McCormick rows for Taylor
// rows), so it is repaired: a row new to the box enters as basic, a basic column that no loaded
// row holds leaves (it would make the basis singular), and rows are made basic while basics are
// missing. A basis still of the wrong size is dropped for the standard one (false). GLPK sets a
// non-basic status to the bound type's own, and a singular basis is retried from the standard
// basis in RunSimplex.
bool LpRelaxationContractor::RestoreStart() {
  auto glpk = [](BasisStatus s) {
    return s == BasisStatus::kBasic ? GLP_BS : s == BasisStatus::kAtUpper ? GLP_NU : GLP_NL;
  };
  const int m = static_cast<int>(active_rows_.size());
  int basic = 0;
  for (int a = 0; a < m; ++a) {
    const int s = glpk(start_.rows[active_rows_[a]]);
    glp_set_row_stat(lp_, a + 1, s);
    basic += s == GLP_BS;
  }
  for (int c = 0; c < num_structural_; ++c) {
    int s = glpk(start_.cols[c]);
    if (s == GLP_BS && !col_in_rows_[c]) s = GLP_NL;
    glp_set_col_stat(lp_, c + 1, s);
    basic += s == GLP_BS;
  }
  for (int a = 0; a < m && basic < m; ++a) {
    if (glp_get_row_stat(lp_, a + 1) == GLP_BS) continue;
    glp_set_row_stat(lp_, a + 1, GLP_BS);
    ++basic;
  }
  if (basic == m) return true;
  glp_std_basis(lp_);
  return false;
}

// The LP the restored basis is optimal for, if the box still wants it.
bool LpRelaxationContractor::StartObjective(const Box& box, size_t& t, double& sense) const {
  const auto it = std::find(targets_.begin(), targets_.end(), start_.objective_col);
  if (it == targets_.end()) return false;
  t = static_cast<size_t>(it - targets_.begin());
  sense = start_.minimise ? 1.0 : -1.0;
  return WantsLp(box, t, sense, false);
}

// Propagation between LPs; false when it proves the box empty. The rows stay valid (they hold
// on the box they were built for, which contains this one); only column bounds change.
bool LpRelaxationContractor::Propagate(Box& box) {
  before_propagation_ = box;
  if (propagation_->Contract(box) == ContractResult::kEmpty) {
    ++stats_.empty_proofs;
    return false;
  }
  for (int v = 0; v < relaxation_.num_vars(); ++v) {
    if (box[v] == before_propagation_[v]) continue;
    relaxation_.TightenVariable(v, box[v]);
    SetColumn(v, relaxation_.col_bounds()[v]);
    for (int col : relaxation_.AuxColumnsOf(v)) SetColumn(col, relaxation_.col_bounds()[col]);
  }
  return true;
}

// The next LP of the box: the wanted bound nearest (as a fraction of the variable's width) to the
// last optimum. The primal simplex walks from that optimum, and a bound it nearly reaches is a
// few pivots away: on planar_parallel_ws this order takes 29% fewer pivots than a fixed one
// (examples/README.md). Before the box's first optimum (or after a failed LP, which resets the
// basis): all minimisations in target order, then the maximisations in reverse order. Ties go to
// the first in that order, so the choice depends on the box alone.
bool LpRelaxationContractor::NextLp(const Box& box, size_t& t, double& sense) const {
  const size_t n = targets_.size();
  double best = std::numeric_limits<double>::infinity();
  bool found = false;
  for (size_t k = 0; k < 2 * n; ++k) {
    const size_t u = k < n ? k : 2 * n - 1 - k;
    const double s = k < n ? 1.0 : -1.0;
    if (!WantsLp(box, u, s, false)) continue;
    if (!at_optimum_) {
      t = u;
      sense = s;
      return true;
    }
    const Interval& x = box[targets_[u]];
    const double value = glp_get_col_prim(lp_, targets_[u] + 1);
    double gap = (s > 0 ? value - x.lo : x.hi - value) / x.Width();
    if (std::isnan(gap)) gap = 1.0;  // an unbounded side: far
    if (!found || gap < best) {
      best = gap;
      found = true;
      t = u;
      sense = s;
    }
  }
  return found;
}

// Whether target t's LP in this sense is worth solving; any_width ignores min_width.
bool LpRelaxationContractor::WantsLp(const Box& box, size_t t, double sense,
                                     bool any_width) const {
  if (!(sense > 0 ? need_min_[t] : need_max_[t])) return false;
  const int var = targets_[t];
  const double width = box[var].Width();
  if (!(width >= options_.epsilon)) return false;
  if (!col_in_rows_[var]) return false;  // no loaded row holds it: the LP optimum is its bound
  return any_width || !(width < options_.min_width);
}

// Solves target t's LP in this sense and narrows the box; false when the box is proven empty.
bool LpRelaxationContractor::SolveTarget(Box& box, size_t t, double sense, bool& reduced) {
  const int var = targets_[t];
  const Interval before = box[var];
  double bound = 0.0;
  const LpOutcome outcome = Optimise(var, sense, bound);
  at_optimum_ = outcome == LpOutcome::kBound;
  if (outcome == LpOutcome::kFailed) {
    ++stats_.lp_failures;
    return true;
  }
  if (outcome == LpOutcome::kInfeasible || !Tighten(box, var, bound, sense)) {
    ++stats_.empty_proofs;
    return false;
  }
  if (!(box[var] == before)) reduced = true;
  SkipBoundsAttained(box, t);
  return true;
}

// The optimum just found is a feasible point of the relaxation (of this box; the bounds tightened
// since make it approximate): a target within tol of its lower (upper) bound there cannot have
// that bound moved by much more than tol by its own LP, so that LP is skipped. Skipping an LP
// only keeps a box larger, never loses a solution.
void LpRelaxationContractor::SkipBoundsAttained(const Box& box, size_t done) {
  for (size_t t = 0; t < targets_.size(); ++t) {
    if (t == done) continue;
    const int v = targets_[t];
    const Interval& x = box[v];
    const double value = glp_get_col_prim(lp_, v + 1);
    const double tol =
        std::max(1e-9 * std::max(1.0, x.Width()), options_.attained_fraction * x.Width());
    if (value <= x.lo + tol) need_min_[t] = 0;
    if (value >= x.hi - tol) need_max_[t] = 0;
  }
}

}  // namespace cuik
