// The linear-relaxation contractor (ALGORITHMS.md §6.2, steps 2-3): relaxes the system over the
// box into an LP (prune/lp_rows.h), minimises and maximises each variable with GLPK's
// simplex, and narrows the box only by the rigorous Neumaier-Shcherbina bounds computed from
// GLPK's duals (prune/lp_safe_bound.h). LP failures never discard a box.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "prune/contractor.h"
#include "prune/lp_basis.h"
#include "prune/lp_rows.h"
#include "prune/propagation.h"
#include "system/system.h"

struct glp_prob;

namespace cuik {

/// Tuning of the LP contractor.
struct LpRelaxationOptions {
  double epsilon = 1e-6;     ///< sides narrower than this are not LP-reduced
  double lr2tm_q = 0.25;     ///< below this side, squares use the first-order Taylor row
  double lr2tm_s = 0.1;      ///< below this side, products use the Taylor row instead of McCormick
  double time_limit_s = 10;  ///< per LP
  /// Variables narrower than this get no LP of their own (their LP can narrow them by this much
  /// at most); one LP per box still runs, so that an infeasible relaxation is still detected.
  double min_width = 0;
  /// An LP is skipped when an optimum found earlier on the box (a feasible point of the
  /// relaxation) is within this fraction of the variable's width from the bound it would move.
  double attained_fraction = 0;
  /// Propagate the equations (prune/propagation.h) on the box between LPs, after an LP narrowed
  /// it: narrowed ranges become column bounds of the later LPs, and may make them unneeded.
  bool propagate_between = false;
  std::vector<bool> optimise;  ///< which variables to minimise/maximise (empty = all non-dummy)
};

/// Contracts boxes with the LP relaxation. Owns one GLPK problem, reloaded for each box with the
/// rows that constrain it; a box's LPs warm-start from each other, and its first LP from the
/// basis StartFrom gives (the parent's), never from whatever box came before. One instance per
/// thread (GLPK problems and the scratch are not shared).
class LpRelaxationContractor : public Contractor {
 public:
  /// Keeps a reference to system (which must outlive the contractor); uses equations of roles
  /// SYSTEM, COORD, DUMMY, NON_DYNAMIC.
  explicit LpRelaxationContractor(const System& system, LpRelaxationOptions options = {});
  ~LpRelaxationContractor() override;  // frees the GLPK problem
  LpRelaxationContractor(const LpRelaxationContractor&) = delete;
  LpRelaxationContractor& operator=(const LpRelaxationContractor&) = delete;

  /// One pass of min/max over the optimised variables; kEmpty only with a rigorous proof.
  ContractResult Contract(Box& box) override;
  /// Starts a search node: its Contract calls warm-start, the first from lp_start (the
  /// LpBasis bytes of its parent's FinalBasis; empty or malformed: the standard basis), each
  /// later one from the previous call's last optimum. Without StartFrom, every Contract starts
  /// from the standard basis, so results never depend on the boxes contracted before.
  void StartFrom(std::string_view lp_start);
  /// The basis for this node's children: its last optimum, or what StartFrom gave when no LP
  /// reached one; empty when neither exists.
  std::string FinalBasis() const;
  /// Counters since construction.
  const PruneStats& stats() const override { return stats_; }

 private:
  enum class LpOutcome { kBound, kInfeasible, kFailed };

  void ResetProblem();
  bool RestoreStart();
  void SaveStart();
  bool StartObjective(const Box& box, size_t& t, double& sense) const;
  void SkipBoundsAttained(const Box& box, size_t done);
  bool NextLp(const Box& box, size_t& t, double& sense) const;
  bool WantsLp(const Box& box, size_t t, double sense, bool any_width) const;
  bool SolveTarget(Box& box, size_t t, double sense, bool& reduced);
  bool Propagate(Box& box);
  void LoadRows();
  void ReadDuals();
  void SetColumn(int col, const Interval& bounds);
  void SetObjective(int col, double sense);
  bool RunSimplex();
  LpOutcome Optimise(int var, double sense, double& bound);
  bool CertifyInfeasible();
  void SetElastic(bool open);
  bool Tighten(Box& box, int var, double bound, double sense);

  const System& system_;
  LpRelaxationOptions options_;
  LpRelaxationRows relaxation_;
  glp_prob* lp_ = nullptr;    // owned
  int num_structural_ = 0;    // variables + auxiliary columns
  std::vector<int> targets_;  // variables to minimise/maximise
  std::vector<char> need_min_;  // per target: its minimisation may still tighten the box
  std::vector<char> need_max_;
  PruneStats stats_;
  std::unique_ptr<PropagationContractor> propagation_;  // when propagate_between
  Box before_propagation_;
  // Scratch reused across boxes.
  std::vector<int> ia_;     // 1-based GLPK triplets of the whole matrix: row indices,
  std::vector<int> ja_;     // column indices,
  std::vector<double> ar_;  // values
  std::vector<double> objective_;    // dense objective for the safe bound
  std::vector<double> duals_;
  std::vector<Interval> reduced_;
  bool carry_ = false;       // StartFrom was called: carry the basis between Contract calls
  bool has_start_ = false;   // start_ holds a basis
  LpBasis start_;            // the basis the next Contract starts from
  bool at_optimum_ = false;  // the last LP of this box ended at an optimum (GLPK holds its point)
  bool dual_next_ = false;   // the next LP starts from the standard basis: use the dual simplex
  int objective_col_ = -1;  // structural column holding the current objective, or -1
  std::vector<int> active_rows_;   // relaxation rows loaded into GLPK this box, in order
  std::vector<char> col_in_rows_;  // per structural column: some loaded row holds it
};

}  // namespace cuik
