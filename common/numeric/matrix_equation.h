// Point evaluation of matrix (loop) equations (FORMATS.md §1.5): the product of the transforms
// of one summand as a 4x4 homogeneous matrix, and the residual of `product = Id`.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "system/system.h"

namespace cuik {

/// The 4x4 matrix of one factor at point (variables indexed like the system).
Eigen::Matrix4d EvaluateFactor(const MatrixFactor& factor, const std::vector<double>& point);
/// The product of factors at point.
Eigen::Matrix4d EvaluateProduct(const std::vector<MatrixFactor>& factors,
                                const std::vector<double>& point);
/// Largest absolute entry of (sum of products) - (Id or 0): zero exactly on the equation's set.
/// Derivative factors (dRx, Pa, ...) are refused with std::invalid_argument.
double MatrixResidual(const MatrixEquation& equation, const std::vector<double>& point);

}  // namespace cuik
