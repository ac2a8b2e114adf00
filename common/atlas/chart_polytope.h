// The domain of a chart in its tangent coordinates (Henderson's multiple-parameter continuation):
// a box of half-side 1.01 R around the ball of radius R, cut by one half-space per neighbouring
// chart. Kept as its vertices, each with the set of faces it lies on, so that cutting needs no
// LP: the edges crossing a new plane are the vertex pairs that share k - 1 faces. A vertex
// outside the ball ("external") marks a part of the ball not yet covered by a neighbour: the
// chart is open while it has an external vertex that has not been given up.
#pragma once

#include <Eigen/Dense>
#include <utility>
#include <vector>

namespace cuik::atlas {

/// A convex polytope of dimension k in tangent coordinates. Value type.
class ChartPolytope {
 public:
  /// One vertex: its coordinates and the (sorted) faces it lies on.
  struct Vertex {
    Eigen::VectorXd t;       ///< tangent coordinates
    std::vector<int> faces;  ///< face ids (0 .. 2k-1 are the box sides)
    bool expandable = true;  ///< false once an expansion from it failed (never retried)
  };
  /// One cutting half-space n . t <= offset, with the chart that caused it.
  struct Face {
    Eigen::VectorXd normal;  ///< outward normal (not normalised)
    double offset = 0;       ///< right-hand side
    int neighbour = -1;      ///< chart id (-1: a box side or a domain cut)
  };

  ChartPolytope() = default;
  /// The box of half-side 1.01 * radius in dimension k.
  ChartPolytope(int k, double radius);

  /// A polytope from stored parts (as read back from an `.atlas` file).
  ChartPolytope(int k, double radius, std::vector<Face> faces, std::vector<Vertex> vertices)
      : k_(k), radius_(radius), vertices_(std::move(vertices)), faces_(std::move(faces)) {}

  /// Intersects with n . t <= offset (offset > 0: the origin stays inside). Returns true when
  /// some vertex was cut away.
  bool Cut(const Eigen::VectorXd& normal, double offset, int neighbour);
  /// True when t satisfies every face (with tolerance tol).
  bool Contains(const Eigen::Ref<const Eigen::VectorXd>& t, double tol = 1e-12) const;
  /// Index of an expandable vertex outside the ball, chosen by pick in [0, 1) among them
  /// (uniformly), or -1 when the chart is closed.
  int ExternalVertex(double pick) const;
  /// Number of expandable vertices outside the ball.
  int ExternalCount() const;
  /// Marks vertex v as given up.
  void GiveUp(int v) { vertices_[v].expandable = false; }
  /// True when some expandable vertex lies outside the ball.
  bool open() const { return ExternalCount() > 0; }

  /// The vertices.
  const std::vector<Vertex>& vertices() const { return vertices_; }
  /// The faces, box sides first.
  const std::vector<Face>& faces() const { return faces_; }
  /// Ball radius R.
  double radius() const { return radius_; }
  /// Dimension k.
  int dim() const { return k_; }

 private:
  int k_ = 0;
  double radius_ = 0;
  std::vector<Vertex> vertices_;
  std::vector<Face> faces_;
  std::vector<double> side_;  // scratch of Cut
};

}  // namespace cuik::atlas
