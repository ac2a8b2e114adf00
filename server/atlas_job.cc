#include "server/atlas_job.h"

#include <algorithm>
#include <stdexcept>

#include "proto/atlas_convert.h"
#include "server/lease_table.h"

namespace cuik {

AtlasJob::AtlasJob(const ReadyProblem& ready, const std::vector<double>& start, uint32_t batch,
                   uint32_t dimension, uint64_t seed, atlas::PointFilter valid)
    : ready_(ready), batch_(batch == 0 ? 16 : batch) {
  // Scalar and matrix (JOINTS) systems alike: ManifoldEquations appends the matrix entries.
  equations_ = std::make_unique<atlas::ManifoldEquations>(ready.prepared.system);
  if (static_cast<int>(start.size()) != equations_->ambient_dim())
    throw std::invalid_argument("the start point has " + std::to_string(start.size()) + " values, the prepared system " +
                                std::to_string(equations_->ambient_dim()) + " variables");
  options_ = atlas::AtlasOptionsFromParams(ready.params);
  options_.seed = seed;
  options_.batch = static_cast<int>(batch_);
  options_.valid = std::move(valid);
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(start.data(), static_cast<Eigen::Index>(start.size()));
  if (dimension >= static_cast<uint32_t>(equations_->ambient_dim()))
    throw std::invalid_argument("the manifold dimension " + std::to_string(dimension) + " is not below the " +
                                std::to_string(equations_->ambient_dim()) + " variables");
  if (dimension > 0) options_.chart.k = static_cast<int>(dimension);
  if (options_.chart.k <= 0) options_.chart.k = atlas::ManifoldDimensionAt(*equations_, x, options_.chart.epsilon);
  if (options_.chart.k <= 0) throw std::invalid_argument("the start point is an isolated solution (dimension 0)");
  continuation_ = std::make_unique<atlas::AtlasContinuation>(*equations_, x, options_);
}

std::vector<std::string> AtlasJob::VariableNames() const {
  std::vector<std::string> names;
  for (const Variable& v : ready_.prepared.system.variables) names.push_back(v.name);
  return names;
}

bool AtlasJob::Finished() const {
  return leases_.empty() && pending_.empty() && round_.empty() && (cleared_ || continuation_->Done());
}

bool AtlasJob::HasWork() const {
  if (cleared_) return false;
  return !pending_.empty() || (round_.empty() && !continuation_->Done());
}

void AtlasJob::StartRound() {
  round_ = continuation_->NextRound(static_cast<int>(batch_));
  results_.assign(round_.size(), std::nullopt);
  for (uint32_t first = 0; first < round_.size(); first += kExpansionsPerTask) {
    std::vector<uint32_t>& task = pending_.emplace_back();
    for (uint32_t i = first; i < std::min<uint32_t>(first + kExpansionsPerTask, round_.size()); ++i) task.push_back(i);
  }
  if (round_.empty()) continuation_->ApplyRound({}, {});  // only stale heap entries were left
}

std::optional<AtlasLease> AtlasJob::LeaseNext(uint64_t lease_id, const std::string& worker,
                                              LeaseClock::time_point deadline) {
  if (cleared_) return std::nullopt;
  if (pending_.empty() && round_.empty() && !continuation_->Done()) StartRound();
  if (pending_.empty()) return std::nullopt;
  AtlasLease lease{lease_id, std::move(pending_.front()), deadline, worker};
  pending_.pop_front();
  leases_.Add(lease_id, lease);
  return lease;
}

void AtlasJob::DescribeTask(const AtlasLease& lease, v1::Task* task) const {
  task->set_manifold_dimension(static_cast<uint32_t>(options_.chart.k));
  for (uint32_t i : lease.indices) {
    v1::ChartExpansion* e = task->add_expansions();
    e->set_index(i);
    *e->mutable_parent() = ToProto(round_[i].parent);
    e->mutable_t()->Add(round_[i].t.data(), round_[i].t.data() + round_[i].t.size());
  }
}

// A new chart from a worker is checked before it enters the atlas: its centre is on the manifold
// and in the domain (and collision free), its basis is orthonormal and spans the Jacobian's
// kernel, its rows exist.
bool AtlasJob::ValidChart(const atlas::ChartFrame& frame) const {
  const int m = equations_->ambient_dim();
  const int k = options_.chart.k;
  if (static_cast<int>(frame.rows.size()) != m - k) return false;
  for (int r : frame.rows)
    if (r >= equations_->rows()) return false;
  Eigen::VectorXd f(equations_->rows());
  Eigen::MatrixXd j(equations_->rows(), m);
  equations_->Evaluate(frame.centre, f, j);
  const double tol = 1e-6;
  return f.norm() <= options_.chart.epsilon && equations_->InDomain(frame.centre, options_.chart.epsilon) &&
         (frame.tangent.transpose() * frame.tangent - Eigen::MatrixXd::Identity(k, k)).norm() <= tol &&
         (j * frame.tangent).norm() <= tol * std::max(1.0, j.norm()) &&
         (!options_.valid || options_.valid(frame.centre));
}

AtlasJob::Completion AtlasJob::Complete(uint64_t lease_id,
                                        const google::protobuf::RepeatedPtrField<v1::ExpansionOutcome>& outcomes) {
  auto it = leases_.find(lease_id);
  if (it == leases_.end()) {
    ++duplicate_completions_;
    return Completion::kDropped;
  }
  const AtlasLease& lease = it->second;
  if (outcomes.empty()) {  // a draining worker returns the task unstarted
    pending_.push_front(std::move(it->second.indices));
    leases_.erase(it);
    return Completion::kAccepted;
  }
  if (outcomes.size() != static_cast<int>(lease.indices.size())) return Completion::kMalformed;
  const int m = equations_->ambient_dim();
  const int k = options_.chart.k;
  for (int i = 0; i < outcomes.size(); ++i) {
    atlas::ExpansionResult r;
    if (outcomes[i].index() != lease.indices[i] || !FromProto(outcomes[i], m, k, &r)) return Completion::kMalformed;
    if (r.status == atlas::ExpansionStatus::kNewChart && !ValidChart(r.frame)) return Completion::kMalformed;
  }
  for (int i = 0; i < outcomes.size(); ++i) results_[lease.indices[i]] = outcomes[i];
  leases_.erase(it);
  if (!pending_.empty() || !leases_.empty()) return Completion::kAccepted;
  ApplyRound();
  return Completion::kRoundApplied;
}

void AtlasJob::ApplyRound() {
  const int m = equations_->ambient_dim();
  const int k = options_.chart.k;
  std::vector<atlas::ExpansionResult> results(round_.size());
  last_round_.clear();
  for (size_t i = 0; i < round_.size(); ++i) {
    FromProto(*results_[i], m, k, &results[i]);  // validated when received
    last_round_.push_back(*results_[i]);
  }
  continuation_->ApplyRound(round_, std::move(results));
  round_.clear();
  results_.clear();
  ++rounds_;
}

void AtlasJob::ReplayRound(const std::vector<v1::ExpansionOutcome>& outcomes) {
  if (!round_.empty() || !leases_.empty()) throw std::runtime_error("a round is in flight");
  StartRound();
  pending_.clear();
  if (outcomes.size() != round_.size())
    throw std::runtime_error("stored round " + std::to_string(rounds_) + " has " + std::to_string(outcomes.size()) +
                             " results, the continuation " + std::to_string(round_.size()) + " expansions");
  for (size_t i = 0; i < outcomes.size(); ++i) {
    atlas::ExpansionResult r;
    if (outcomes[i].index() != i || !FromProto(outcomes[i], equations_->ambient_dim(), options_.chart.k, &r))
      throw std::runtime_error("stored round " + std::to_string(rounds_) + " is malformed");
    results_[i] = outcomes[i];
  }
  ApplyRound();
}

bool AtlasJob::Extend(uint64_t lease_id, LeaseClock::time_point deadline) {
  return leases_.Extend(lease_id, deadline);
}

std::vector<uint64_t> AtlasJob::ExpireLeases(LeaseClock::time_point now) {
  std::vector<uint64_t> expired = leases_.Expire(
      now, [this](AtlasLease& lease) { pending_.push_front(std::move(lease.indices)); });
  leases_expired_ += expired.size();
  return expired;
}

std::vector<uint64_t> AtlasJob::Clear() {
  std::vector<uint64_t> dropped = leases_.Clear();
  pending_.clear();
  round_.clear();
  results_.clear();
  cleared_ = true;
  return dropped;
}

}  // namespace cuik
