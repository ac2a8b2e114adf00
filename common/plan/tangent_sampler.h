// TANGENT_SAMPLING of AtlasRRT (ALGORITHMS.md §6.7): a chart of the tree being extended, chosen
// with probability proportional to the volume of its sampling ball (sr^k; every chart keeps
// sr = SR, so the choice is uniform), and a uniform point of that ball, redrawn when it lies
// beyond a neighbour's bisecting cut (that part is another chart's). Samples within R are mapped
// to the manifold; those beyond are "exploration" samples left in the tangent space, which pull
// branches out of the charts built so far.
#pragma once

#include <Eigen/Dense>

#include "plan/planner_atlas.h"
#include "plan/random_stream.h"

namespace cuik::plan {

/// A drawn sample.
struct TangentSample {
  Eigen::VectorXd x;         ///< ambient point (on the manifold unless exploration)
  int chart = -1;            ///< chart it was drawn in
  bool exploration = false;  ///< beyond R (or its projection failed): not on the manifold
};

/// Draws a sample among the charts of tree (which must have at least one).
TangentSample SampleTangent(PlannerAtlas& atlas, int tree, RandomStream& rng);

/// AMBIENT_SAMPLING: a uniform point of the box of the variables' ranges (infinite ones clamped
/// to [-10, 10]), an exploration sample (chart -1). Unlike tangent samples, which stay near the
/// tree's own charts, these pull every part of the tree toward unexplored space (the Voronoi
/// bias of a plain RRT): in high dimension (the planar loops, k = 8 and 18) the tangent-sampled
/// trees kept retrying connections from the same few blocked nodes.
TangentSample SampleAmbientBox(const PlannerAtlas& atlas, RandomStream& rng);

/// The sampler the SAMPLING parameter chooses: SampleAmbientBox when ambient, else SampleTangent
/// among the charts of tree. Every atlas planner (AtlasRRT, AtlasRRT*, Atlas T-RRT) draws here.
TangentSample SampleTarget(PlannerAtlas& atlas, int tree, bool ambient, RandomStream& rng);

}  // namespace cuik::plan
