// A chart of the manifold F(x) = 0 (ALGORITHMS.md §6.6): a centre on the manifold, an
// orthonormal basis T of the tangent space there (the kernel of the Jacobian) and the rows of
// the Jacobian that are independent at the centre. The map chart -> manifold solves
// [F_B(x); T^T (x - c - T t)] = 0 with Newton (a square system: B are the independent rows);
// the map manifold -> chart is t = T^T (x - c). On circular coordinates (atlas/topology.h)
// x - c is taken the short way round and centres and mapped points are kept in (-pi, pi].
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "atlas/manifold.h"

namespace cuik::atlas {

/// What a chart needs numerically: centre, tangent basis and independent rows. Value type.
struct ChartFrame {
  Eigen::VectorXd centre;   ///< c, on the manifold
  Eigen::MatrixXd tangent;  ///< T, m x k, orthonormal columns spanning ker J(c)
  std::vector<int> rows;    ///< independent rows B of J(c) (m - k of them), increasing
};

/// Scratch space for the Newton loops of one thread (sized on first use, then reused).
struct ChartWorkspace {
  Eigen::VectorXd f;       ///< F(x), all rows
  Eigen::MatrixXd j;       ///< J(x), all rows
  Eigen::MatrixXd square;  ///< [J_B; T^T]
  Eigen::VectorXd rhs;     ///< [F_B; T^T (x - c - T t)]
  Eigen::VectorXd step;    ///< Newton step
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;  ///< factorisation of square
  /// Sizes the buffers for equations (no-op when already sized).
  void Reserve(const ManifoldEquations& equations, int k);
};

/// Numerical settings shared by chart operations.
struct ChartSettings {
  int k = 0;                  ///< manifold dimension
  double epsilon = 1e-6;      ///< ||F(x)|| below this is on the manifold
  int max_iterations = 30;    ///< Newton iteration cap
  double radius = 0.4;        ///< R
  double error = 0.4;         ///< E: projection error bound / tangent-space distance of neighbours
  double curvature = 0.4;     ///< CE: |det(T1^T T2)| must be within CE of 1 for neighbours
  /// Largest k whose chart polytopes are kept by their vertices (2^k of them); larger k are
  /// sampled (chart_polytope.h).
  int max_vertex_dim = 4;
};

/// The numerical rank of J at x and its kernel, from a column-pivoting QR of J^T.
struct KernelInfo {
  int rank = 0;             ///< numerical rank
  Eigen::MatrixXd kernel;   ///< m x (m - rank), orthonormal
  std::vector<int> rows;    ///< rank independent rows of J, increasing
  double smallest = 0;      ///< |R_ii| of the last independent pivot (distance to singularity)
};

/// Rank, kernel and independent rows of the Jacobian j (rank threshold: |R_ii| > tol).
KernelInfo KernelOf(const Eigen::MatrixXd& j, double tol);

/// Builds the frame of a chart at x (its centre: x with circular entries normalised): fails (nullopt, reason in *why) when x is off the manifold
/// (||F|| > epsilon), or the kernel's dimension is not settings.k (singular point or wrong k).
std::optional<ChartFrame> MakeChartFrame(const ManifoldEquations& equations,
                                         const Eigen::VectorXd& x, const ChartSettings& settings,
                                         ChartWorkspace& ws, std::string* why = nullptr);

/// Chart -> manifold: solves [F_B(x); T^T (x - c - T t)] = 0 from x (its initial value, taken
/// the short way round from c; c + T t when x is empty). Returns ||F(x)|| at the end (infinity
/// when Newton diverged or the square system became singular); x holds the last iterate
/// (normalised when it converged).
double ChartToManifold(const ManifoldEquations& equations, const ChartFrame& frame,
                       const Eigen::Ref<const Eigen::VectorXd>& t, Eigen::VectorXd& x,
                       const ChartSettings& settings, ChartWorkspace& ws);

/// Manifold -> chart: t = T^T (x - c), x - c as topology takes it.
Eigen::VectorXd ManifoldToChart(const Topology& topology, const ChartFrame& frame,
                                const Eigen::Ref<const Eigen::VectorXd>& x);

/// |x - c - T t|: how far x is from the tangent point t of frame (the projection error).
double ProjectionError(const Topology& topology, const ChartFrame& frame,
                       const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& t);

/// The neighbour test of the original: centres closer than 2R, each centre within E of the
/// other's tangent space, and |det(T_a^T T_b)| >= 1 - CE.
bool AreNeighbours(const Topology& topology, const ChartFrame& a, const ChartFrame& b,
                   const ChartSettings& settings);

/// Sign (+1, -1, or 0 when singular) of det([J_B(x); T^T]) with B and T from frame: the chart
/// "degree" whose change between neighbours reveals a bifurcation.
int DegreeSign(const ManifoldEquations& equations, const ChartFrame& frame,
               const Eigen::Ref<const Eigen::VectorXd>& x, ChartWorkspace& ws);

/// The same sign from the Jacobian already evaluated at the point (all rows of the equations),
/// so that one evaluation serves the degrees of several frames at one point.
int DegreeSignOfJacobian(const ChartFrame& frame, const Eigen::MatrixXd& jacobian, ChartWorkspace& ws);

/// Orients b's tangent basis like a's (flips its last column when det(T_a^T T_b) < 0), so that
/// the degrees of neighbours are comparable.
void OrientLike(const ChartFrame& a, ChartFrame& b);

}  // namespace cuik::atlas
