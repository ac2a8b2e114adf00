// The planner's trees on the wire (cuik/v1/jobs.proto PlanTree) and common/plan's SearchTree. The
// reader checks sizes, finiteness and parents: a worker's result is untrusted input.
#pragma once

#include "cuik/v1/jobs.pb.h"
#include "plan/search_tree.h"

namespace cuik {

/// SearchTree -> message.
v1::PlanTree ToProto(const plan::SearchTree& tree);
/// Message -> SearchTree of m-dimensional points; false when the lists' sizes differ, a value is
/// not finite or a parent is not another node.
bool FromProto(const v1::PlanTree& msg, int m, plan::SearchTree* tree);

}  // namespace cuik
