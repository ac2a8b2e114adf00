#include "plot/figure_render.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "diag/diagnostic.h"
#include "io/file_text.h"
#include "plot/png_canvas.h"
#include "plot/svg_canvas.h"
#include "plot/ticks.h"

namespace cuik::plot {
namespace {

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{1, 1, 1};
constexpr Rgb kGrid{0.85, 0.85, 0.85};
constexpr double kFontSize = 13;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // A non-empty range with a small margin, so that boxes on the border stay visible.
  void Finish() {
    if (!(lo <= hi)) lo = hi = 0;
    double span = hi - lo;
    if (span <= 0) span = std::max(std::abs(lo), 1.0) * 0.1;
    lo -= 0.04 * span;
    hi += 0.04 * span;
  }
};

// Data to pixels inside the plot area.
struct Mapping {
  Range x, y;
  double left = 0, top = 0, width = 1, height = 1;
  double Px(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * width; }
  double Py(double v) const { return top + height - (v - y.lo) / (y.hi - y.lo) * height; }
  Eigen::Vector2d P(const Eigen::Vector2d& p) const { return {Px(p.x()), Py(p.y())}; }
};

Mapping Layout(const Figure& f, const ImageSize& size) {
  Mapping m;
  for (const Figure::Rect& r : f.rects) {
    m.x.Add(r.x0), m.x.Add(r.x1), m.y.Add(r.y0), m.y.Add(r.y1);
  }
  for (const Figure::Polygon& p : f.polygons)
    for (const Eigen::Vector2d& v : p.points) m.x.Add(v.x()), m.y.Add(v.y());
  for (const Figure::Polyline& l : f.lines)
    for (const Eigen::Vector2d& v : l.points) m.x.Add(v.x()), m.y.Add(v.y());
  m.x.Finish();
  m.y.Finish();
  if (!f.axes) {  // a picture: equal scales, centred, small margins
    m.left = 20, m.top = f.title.empty() ? 20 : 40;
    m.width = std::max(10.0, size.width - 40.0),
    m.height = std::max(10.0, size.height - m.top - 20);
    const double scale = std::min(m.width / (m.x.hi - m.x.lo), m.height / (m.y.hi - m.y.lo));
    const double cx = (m.x.lo + m.x.hi) / 2, cy = (m.y.lo + m.y.hi) / 2;
    m.x.lo = cx - m.width / scale / 2, m.x.hi = cx + m.width / scale / 2;
    m.y.lo = cy - m.height / scale / 2, m.y.hi = cy + m.height / scale / 2;
    return m;
  }
  const double right = f.colour_bar ? 130 : 30;
  m.left = 80;
  m.top = f.title.empty() ? 25 : 45;
  m.width = std::max(10.0, size.width - m.left - right);
  m.height = std::max(10.0, size.height - m.top - 60);
  return m;
}

// Clamped to at least one pixel so that point boxes stay visible.
void DrawRects(const Figure& f, const Mapping& m, Canvas& c) {
  for (const Figure::Rect& r : f.rects) {
    double x0 = m.Px(r.x0), x1 = m.Px(r.x1), y0 = m.Py(r.y1), y1 = m.Py(r.y0);
    if (x1 - x0 < 1) x0 = (x0 + x1) / 2 - 0.5, x1 = x0 + 1;
    if (y1 - y0 < 1) y0 = (y0 + y1) / 2 - 0.5, y1 = y0 + 1;
    const Rgb edge{r.fill.r * 0.6, r.fill.g * 0.6, r.fill.b * 0.6};
    c.Rectangle(x0, y0, x1 - x0, y1 - y0, {r.fill, f.fill_alpha, edge, f.edge_width, "box"});
  }
}

void DrawShapes(const Figure& f, const Mapping& m, Canvas& c) {
  std::vector<Eigen::Vector2d> px;
  for (const Figure::Polygon& p : f.polygons) {
    px.clear();
    for (const Eigen::Vector2d& v : p.points) px.push_back(m.P(v));
    const Rgb edge{p.fill.r * 0.6, p.fill.g * 0.6, p.fill.b * 0.6};
    c.Polygon(px, {p.fill, f.fill_alpha, edge, f.edge_width, "polygon"});
  }
  for (const Figure::Polyline& l : f.lines) {
    px.clear();
    for (const Eigen::Vector2d& v : l.points) px.push_back(m.P(v));
    c.Polyline(px, {kBlack, 0, l.colour, l.width, "line"});
  }
  for (const Figure::Label& l : f.labels)
    c.Text(m.Px(l.at.x()), m.Py(l.at.y()), l.text, kFontSize - 1, Anchor::kMiddle);
}

void DrawAxes(const Figure& f, const Mapping& m, Canvas& c) {
  const Paint tick{kBlack, 0, kBlack, 1, "tick"};
  const double bottom = m.top + m.height;
  const double step_x = NiceStep(m.x.lo, m.x.hi);
  for (double v : NiceTicks(m.x.lo, m.x.hi)) {
    const double x = m.Px(v);
    c.Polyline({{x, bottom}, {x, bottom + 5}}, tick);
    c.Text(x, bottom + 19, TickLabel(v, step_x), kFontSize - 1, Anchor::kMiddle);
  }
  const double step_y = NiceStep(m.y.lo, m.y.hi);
  for (double v : NiceTicks(m.y.lo, m.y.hi)) {
    const double y = m.Py(v);
    c.Polyline({{m.left - 5, y}, {m.left, y}}, tick);
    c.Text(m.left - 8, y + 4, TickLabel(v, step_y), kFontSize - 1, Anchor::kEnd);
  }
  c.Rectangle(m.left, m.top, m.width, m.height, {kWhite, 0, kBlack, 1, "frame"});
  c.Text(m.left + m.width / 2, bottom + 42, f.x_label, kFontSize, Anchor::kMiddle);
  c.Text(22, m.top + m.height / 2, f.y_label, kFontSize, Anchor::kMiddle, true);
  if (!f.title.empty()) c.Text(m.left + m.width / 2, 28, f.title, kFontSize + 2, Anchor::kMiddle);
}

void DrawColourBar(const Figure::ColourBar& bar, const Mapping& m, Canvas& c) {
  constexpr int kSteps = 64;
  const double x = m.left + m.width + 25, w = 18, h = m.height;
  for (int i = 0; i < kSteps; ++i) {
    const Rgb col = CostColour((i + 0.5) / kSteps);
    // Slight overlap so that no background line shows between the steps.
    c.Rectangle(x, m.top + h - (i + 1) * h / kSteps, w, h / kSteps + 0.5,
                {col, 1, col, 0, "colourbar"});
  }
  c.Rectangle(x, m.top, w, h, {kWhite, 0, kBlack, 1, "colourbar-frame"});
  const double span = bar.hi - bar.lo;
  const double step = NiceStep(bar.lo, bar.hi, 5);
  for (double v : NiceTicks(bar.lo, bar.hi, 5)) {
    const double y = span > 0 ? m.top + h - (v - bar.lo) / span * h : m.top + h / 2;
    c.Polyline({{x + w, y}, {x + w + 4, y}}, {kBlack, 0, kBlack, 1, "tick"});
    c.Text(x + w + 7, y + 4, TickLabel(v, step > 0 ? step : 1), kFontSize - 2, Anchor::kStart);
  }
  c.Text(x + w / 2, m.top - 8, bar.label, kFontSize - 2, Anchor::kMiddle);
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char a, char b) {
    return a == std::tolower(static_cast<unsigned char>(b));
  });
}

}  // namespace

