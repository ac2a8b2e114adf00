#include "server/plan_job.h"

#include <algorithm>
#include <stdexcept>

#include "atlas/atlas_builder.h"
#include "atlas/atlas_format.h"
#include "plan/planner_registry.h"
#include "proto/plan_convert.h"
#include "proto/singular_convert.h"
#include "server/lease_table.h"

namespace cuik {
namespace {

Eigen::VectorXd Point(const google::protobuf::RepeatedField<double>& values, int offset, int m) {
  return Eigen::Map<const Eigen::VectorXd>(values.data() + offset, m);
}

// An attempt's atlas must read back as an atlas over the m prepared variables.
bool ValidAtlasText(const std::string& text, int m) {
  try {
    const atlas::AtlasFile file = atlas::ParseAtlasText(text, "plan attempt");
    return static_cast<int>(file.variables.size()) == m;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

// The margin of `--avoid-singularities`, checked at start and goal (as the local command does,
// so that a query too close to the locus is refused as such) and then on every path point.
void PlanJob::AddSingularMargin(const System& system) {
  const v1::SingularMargin& margin = spec_.avoid_singularities();
  const std::shared_ptr<const singular::ForwardSingularityMeasure> measure = MeasureOf(system, margin);
  const int m = equations_->ambient_dim();
  for (const auto* p : {&spec_.start(), &spec_.goal()}) {
    const double sigma = measure->SmallestSingularValue(Point(*p, 0, m));
    if (!(sigma >= margin.margin()))
      throw std::invalid_argument("the " + std::string(p == &spec_.start() ? "start" : "goal") +
                                  " configuration is within the singularity margin: sigma_min " + std::to_string(sigma) +
                                  " < " + std::to_string(margin.margin()));
  }
  valid_ = WithMargin(std::move(valid_), measure, margin.margin());
}

PlanJob::PlanJob(const ReadyProblem& ready, const v1::PlanSpec& spec, uint64_t seed, atlas::PointFilter valid)
    : valid_(std::move(valid)), spec_(spec), first_seed_(seed) {
  const System& system = ready.prepared.system;  // scalar or matrix (JOINTS) equations alike
  if (!plan::MakePlanner(spec.planner())) {
    std::string names;
    for (const std::string& n : plan::PlannerNames()) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown planner '" + spec.planner() + "' (planners: " + names + ")");
  }
  equations_ = std::make_unique<atlas::ManifoldEquations>(system);
  epsilon_ = ready.params.epsilon;
  const int m = equations_->ambient_dim();
  if (spec.start_size() != m || spec.goal_size() != m)
    throw std::invalid_argument("start and goal need " + std::to_string(m) + " values (the prepared system's variables)");
  Eigen::VectorXd f(equations_->rows());
  for (const auto* p : {&spec.start(), &spec.goal()}) {
    equations_->Residuals(Point(*p, 0, m), f);
    if (!(f.norm() <= epsilon_)) throw std::invalid_argument("start or goal is not on the solution set");
    if (valid_ && !valid_(Point(*p, 0, m))) throw std::invalid_argument("start or goal is in collision");
  }
  if (spec.has_avoid_singularities()) AddSingularMargin(system);
  dimension_ = spec.dimension() > 0 ? spec.dimension()
               : ready.params.n_dof > 0 ? static_cast<uint32_t>(ready.params.n_dof)
                                        : static_cast<uint32_t>(atlas::ManifoldDimensionAt(*equations_, Point(spec.start(), 0, m), epsilon_));
  if (dimension_ == 0 || static_cast<int>(dimension_) >= m) throw std::invalid_argument("the start is an isolated point");
  const uint32_t attempts = std::max<uint32_t>(spec.attempts(), 1);
  if (attempts > 10000) throw std::invalid_argument("more than 10000 attempts");
  for (uint32_t i = 0; i < attempts; ++i) queue_.push_back(seed + i);
}

std::optional<uint64_t> PlanJob::LeaseNext(uint64_t lease_id, LeaseClock::time_point deadline) {
  if (!HasWork()) return std::nullopt;
  leases_.Add(lease_id, {queue_.front(), deadline});
  queue_.pop_front();
  return lease_id;
}

void PlanJob::DescribeTask(uint64_t lease_id, v1::Task* task) const {
  v1::PlanAttempt* a = task->mutable_attempt();
  a->set_planner(spec_.planner());
  *a->mutable_start() = spec_.start();
  *a->mutable_goal() = spec_.goal();
  a->set_seed(leases_.at(lease_id).seed);
  a->set_max_seconds(spec_.max_seconds());
  if (spec_.has_avoid_singularities()) *a->mutable_avoid_singularities() = spec_.avoid_singularities();
  task->set_manifold_dimension(dimension_);
}

// A solved path must start at the start, end at the goal and stay on the manifold (checked to
// the planners' tolerance, 10 EPSILON: they project with Newton to EPSILON), and each of its
// points (the planner's DELTA steps) must be collision free (and keep the singularity margin).
// Its tree and its atlas text must be well formed.
bool PlanJob::ValidPath(const v1::PlanOutcome& o) const {
  const int m = equations_->ambient_dim();
  plan::SearchTree tree;
  if (o.has_tree() && !FromProto(o.tree(), m, &tree)) return false;
  if (!o.solved()) return o.path_size() == 0;  // its atlas is dropped unread
  if (!o.atlas_text().empty() && !ValidAtlasText(o.atlas_text(), m)) return false;
  if (o.path_size() < 2 * m || o.path_size() % m != 0) return false;
  const int n = o.path_size() / m;
  const double tol = 1e-6 + 1e-6 * Point(spec_.start(), 0, m).norm();
  const atlas::Topology& topology = equations_->topology();  // angles may differ by whole turns
  if (topology.Distance(Point(o.path(), 0, m), Point(spec_.start(), 0, m)) > tol) return false;
  if (topology.Distance(Point(o.path(), (n - 1) * m, m), Point(spec_.goal(), 0, m)) > tol) return false;
  Eigen::VectorXd f(equations_->rows());
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd x = Point(o.path(), i * m, m);
    if (!x.allFinite()) return false;
    equations_->Residuals(x, f);
    if (!(f.norm() <= 10 * epsilon_)) return false;
    if (valid_ && !valid_(x)) return false;
  }
  return true;
}

PlanJob::Completion PlanJob::Complete(uint64_t lease_id, const v1::TaskResult& result) {
  auto it = leases_.find(lease_id);
  if (it == leases_.end()) {
    ++duplicate_completions_;
    return Completion::kDropped;
  }
  if (!result.has_plan()) {  // returned unstarted
    queue_.push_front(it->second.seed);
    leases_.erase(it);
    return Completion::kAccepted;
  }
  if (result.plan().seed() != it->second.seed || !ValidPath(result.plan())) return Completion::kMalformed;
  Record(result.plan());
  leases_.erase(it);
  return Completion::kAccepted;
}

void PlanJob::Restore(const v1::PlanOutcome& outcome) {
  auto q = std::find(queue_.begin(), queue_.end(), outcome.seed());
  if (q == queue_.end()) return;  // not an attempt of this job (or already restored)
  queue_.erase(q);
  Record(outcome);
}

// Only the result attempt keeps its tree and atlas: the lowest solved seed, or while none is
// solved the job's first seed (the attempt `cuik plan --seed SEED` runs locally, whose tree and
// atlas a failed local query writes). Every other outcome keeps its path and counters only, so a
// job stores one tree and one atlas, not one per attempt (an atlas planner's is tens of kB).
void PlanJob::Record(const v1::PlanOutcome& outcome) {
  outcomes_[outcome.seed()] = outcome;
  const uint64_t kept = ResultSeed();
  for (auto& [seed, o] : outcomes_) {
    if (seed == kept) continue;
    o.clear_tree();
    o.clear_atlas_text();
  }
}

uint64_t PlanJob::ResultSeed() const {
  for (const auto& [seed, o] : outcomes_)
    if (o.solved()) return seed;
  return first_seed_;
}

const v1::PlanOutcome* PlanJob::Outcome(uint64_t seed) const {
  auto it = outcomes_.find(seed);
  return it == outcomes_.end() ? nullptr : &it->second;
}

bool PlanJob::Extend(uint64_t lease_id, LeaseClock::time_point deadline) {
  return leases_.Extend(lease_id, deadline);
}

std::vector<uint64_t> PlanJob::ExpireLeases(LeaseClock::time_point now) {
  std::vector<uint64_t> expired = leases_.Expire(now, [this](const Out& out) {
    queue_.insert(std::lower_bound(queue_.begin(), queue_.end(), out.seed), out.seed);
  });
  leases_expired_ += expired.size();
  return expired;
}

std::vector<uint64_t> PlanJob::Clear() {
  std::vector<uint64_t> dropped = leases_.Clear();
  queue_.clear();
  cleared_ = true;
  return dropped;
}

bool PlanJob::Finished() const { return leases_.empty() && (cleared_ || queue_.empty()); }

size_t PlanJob::solved() const {
  return std::count_if(outcomes_.begin(), outcomes_.end(), [](const auto& o) { return o.second.solved(); });
}

std::optional<v1::PlanOutcome> PlanJob::Result() const {
  const auto it = outcomes_.find(ResultSeed());
  if (it == outcomes_.end() || (!it->second.solved() && !Finished())) return std::nullopt;
  return it->second;
}

}  // namespace cuik
