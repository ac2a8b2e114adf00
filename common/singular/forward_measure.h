// Distance to the forward-singularity locus of a split of a system's coordinates into inputs
// (actuated) and the rest: the smallest singular value of ∂F/∂x_rest over the rows that are
// independent at generic points. It vanishes exactly where `cuik singularities` puts the forward
// locus (λᵀ·∂F/∂x_rest = 0 with λ ≠ 0, singular_problem.h): the same rows (DifferentiableRows,
// then IndependentRows on Newton samples, COORD rows first) and the same encoding of a planar
// link angle (cos(a) = v_x, sin(a) = v_y as COORD rows). Used by the planners' validity check
// and the atlas's near-singular chart flags.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "numeric/jacobian.h"
#include "system/system.h"

namespace cuik::singular {

/// One input coordinate: a variable of the system, or a planar angle a given by the variables
/// holding cos(a) and sin(a) up to a factor (a link's rotated +X axis, which simplification may
/// have replaced by ± the components of another axis).
struct MeasureInput {
  std::string name;  ///< as the user wrote it (for messages)
  int variable = -1;  ///< the variable, or -1 for an angle
  int cos_variable = -1;  ///< angle: the variable equal to cos(a)
  int sin_variable = -1;  ///< angle: the variable equal to sin(a)
  double cos_scale = 1;   ///< angle: cos(a) = cos_scale * x[cos_variable]
  double sin_scale = 1;   ///< angle: sin(a) = sin_scale * x[sin_variable]
};

/// σ_min of the forward Jacobian block at points of a system. Thread-safe (one Jacobian,
/// evaluated under a lock). Copies what it needs from the system; not copyable or movable
/// (the Jacobian refers to the extended system it owns): hold it by pointer.
class ForwardSingularityMeasure {
 public:
  /// The measure of system (its equalities) for inputs; seed drives the Newton samples that pick
  /// the independent rows. Throws std::invalid_argument when an input is repeated or no generic
  /// point is found, or the inputs do not leave a square block (then every point is singular).
  ForwardSingularityMeasure(const System& system, const std::vector<MeasureInput>& inputs, uint64_t seed = 1);
  ForwardSingularityMeasure(const ForwardSingularityMeasure&) = delete;
  ForwardSingularityMeasure& operator=(const ForwardSingularityMeasure&) = delete;

  /// σ_min of the block at x (values of the system's variables).
  double SmallestSingularValue(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  /// Number of rows of the block (independent equations, angle rows included).
  int block_rows() const { return static_cast<int>(rows_.size()); }
  /// Number of columns of the block (the variables that are not inputs).
  int block_cols() const { return static_cast<int>(columns_.size()); }
  /// The system with the angle variables and their COORD rows (what the block differentiates).
  const System& extended() const { return extended_; }

 private:
  std::vector<double> Extend(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  int base_variables_ = 0;
  System extended_;
  std::vector<MeasureInput> angles_;  // inputs that are angles
  std::vector<int> angle_ids_;        // their added variables
  std::vector<int> rows_;
  std::vector<int> columns_;
  mutable std::mutex mutex_;
  mutable std::unique_ptr<Jacobian> jacobian_;  // of extended_ over rows_
  mutable Eigen::MatrixXd full_;                // scratch: rows_ x all variables
};

}  // namespace cuik::singular
