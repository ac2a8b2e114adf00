#include "proto/convert.h"

namespace cuik {

namespace {

// Fills msg in place: no temporary SearchNode or BoxNode (a copy of every box otherwise).
void FillBoxNode(const Box& box, const std::string& path, v1::BoxNode* msg) {
  msg->set_path(path);
  auto* b = msg->mutable_bounds();
  b->Reserve(static_cast<int>(2 * box.size()));
  for (const Interval& x : box) {
    b->AddAlreadyReserved(x.lo);
    b->AddAlreadyReserved(x.hi);
  }
}

}  // namespace

v1::BoxNode ToProto(const SearchNode& node) {
  v1::BoxNode msg;
  FillBoxNode(node.box, node.path, &msg);
  msg.set_lp_start(node.lp_start);
  return msg;
}

bool FromProto(const v1::BoxNode& msg, SearchNode* node) {
  if (msg.bounds_size() % 2 != 0) return false;
  node->path = msg.path();
  node->lp_start = msg.lp_start();
  node->box.resize(msg.bounds_size() / 2);
  for (size_t i = 0; i < node->box.size(); ++i)
    node->box[i] = {msg.bounds(static_cast<int>(2 * i)), msg.bounds(static_cast<int>(2 * i + 1))};
  return true;
}

v1::Solution ToProto(const SolutionBox& s, uint64_t sequence) {
  v1::Solution msg;
  FillSolution(s, sequence, &msg);
  return msg;
}

void FillSolution(const SolutionBox& s, uint64_t sequence, v1::Solution* msg) {
  msg->set_sequence(sequence);
  FillBoxNode(s.box, s.path, msg->mutable_box());
  msg->set_verified(s.verified);
  msg->set_lp_error(s.lp_error);
  msg->set_seconds(s.seconds);
}

bool FromProto(const v1::Solution& msg, SolutionBox* s) {
  SearchNode node;
  if (!FromProto(msg.box(), &node)) return false;
  s->box = std::move(node.box);
  s->path = std::move(node.path);
  s->verified = msg.verified();
  s->lp_error = msg.lp_error();
  s->seconds = msg.seconds();
  return true;
}

v1::JobStatistics ToProto(const SolveStatistics& st) {
  v1::JobStatistics m;
  m.set_boxes_processed(st.boxes_processed);
  m.set_empty_boxes(st.empty_boxes);
  m.set_bisections(st.bisections);
  m.set_solutions(st.solutions);
  m.set_verified(st.verified);
  m.set_lp_error_boxes(st.lp_error_boxes);
  m.set_reductions(st.reductions);
  m.set_lps_solved(st.lps_solved);
  m.set_simplex_pivots(st.simplex_pivots);
  m.set_lp_failures(st.lp_failures);
  m.set_max_depth(st.max_depth);
  m.set_wall_seconds(st.wall_seconds);
  m.set_cpu_seconds(st.cpu_seconds);
  m.set_stopped_early(st.stopped_early);
  return m;
}

SolveStatistics FromProto(const v1::JobStatistics& m) {
  SolveStatistics st;
  st.boxes_processed = m.boxes_processed();
  st.empty_boxes = m.empty_boxes();
  st.bisections = m.bisections();
  st.solutions = m.solutions();
  st.verified = m.verified();
  st.lp_error_boxes = m.lp_error_boxes();
  st.reductions = m.reductions();
  st.lps_solved = m.lps_solved();
  st.simplex_pivots = m.simplex_pivots();
  st.lp_failures = m.lp_failures();
  st.max_depth = m.max_depth();
  st.wall_seconds = m.wall_seconds();
  st.cpu_seconds = m.cpu_seconds();
  st.stopped_early = m.stopped_early();
  return st;
}

ProblemTexts TextsFromProto(const v1::Problem& msg) {
  ProblemTexts t;
  t.cuik_file = msg.file_name();
  t.cuik_text = msg.cuik_text();
  t.param_file = msg.param_file_name();
  t.param_text = msg.param_text();
  t.overrides.assign(msg.overrides().begin(), msg.overrides().end());
  return t;
}

v1::Problem ToProto(const ProblemTexts& t, uint64_t seed) {
  v1::Problem msg;
  msg.set_file_name(t.cuik_file);
  msg.set_cuik_text(t.cuik_text);
  msg.set_param_file_name(t.param_file);
  msg.set_param_text(t.param_text);
  for (const auto& o : t.overrides) msg.add_overrides(o);
  msg.set_seed(seed);
  return msg;
}

}  // namespace cuik
