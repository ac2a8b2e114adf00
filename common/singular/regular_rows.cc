#include "singular/regular_rows.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "numeric/jacobian.h"
#include "numeric/newton.h"

namespace cuik::singular {
namespace {

// Greedy row selection: keep row r of m when it raises the rank of the rows kept so far.
std::vector<int> GreedyRows(const Eigen::MatrixXd& m, double tolerance) {
  std::vector<int> kept;
  Eigen::MatrixXd selected(0, m.cols());
  for (int r = 0; r < m.rows(); ++r) {
    Eigen::MatrixXd trial(selected.rows() + 1, m.cols());
    trial << selected, m.row(r);
    if (NumericalRank(trial, tolerance) > static_cast<int>(kept.size())) {
      kept.push_back(r);
      selected = std::move(trial);
    }
  }
  return kept;
}

Eigen::MatrixXd JacobianAt(const System& system, const std::vector<int>& rows,
                           const std::vector<double>& point) {
  Jacobian jac(system, rows);
  Eigen::MatrixXd j;
  jac.EvaluateAt(point, j);
  return j;
}

}  // namespace

int NumericalRank(const Eigen::MatrixXd& m, double tolerance) {
  if (m.rows() == 0 || m.cols() == 0) return 0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const Eigen::VectorXd s = svd.singularValues();
  const double cut = std::max(1e-12, tolerance * s(0));
  int rank = 0;
  for (int i = 0; i < s.size(); ++i) rank += s(i) > cut;
  return rank;
}

std::vector<std::vector<double>> SampleSolutions(const System& system, int count, uint64_t seed,
                                                 int attempts) {
  std::mt19937_64 rng(seed);
  Box box;
  for (const Variable& v : system.variables)
    box.push_back(Interval(std::max(v.range.lo, -1e3), std::min(v.range.hi, 1e3)));
  std::vector<std::vector<double>> out;
  for (int a = 0; a < attempts && static_cast<int>(out.size()) < count; ++a) {
    std::vector<double> start(box.size());
    for (size_t i = 0; i < box.size(); ++i)
      start[i] = std::uniform_real_distribution<double>(box[i].lo, box[i].hi)(rng);
    const NewtonResult r = RefineWithNewton(system, start, box, 1e-11, 60);
    if (r.status == NewtonStatus::kConvergedInBox && MaxResidual(system, r.point) < 1e-9)
      out.push_back(r.point);
  }
  return out;
}

std::vector<int> IndependentRows(const System& system, const std::vector<int>& candidates,
                                 const std::vector<std::vector<double>>& samples) {
  if (samples.empty() || candidates.empty()) return candidates;
  int best = -1, best_rank = -1;
  for (size_t s = 0; s < samples.size(); ++s) {
    const int rank = NumericalRank(JacobianAt(system, candidates, samples[s]));
    if (rank > best_rank) best = static_cast<int>(s), best_rank = rank;
  }
  std::vector<int> ordered;
  for (int coord = 1; coord >= 0; --coord)
    for (int r : candidates)
      if ((system.equations[r].role == EquationRole::kCoord) == (coord == 1)) ordered.push_back(r);
  std::vector<int> rows;
  for (int r : GreedyRows(JacobianAt(system, ordered, samples[best]), 1e-8)) rows.push_back(ordered[r]);
  std::sort(rows.begin(), rows.end());
  return rows;
}

std::vector<int> IndependentCoordinates(const System& system, const std::vector<int>& rows,
                                        const std::vector<int>& candidates,
                                        const std::vector<std::vector<double>>& samples) {
  if (samples.empty()) return candidates;
  std::vector<int> best;
  for (const std::vector<double>& point : samples) {
    const Eigen::MatrixXd j = JacobianAt(system, rows, point);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeFullV);
    const int rank = NumericalRank(j);
    const Eigen::MatrixXd tangent = svd.matrixV().rightCols(j.cols() - rank);
    Eigen::MatrixXd d(candidates.size(), tangent.cols());
    for (size_t c = 0; c < candidates.size(); ++c) d.row(c) = tangent.row(candidates[c]);
    std::vector<int> kept;
    for (int r : GreedyRows(d, 1e-6)) kept.push_back(candidates[r]);
    if (kept.size() > best.size()) best = kept;
  }
  return best;
}

}  // namespace cuik::singular
