// The domain of a chart in its tangent coordinates (Henderson's multiple-parameter continuation):
// the ball of radius R cut by one half-space per neighbouring chart. Two representations:
//
// * Vertices (k <= ChartSettings::max_vertex_dim): a box of half-side 1.01 R around the ball,
//   kept as its vertices, each with the set of faces it lies on, so that cutting needs no LP: the
//   edges crossing a new plane are the vertex pairs that share k - 1 faces. A vertex outside the
//   ball ("external") marks a part of the ball not yet covered by a neighbour: the chart is open
//   while it has an external vertex that has not been given up. Exact, but the box has 2^k
//   vertices, so it is only for small k.
// * Sampled (larger k; as OMPL's AtlasChart): the half-spaces only. The uncovered part of the
//   ball's border is found by drawing uniform points of the sphere of radius R and keeping those
//   inside every half-space and away from the points given up; they play the external vertices'
//   part. When a whole draw budget finds none, the chart is closed (for good: cuts only shrink
//   it). Draws come from a counter-based stream of the polytope's seed, so the polytope is a
//   function of its seed and the sequence of cuts and give-ups.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <utility>
#include <vector>

namespace cuik::atlas {

/// A convex polytope of dimension k in tangent coordinates. Value type.
class ChartPolytope {
 public:
  /// One vertex (or, sampled: a point of the ball's border, with no faces).
  struct Vertex {
    Eigen::VectorXd t;       ///< tangent coordinates
    std::vector<int> faces;  ///< face ids (0 .. 2k-1 are the box sides); empty when sampled
    bool expandable = true;  ///< false once an expansion from it failed (never retried)
  };
  /// One cutting half-space n . t <= offset, with the chart that caused it.
  struct Face {
    Eigen::VectorXd normal;  ///< outward normal (not normalised)
    double offset = 0;       ///< right-hand side
    int neighbour = -1;      ///< chart id (-1: a box side or a domain cut)
  };
  /// The state of the border sampling (sampled representation only).
  struct Sampling {
    uint64_t seed = 0;   ///< stream seed
    uint64_t draws = 0;  ///< uniform numbers drawn so far
    bool closed = false;  ///< a whole budget found no uncovered border point
  };

  /// Border draws without an uncovered point after which a sampled chart is closed.
  static constexpr int kBorderBudget = 1000;
  /// Uncovered border points a sampled chart keeps at most.
  static constexpr int kBorderPoints = 4;

  ChartPolytope() = default;
  /// The box of half-side 1.01 * radius in dimension k (vertex representation).
  ChartPolytope(int k, double radius);
  /// The vertex box when k <= max_vertex_dim, else the sampled ball drawing from seed.
  static ChartPolytope ForDimension(int k, double radius, int max_vertex_dim, uint64_t seed);
  /// The uncut sampled ball of radius radius in dimension k, drawing from seed.
  static ChartPolytope SampledBall(int k, double radius, uint64_t seed);

  /// A polytope from stored parts, vertex representation (as read back from an `.atlas` file).
  ChartPolytope(int k, double radius, std::vector<Face> faces, std::vector<Vertex> vertices)
      : k_(k), radius_(radius), vertices_(std::move(vertices)), faces_(std::move(faces)) {}
  /// A polytope from stored parts, sampled representation (points: border points, expandable or
  /// given up).
  static ChartPolytope FromSampled(int k, double radius, std::vector<Face> faces,
                                   std::vector<Vertex> points, Sampling sampling);

  /// Intersects with n . t <= offset (offset > 0: the origin stays inside). Returns true when
  /// some vertex was cut away (sampled: when the plane meets the ball).
  bool Cut(const Eigen::VectorXd& normal, double offset, int neighbour);
  /// True when t satisfies every face (with tolerance tol).
  bool Contains(const Eigen::Ref<const Eigen::VectorXd>& t, double tol = 1e-12) const;
  /// Index of an expandable vertex outside the ball, chosen by pick in [0, 1) among them
  /// (uniformly), or -1 when the chart is closed.
  int ExternalVertex(double pick) const;
  /// Number of expandable vertices outside the ball.
  int ExternalCount() const;
  /// Marks vertex v as given up (sampled: draws new border points when none is left).
  void GiveUp(int v);
  /// Gives up every vertex at exactly t (none when t is no longer a vertex).
  void GiveUpAt(const Eigen::VectorXd& t);
  /// True when an expandable vertex sits exactly at t.
  bool HasExpandable(const Eigen::VectorXd& t) const;
  /// True when some expandable vertex lies outside the ball.
  bool open() const { return ExternalCount() > 0; }

  /// True in the sampled representation.
  bool sampled() const { return sampled_; }
  /// The sampling state (meaningful when sampled()).
  const Sampling& sampling() const { return sampling_; }
  /// The vertices (sampled: the border points kept, expandable or given up).
  const std::vector<Vertex>& vertices() const { return vertices_; }
  /// The faces (vertex representation: box sides first).
  const std::vector<Face>& faces() const { return faces_; }
  /// Ball radius R.
  double radius() const { return radius_; }
  /// Dimension k.
  int dim() const { return k_; }

 private:
  bool CutVertices(const Eigen::VectorXd& normal, double offset, int neighbour);
  bool CutSampled(const Eigen::VectorXd& normal, double offset, int neighbour);
  bool External(const Vertex& v) const;
  bool Uncovered(const Eigen::VectorXd& t) const;
  void Refill();
  double Uniform();
  Eigen::VectorXd BorderDraw();

  int k_ = 0;
  double radius_ = 0;
  bool sampled_ = false;
  Sampling sampling_;
  std::vector<Vertex> vertices_;
  std::vector<Face> faces_;
  std::vector<double> side_;  // scratch of Cut
};

}  // namespace cuik::atlas
