// Point Newton refinement of a system's equality equations (ALGORITHMS.md §6.4): x <- x - J^+ f
// with the SVD pseudo-inverse, so under- and over-determined systems are handled alike. Not
// rigorous: it only proposes points; certification is the job of prune/krawczyk.h.
#pragma once

#include <vector>

#include "interval/box.h"
#include "system/system.h"

namespace cuik {

/// Where a Newton run ended.
enum class NewtonStatus {
  kConvergedInBox,     ///< ||f|| < epsilon at a point of the given box
  kConvergedInDomain,  ///< converged outside the box but inside the variables' ranges
  kConvergedOutside,   ///< converged outside the ranges, or an inequality is violated by > eps
  kDiverged,           ///< no convergence within the iteration budget (or non-finite values)
};

/// Outcome of RefineWithNewton.
struct NewtonResult {
  std::vector<double> point;  ///< last iterate (circular variables wrapped into their range)
  double residual = 0.0;      ///< Euclidean norm of the equality residuals at point
  int iterations = 0;         ///< Newton steps taken
  NewtonStatus status = NewtonStatus::kDiverged;  ///< classification of point
};

/// Refines start (one value per variable) on the equality equations of roles SYSTEM, COORD and
/// DUMMY until their residual norm is below epsilon or max_iterations steps were taken. Singular
/// values below epsilon / 100 are treated as zero. box (one side per variable) is used only to
/// classify the result.
NewtonResult RefineWithNewton(const System& system, const std::vector<double>& start,
                              const Box& box, double epsilon, int max_iterations);

/// Printable name of a status.
const char* ToString(NewtonStatus status);

}  // namespace cuik