void DrawFigure(const Figure& figure, const ImageSize& size, Canvas& canvas) {
  const Mapping m = Layout(figure, size);
  canvas.Rectangle(0, 0, size.width, size.height, {kWhite, 1, kWhite, 0, "background"});
  if (!figure.axes) {
    DrawRects(figure, m, canvas);
    DrawShapes(figure, m, canvas);
    if (!figure.title.empty())
      canvas.Text(size.width / 2.0, 26, figure.title, kFontSize + 2, Anchor::kMiddle);
    return;
  }
  // Grid lines under the data help to read values off dense plots.
  for (double v : NiceTicks(m.x.lo, m.x.hi))
    canvas.Polyline({{m.Px(v), m.top}, {m.Px(v), m.top + m.height}},
                    {kGrid, 0, kGrid, 0.7, "grid"});
  for (double v : NiceTicks(m.y.lo, m.y.hi))
    canvas.Polyline({{m.left, m.Py(v)}, {m.left + m.width, m.Py(v)}},
                    {kGrid, 0, kGrid, 0.7, "grid"});
  DrawRects(figure, m, canvas);
  DrawShapes(figure, m, canvas);
  DrawAxes(figure, m, canvas);
  if (figure.colour_bar) DrawColourBar(*figure.colour_bar, m, canvas);
}

std::string FigureSvg(const Figure& figure, const ImageSize& size) {
  SvgCanvas canvas(size.width, size.height);
  DrawFigure(figure, size, canvas);
  return canvas.Finish();
}

std::string FigurePng(const Figure& figure, const ImageSize& size) {
  PngCanvas canvas(size.width, size.height);
  DrawFigure(figure, size, canvas);
  return canvas.Finish();
}

bool IsImagePath(const std::string& path) {
  return EndsWith(path, ".svg") || EndsWith(path, ".png");
}

void WriteFigure(const Figure& figure, const ImageSize& size, const std::string& path) {
  if (EndsWith(path, ".svg")) {
    WriteTextFileAtomically(path, FigureSvg(figure, size));
  } else if (EndsWith(path, ".png")) {
    WriteTextFileAtomically(path, FigurePng(figure, size));
  } else {
    throw InputError({path, 0, 0}, "unknown image type (use .svg or .png)");
  }
}

}  // namespace cuik::plot
