// Point evaluation of matrix (loop) equations (FORMATS.md §1.5): the product of the transforms
// of one summand as a 4x4 homogeneous matrix, the residual of `product = Id`, and each factor's
// derivative with respect to its variable (for the atlas's Jacobians, atlas/manifold.h).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "system/system.h"

namespace cuik {

/// A matrix factor decoded once for repeated evaluation (the function name parsed, constants
/// folded). Value type.
struct CompiledMatrixFactor {
  /// What the factor computes from its argument a.
  enum class Kind : uint8_t {
    kConstant,     ///< a fixed matrix (Tr, or an elementary transform of a constant)
    kRotation,     ///< rotation by a about axis (0 x, 1 y, 2 z)
    kTranslation,  ///< translation by a along axis
    kVector,       ///< translation by a * direction (Tv)
  };
  Kind kind = Kind::kConstant;                          ///< see Kind
  int var = -1;                                         ///< variable of a (-1 for kConstant)
  int axis = 0;                                         ///< kRotation, kTranslation
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< kVector
  Eigen::Matrix4d constant = Eigen::Matrix4d::Identity();  ///< kConstant (inverse applied)
  bool inverse = false;                                 ///< ^-1 (folded into constant)
};

/// Decodes factor (its velocity scaling, if any, is not part of it); derivative factors (dRx,
/// Pa, ...) are refused with std::invalid_argument.
CompiledMatrixFactor CompileFactor(const MatrixFactor& factor);
/// The factor's matrix at point (indexed like the system); when derivative is not null it gets
/// d matrix / d x_var (zero for constant factors).
Eigen::Matrix4d EvaluateFactor(const CompiledMatrixFactor& factor, const double* point,
                               Eigen::Matrix4d* derivative = nullptr);

/// The 4x4 matrix of one factor at point (variables indexed like the system).
Eigen::Matrix4d EvaluateFactor(const MatrixFactor& factor, const std::vector<double>& point);
/// The product of factors at point.
Eigen::Matrix4d EvaluateProduct(const std::vector<MatrixFactor>& factors,
                                const std::vector<double>& point);
/// Largest absolute entry of (sum of products) - (Id or 0): zero exactly on the equation's set.
/// Derivative factors (dRx, Pa, ...) are refused with std::invalid_argument.
double MatrixResidual(const MatrixEquation& equation, const std::vector<double>& point);
/// Largest of MaxResidual(system, point) (the scalar equations) and the MatrixResidual of every
/// matrix equation that is not a velocity equation.
double MaxResidualWithMatrices(const System& system, const std::vector<double>& point);

}  // namespace cuik
