#include "solve/local_driver.h"

#include <chrono>
#include <condition_variable>
#include <ctime>
#include <mutex>
#include <thread>

#include "solve/branch_step.h"
#include "solve/frontier.h"

namespace cuik {

double Volume(const Box& box, const std::vector<bool>& mask) {
  double v = 1.0;
  for (size_t i = 0; i < box.size(); ++i)
    if (mask[i]) v *= box[i].Width();
  return v;
}

void SortCanonically(std::vector<SolutionBox>& solutions, SearchOrder order,
                     const std::function<double(const Box&)>& criterion) {
  std::vector<FrontierEntry> entries;
  entries.reserve(solutions.size());
  for (auto& s : solutions) {
    FrontierEntry e{SearchNode{{}, s.path, {}}, 0.0};
    if (order == SearchOrder::kMinimize && criterion) e.key = criterion(s.box);
    entries.push_back(std::move(e));
  }
  std::vector<size_t> index(solutions.size());
  for (size_t i = 0; i < index.size(); ++i) index[i] = i;
  FrontierLater later{order};
  std::sort(index.begin(), index.end(),
            [&](size_t a, size_t b) { return later(entries[b], entries[a]); });
  std::vector<SolutionBox> sorted;
  sorted.reserve(solutions.size());
  for (size_t i : index) sorted.push_back(std::move(solutions[i]));
  solutions = std::move(sorted);
}

namespace {

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Shared state of one local search; every member is guarded by mutex.
class LocalSearch {
 public:
  LocalSearch(const System& system, const Params& params, const LocalDriverOptions& options)
      : system_(system),
        params_(params),
        options_(options),
        frontier_(system.search, options.criterion),
        size_mask_(SizeMask(system)),
        start_(std::chrono::steady_clock::now()) {}

  SolveResult Run() {
    Box root(system_.variables.size());
    for (size_t i = 0; i < root.size(); ++i) root[i] = system_.variables[i].range;
    result_.statistics.search_volume = Volume(root, size_mask_);
    frontier_.Push(SearchNode{root, "", {}});
    const int threads = std::max(1, options_.threads);
    result_.statistics.threads = threads;
    const double cpu_start = CpuSeconds();
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back([this] { Work(); });
    Work();
    for (auto& th : pool) th.join();
    auto& st = result_.statistics;
    st.wall_seconds = Elapsed();
    st.cpu_seconds = CpuSeconds() - cpu_start;
    SortCanonically(result_.solutions, system_.search, options_.criterion);
    return std::move(result_);
  }

 private:
  double Elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  bool Cancelled() const { return options_.cancel && options_.cancel->load(); }

  // One thread: pop, process outside the lock, record.
  void Work() {
    BranchAndPruneStep step(system_, params_, options_.seed);
    std::unique_lock lock(mutex_);
    while (true) {
      wake_.wait(lock, [&] { return !frontier_.empty() || in_flight_ == 0 || done_; });
      if (done_ || Cancelled() || (frontier_.empty() && in_flight_ == 0)) break;
      SearchNode node = frontier_.Pop().node;
      ++in_flight_;
      in_flight_fraction_ += node.volume_share();
      lock.unlock();
      StepResult r = step.Process(node);
      lock.lock();
      --in_flight_;
      in_flight_fraction_ -= node.volume_share();
      Record(node, std::move(r));
      ReportProgress();
    }
    done_ = true;
    wake_.notify_all();
    Accumulate(step.stats());
  }

  void Record(const SearchNode& node, StepResult r) {
    auto& st = result_.statistics;
    ++st.boxes_processed;
    st.reductions += r.reductions;
    st.max_depth = std::max(st.max_depth, node.depth());
    if (r.lp_error) ++st.lp_error_boxes;
    switch (r.outcome) {
      case StepOutcome::kEmpty: ++st.empty_boxes; break;
      case StepOutcome::kSolution: RecordSolution(node, std::move(r)); break;
      case StepOutcome::kSplit:
        ++st.bisections;
        frontier_.Push(std::move(r.children[0]));
        frontier_.Push(std::move(r.children[1]));
        wake_.notify_all();
        break;
    }
  }

  void RecordSolution(const SearchNode& node, StepResult r) {
    auto& st = result_.statistics;
    SolutionBox s{std::move(r.box), node.path, r.verified, r.lp_error, Elapsed()};
    ++st.solutions;
    if (s.verified) ++st.verified;
    st.solution_volume += Volume(s.box, size_mask_);
    double diag2 = 0;
    for (size_t i = 0; i < s.box.size(); ++i)
      if (size_mask_[i]) diag2 += s.box[i].Width() * s.box[i].Width();
    st.max_solution_diagonal = std::max(st.max_solution_diagonal, std::sqrt(diag2));
    if (options_.on_solution) options_.on_solution(s);
    result_.solutions.push_back(std::move(s));
    if (params_.n_solutions > 0 && st.solutions >= static_cast<uint64_t>(params_.n_solutions)) {
      st.stopped_early = !frontier_.empty() || in_flight_ > 0;
      done_ = true;
      wake_.notify_all();
    }
  }

  void ReportProgress() {
    if (!options_.on_progress) return;
    const double now = Elapsed();
    if (now - last_progress_ < options_.progress_period_s) return;
    last_progress_ = now;
    SolveProgress p;
    p.processed = result_.statistics.boxes_processed;
    p.pending = frontier_.size() + in_flight_;
    p.solutions = result_.statistics.solutions;
    p.elapsed_seconds = now;
    p.remaining_fraction = frontier_.pending_fraction() + in_flight_fraction_;
    options_.on_progress(p);
  }

  void Accumulate(const PruneStats& s) {
    // Called with the lock held.
    result_.statistics.lps_solved += s.lps_solved;
    result_.statistics.simplex_pivots += s.simplex_pivots;
    result_.statistics.lp_failures += s.lp_failures;
  }

  const System& system_;
  const Params& params_;
  const LocalDriverOptions& options_;
  Frontier frontier_;
  std::vector<bool> size_mask_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  int in_flight_ = 0;
  double in_flight_fraction_ = 0;
  bool done_ = false;
  double last_progress_ = -1;
  SolveResult result_;
};

}  // namespace

SolveResult SolveLocally(const System& system, const Params& params, const LocalDriverOptions& options) {
  LocalSearch search(system, params, options);
  return search.Run();
}

}  // namespace cuik
