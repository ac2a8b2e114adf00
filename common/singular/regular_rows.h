// Numerical structure of a system at generic points of its solution set: sample points (Newton
// from random starts), the equations that are independent there and the coordinates that vary
// independently on it. add-jacobian needs independent rows (a redundant row would make every
// point rank-deficient) and independent kept coordinates (a coordinate constant on the solution
// set, like z of a planar mechanism, would make every point critical).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "system/system.h"

namespace cuik::singular {

/// Points that satisfy the equalities of system (roles SYSTEM, COORD, DUMMY) to 1e-9 inside
/// the variable ranges: Newton from up to `attempts` random starts (seeded), at most count.
std::vector<std::vector<double>> SampleSolutions(const System& system, int count, uint64_t seed,
                                                 int attempts = 400);

/// Numerical rank of a matrix (singular values above tolerance times the largest, and 1e-12).
int NumericalRank(const Eigen::MatrixXd& m, double tolerance = 1e-8);

/// The rows (a subset of candidates, in order) that are linearly independent at the sample
/// where the candidates' Jacobian has the largest rank: COORD rows are taken first, then the
/// others in order, and rows dependent on those taken are left out. With no sample, all
/// candidates. COORD rows go first because they define added coordinates (e.g. cos(a) = u_x,
/// sin(a) = u_y): the row they make redundant (|u|^2 = 1) is then the one dropped, whereas
/// dropping one of them would leave rows that become parallel where u_x = 0, a spurious
/// singularity.
std::vector<int> IndependentRows(const System& system, const std::vector<int>& candidates,
                                 const std::vector<std::vector<double>>& samples);

/// The coordinates (a subset of candidates, in order) whose differentials restricted to the
/// tangent space of the solution set are independent at the sample where most are: a
/// coordinate constant on the set (or a function of earlier ones) is left out.
std::vector<int> IndependentCoordinates(const System& system, const std::vector<int>& rows,
                                        const std::vector<int>& candidates,
                                        const std::vector<std::vector<double>>& samples);

}  // namespace cuik::singular
