#include "plan/planner_atlas.h"

namespace cuik::plan {

PlannerAtlas::PlannerAtlas(const ConstrainedSpace& space)
    : space_(space), atlas_(space.ambient_dim(), space.chart, space.topology()) {}

int PlannerAtlas::ChartAt(const Eigen::VectorXd& x, int parent, int tree) {
  const int near = atlas_.FindChart(x);
  if (near >= 0 && space_.Distance(atlas_.chart(near).frame.centre, x) <= kReuse * space_.delta) return near;
  std::optional<atlas::ChartFrame> frame = atlas::MakeChartFrame(*space_.equations, x, space_.chart, ws_);
  if (!frame) return -1;
  if (parent >= 0) atlas::OrientLike(atlas_.chart(parent).frame, *frame);
  const int id = atlas_.AddChart(std::move(*frame), parent);
  owner_.push_back(tree);
  sampling_radius_.push_back(space_.sampling_radius);
  by_tree_[tree].push_back(id);
  return id;
}

bool PlannerAtlas::InNeighbourCuts(int id, const Eigen::Ref<const Eigen::VectorXd>& t) const {
  for (const atlas::ChartPolytope::Face& f : atlas_.chart(id).polytope.faces())
    if (f.neighbour >= 0 && f.normal.dot(t) > f.offset) return false;
  return true;
}

}  // namespace cuik::plan
