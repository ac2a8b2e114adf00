#include "plot/components.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace cuik::plot {
namespace {

constexpr double kPeriod = 2 * M_PI;
constexpr int kMaxGridAxes = 3;

class UnionFind {
 public:
  explicit UnionFind(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int Find(int i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  /// Returns true when a and b were in different sets.
  bool Unite(int a, int b) {
    a = Find(a), b = Find(b);
    if (a == b) return false;
    parent_[std::max(a, b)] = std::min(a, b);
    return true;
  }

 private:
  std::vector<int> parent_;
};

bool Overlap(double alo, double ahi, double blo, double bhi, double tol) {
  return alo - tol <= bhi && blo - tol <= ahi;
}

// One grid axis: cells of side `cell` from `origin`; circular axes have `cycle` cells per turn.
struct GridAxis {
  int variable = 0;
  double origin = 0, cell = 1;
  int64_t cycle = 0;  // 0: not circular
};

// Axes where boxes are thin compared with their spread discriminate best; cells as wide as the
// widest (widened) interval make every box span at most two cells per axis.
std::vector<GridAxis> ChooseGridAxes(const std::vector<Box>& boxes, const ComponentOptions& o) {
  const int n = static_cast<int>(boxes[0].size());
  std::vector<std::pair<double, GridAxis>> ranked;
  for (int i = 0; i < n; ++i) {
    double lo = INFINITY, hi = -INFINITY, width = 0;
    for (const Box& b : boxes) {
      lo = std::min(lo, b[i].lo), hi = std::max(hi, b[i].hi);
      width = std::max(width, b[i].Width());
    }
    if (!std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(width)) continue;
    GridAxis a{i, lo, width + 2 * o.tolerance, 0};
    if (!(a.cell > 0)) a.cell = 1;
    const bool circular = i < static_cast<int>(o.circular.size()) && o.circular[i];
    if (circular) {
      a.origin = -M_PI;
      a.cycle = std::max<int64_t>(1, static_cast<int64_t>(std::floor(kPeriod / a.cell)));
      a.cell = kPeriod / a.cycle;
    }
    const double cells = circular ? a.cycle : (hi - lo) / a.cell;
    if (cells >= 2) ranked.emplace_back(cells, a);
  }
  std::sort(ranked.begin(), ranked.end(),
            [](const auto& x, const auto& y) { return x.first > y.first; });
  std::vector<GridAxis> axes;
  for (size_t k = 0; k < ranked.size() && k < kMaxGridAxes; ++k) axes.push_back(ranked[k].second);
  return axes;
}

using Cell = std::array<int64_t, kMaxGridAxes>;
struct CellHash {
  size_t operator()(const Cell& c) const {
    size_t h = 0;
    for (int64_t v : c) h = h * 1000003u ^ std::hash<int64_t>()(v);
    return h;
  }
};

// The cells of one axis a box's widened interval covers (at most 2 for linear axes; circular ones
// reduced modulo the cycle, so that boxes at -pi and pi share a cell).
std::vector<int64_t> AxisCells(const GridAxis& a, const Interval& x, double tol) {
  const int64_t first = static_cast<int64_t>(std::floor((x.lo - tol - a.origin) / a.cell));
  const int64_t last = static_cast<int64_t>(std::floor((x.hi + tol - a.origin) / a.cell));
  std::vector<int64_t> cells;
  if (a.cycle > 0 && last - first + 1 >= a.cycle) {
    for (int64_t c = 0; c < a.cycle; ++c) cells.push_back(c);
    return cells;
  }
  for (int64_t c = first; c <= last; ++c)
    cells.push_back(a.cycle > 0 ? ((c % a.cycle) + a.cycle) % a.cycle : c);
  return cells;
}

}  // namespace

bool BoxesTouch(const Box& a, const Box& b, const ComponentOptions& o) {
  for (size_t i = 0; i < a.size(); ++i) {
    const bool circular = i < o.circular.size() && o.circular[i];
    if (Overlap(a[i].lo, a[i].hi, b[i].lo, b[i].hi, o.tolerance)) continue;
    if (circular && (Overlap(a[i].lo, a[i].hi, b[i].lo + kPeriod, b[i].hi + kPeriod, o.tolerance) ||
                     Overlap(a[i].lo, a[i].hi, b[i].lo - kPeriod, b[i].hi - kPeriod, o.tolerance)))
      continue;
    return false;
  }
  return true;
}

// Depth-first preorder of the forest given by its edges, each tree from its smallest box.
std::vector<std::vector<int>> ForestOrder(const Components& c,
                                          const std::vector<std::pair<int, int>>& edges) {
  const size_t n = c.label.size();
  std::vector<int> start(n + 1, 0), next(2 * edges.size());
  for (const auto& [a, b] : edges) ++start[a + 1], ++start[b + 1];
  for (size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (const auto& [a, b] : edges) next[fill[a]++] = b, next[fill[b]++] = a;
  std::vector<std::vector<int>> members(c.count);
  std::vector<bool> seen(n, false);
  std::vector<int> stack;
  for (size_t root = 0; root < n; ++root) {
    if (seen[root]) continue;
    std::vector<int>& order = members[c.label[root]];
    stack.assign(1, static_cast<int>(root));
    seen[root] = true;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      order.push_back(i);
      // Pushed in reverse so that neighbours are visited in file order.
      for (int e = start[i + 1] - 1; e >= start[i]; --e)
        if (!seen[next[e]]) seen[next[e]] = true, stack.push_back(next[e]);
    }
  }
  return members;
}

Components ConnectedComponents(const std::vector<Box>& boxes, const ComponentOptions& o) {
  Components result;
  if (boxes.empty()) return result;
  UnionFind sets(boxes.size());
  const std::vector<GridAxis> axes = ChooseGridAxes(boxes, o);
  std::unordered_map<Cell, std::vector<int>, CellHash> grid;
  grid.reserve(boxes.size() * 2);
  std::vector<Cell> cells;
  std::vector<std::pair<int, int>> tree;  // the pairs that joined two sets: a spanning forest
  for (size_t k = 0; k < boxes.size(); ++k) {
    // Every cell of the product of the per-axis cell lists.
    cells.assign(1, Cell{0, 0, 0});
    for (size_t a = 0; a < axes.size(); ++a) {
      std::vector<Cell> next;
      for (int64_t c : AxisCells(axes[a], boxes[k][axes[a].variable], o.tolerance))
        for (Cell cell : cells) {
          cell[a] = c;
          next.push_back(cell);
        }
      cells.swap(next);
    }
    for (const Cell& cell : cells) {
      std::vector<int>& members = grid[cell];
      for (int j : members)
        if (sets.Find(j) != sets.Find(static_cast<int>(k)) && BoxesTouch(boxes[j], boxes[k], o) &&
            sets.Unite(j, static_cast<int>(k)))
          tree.emplace_back(j, static_cast<int>(k));
      members.push_back(static_cast<int>(k));
    }
  }
  result.label.assign(boxes.size(), -1);
  std::vector<int> root_label(boxes.size(), -1);
  for (size_t k = 0; k < boxes.size(); ++k) {
    int& l = root_label[sets.Find(static_cast<int>(k))];
    if (l < 0) l = result.count++;
    result.label[k] = l;
  }
  result.members = ForestOrder(result, tree);
  return result;
}

}  // namespace cuik::plot
