#include "solve/bisector.h"

#include <algorithm>
#include <cmath>

#include "system/derivatives.h"

namespace cuik {

Bisector::Bisector(const System& system, std::vector<bool> candidates, SplitRule rule, double epsilon)
    : system_(system), candidates_(std::move(candidates)), rule_(rule), epsilon_(epsilon) {
  for (size_t e = 0; e < system.equations.size(); ++e) {
    const Equation& eq = system.equations[e];
    if (eq.role == EquationRole::kVelocity) continue;
    if (eq.Degree() > 1 || !eq.IsPolynomial()) nonlinear_equations_.push_back(static_cast<int>(e));
  }
  for (int e : nonlinear_equations_) equation_vars_.push_back(VariablesOf(system.equations[e]));
}

// Sum over non-linear equations of |d2f/dx_var dx_j| * rad(x_var) * rad(x_j): how much of the
// linearisation error of the relaxation comes from the width of x_var.
double Bisector::ErrorContribution(const Box& box, int var) const {
  double total = 0.0;
  for (size_t k = 0; k < nonlinear_equations_.size(); ++k) {
    const std::vector<int>& vars = equation_vars_[k];
    if (!std::binary_search(vars.begin(), vars.end(), var)) continue;
    const Equation& eq = system_.equations[nonlinear_equations_[k]];
    for (int j : vars) {
      const double h = SecondDerivative(eq, var, j, box).Magnitude();
      total += h * box[var].Radius() * box[j].Radius();
    }
  }
  return total;
}

int Bisector::ChooseVariable(const Box& box, NodeRandom& random) const {
  std::vector<int> splittable;
  for (size_t i = 0; i < box.size(); ++i) {
    if (!candidates_[i]) continue;
    const double w = box[i].Width();
    if (w > 10 * epsilon_ && std::isfinite(w)) splittable.push_back(static_cast<int>(i));
  }
  if (splittable.empty()) return -1;
  if (rule_ == SplitRule::kRandom) return splittable[random.Next() % splittable.size()];

  std::vector<double> score(splittable.size());
  for (size_t k = 0; k < splittable.size(); ++k) {
    const int v = splittable[k];
    score[k] = rule_ == SplitRule::kLargestSide ? box[v].Width() : ErrorContribution(box, v);
  }
  double best = -1.0;
  for (double s : score) best = std::max(best, s);
  if (rule_ == SplitRule::kLinearisationError && best <= 0.0) {
    // Linear on this box: the error says nothing, fall back to the widest side.
    for (size_t k = 0; k < splittable.size(); ++k) score[k] = box[splittable[k]].Width();
    best = 0.0;
    for (double s : score) best = std::max(best, s);
  }
  std::vector<int> ties;
  for (size_t k = 0; k < splittable.size(); ++k)
    if (score[k] >= best * (1 - 1e-12)) ties.push_back(splittable[k]);
  return ties[random.Next() % ties.size()];
}

std::pair<SearchNode, SearchNode> Bisector::Split(const SearchNode& node, const Box& reduced, int v,
                                                  NodeRandom& random) const {
  SearchNode lower{reduced, node.path + '0', {}};
  SearchNode upper{reduced, node.path + '1', {}};
  const Interval side = reduced[v];
  const double t = 0.45 + 0.1 * random.Uniform();
  double cut = side.lo + t * (side.hi - side.lo);
  cut = std::clamp(cut, side.lo, side.hi);
  lower.box[v].hi = cut;
  upper.box[v].lo = cut;  // the cut point belongs to both halves: nothing falls between them
  return {lower, upper};
}

}  // namespace cuik
