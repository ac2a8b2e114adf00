#include "client/remote_tree.h"

#include <stdexcept>

#include "io/file_text.h"
#include "plan/tree_format.h"
#include "proto/plan_convert.h"

namespace cuik {

void WriteRemoteTree(const std::string& file, const v1::PlanOutcome& outcome, const std::vector<std::string>& variables) {
  plan::SearchTree tree;
  if (!FromProto(outcome.tree(), static_cast<int>(variables.size()), &tree))
    throw std::runtime_error("the planning job's tree does not fit the problem's " + std::to_string(variables.size()) +
                             " variables");
  WriteTextFileAtomically(file, plan::TreeFileText(tree, variables));
}

}  // namespace cuik
