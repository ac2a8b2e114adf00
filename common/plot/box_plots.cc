#include "plot/box_plots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <tuple>

#include "diag/diagnostic.h"
#include "io/file_text.h"
#include "plot/variable_choice.h"

namespace cuik::plot {
namespace {

// Finite extremes of each variable over all boxes, to stand in for `inf` bounds.
std::vector<std::pair<double, double>> FiniteExtremes(const BoxSet& set) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, double>> e(set.dimension, {inf, -inf});
  for (const SolFileBox& b : set.boxes)
    for (int i = 0; i < set.dimension; ++i)
      for (double v : {b.box[i].lo, b.box[i].hi})
        if (std::isfinite(v)) e[i] = {std::min(e[i].first, v), std::max(e[i].second, v)};
  for (auto& [lo, hi] : e)
    if (!(lo <= hi)) lo = hi = 0;
  return e;
}

std::pair<double, double> Side(const SolFileBox& b, int i,
                               const std::vector<std::pair<double, double>>& e) {
  const auto clamp = [&](double v) { return std::clamp(v, e[i].first, e[i].second); };
  return {clamp(b.box[i].lo), clamp(b.box[i].hi)};
}

std::vector<Rgb> BoxColours(const BoxSet& set, const BoxPlotOptions& o, double* lo, double* hi) {
  std::vector<Rgb> colours(set.boxes.size(), kBoxColour);
  if (o.costs.empty()) return colours;
  *lo = std::numeric_limits<double>::infinity(), *hi = -*lo;
  for (double c : o.costs)
    if (std::isfinite(c)) *lo = std::min(*lo, c), *hi = std::max(*hi, c);
  if (!(*lo <= *hi)) *lo = *hi = 0;
  for (size_t k = 0; k < colours.size(); ++k)
    colours[k] = CostColour(*hi > *lo ? (o.costs[k] - *lo) / (*hi - *lo) : 0.5);
  return colours;
}

}  // namespace

BoxSet ReadBoxSet(const std::string& path) {
  return ParseBoxSet(ReadTextFile(path, 1ULL << 32), path);
}

BoxSet ParseBoxSet(const std::string& text, const std::string& path) {
  BoxSet set;
  set.boxes = ParseSolBoxes(text, path);
  if (set.boxes.empty())
    throw InputError({path, 0, 0}, "no boxes (no `{ n ... }` group) in the file");
  set.names = set.boxes[0].names;
  set.dimension = static_cast<int>(set.boxes[0].box.size());
  for (size_t k = 1; k < set.boxes.size(); ++k)
    if (static_cast<int>(set.boxes[k].box.size()) != set.dimension)
      throw InputError({path, 0, 0}, "box " + std::to_string(k + 1) + " has " +
                                         std::to_string(set.boxes[k].box.size()) +
                                         " intervals, the first has " +
                                         std::to_string(set.dimension));
  return set;
}

std::vector<double> ReadCostFile(const std::string& path, size_t expected) {
  const std::string text = ReadTextFile(path, 1ULL << 31);
  std::vector<double> costs;
  int line = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '\n') ++line, line_start = i + 1;
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    size_t end = i;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
    const std::string token = text.substr(i, end - i);
    char* stop = nullptr;
    const double v = std::strtod(token.c_str(), &stop);
    if (stop != token.c_str() + token.size())
      throw InputError({path, line, static_cast<int>(i - line_start + 1)},
                       "not a number: '" + token + "'");
    costs.push_back(v);
    i = end;
  }
  if (costs.size() != expected)
    throw InputError({path, 0, 0}, "has " + std::to_string(costs.size()) + " costs for " +
                                       std::to_string(expected) + " items (one number per item)");
  return costs;
}

Figure BoxFigure(const BoxSet& set, int x, int y, const BoxPlotOptions& options) {
  Figure f;
  f.title = options.title;
  f.x_label = VariableLabel(set.names, x);
  f.y_label = VariableLabel(set.names, y);
  double lo = 0, hi = 0;
  const std::vector<Rgb> colours = BoxColours(set, options, &lo, &hi);
  const auto e = FiniteExtremes(set);
  f.rects.reserve(set.boxes.size());
  for (size_t k = 0; k < set.boxes.size(); ++k) {
    const auto [x0, x1] = Side(set.boxes[k], x, e);
    const auto [y0, y1] = Side(set.boxes[k], y, e);
    f.rects.push_back({x0, x1, y0, y1, colours[k]});
  }
  // Dense plots stay readable when each box is fainter and outlines do not pile up.
  const bool dense = set.boxes.size() > 2000;
  f.fill_alpha = dense ? 0.4 : 0.6;
  f.edge_width = dense ? 0 : 0.5;
  if (!options.costs.empty()) f.colour_bar = Figure::ColourBar{lo, hi, options.cost_label};
  return f;
}

Scene BoxScene(const BoxSet& set, const std::array<int, 3>& v, const BoxPlotOptions& options) {
  Scene s;
  for (int a = 0; a < 3; ++a) s.axes[a] = VariableLabel(set.names, v[a]);
  s.AddPart("boxes", kBoxColour, 0.6);
  double lo = 0, hi = 0;
  const std::vector<Rgb> colours = BoxColours(set, options, &lo, &hi);
  const auto e = FiniteExtremes(set);
  s.cuboids.reserve(set.boxes.size());
  for (size_t k = 0; k < set.boxes.size(); ++k) {
    Scene::Cuboid c;
    for (int a = 0; a < 3; ++a) std::tie(c.lo[a], c.hi[a]) = Side(set.boxes[k], v[a], e);
    if (!options.costs.empty()) c.colour = colours[k];
    s.cuboids.push_back(c);
  }
  return s;
}

}  // namespace cuik::plot
