#include "plot/svg_canvas.h"

#include <fmt/format.h>

namespace cuik::plot {
namespace {

std::string PaintAttributes(const Paint& p) {
  std::string a = fmt::format("class=\"{}\"", p.role);
  if (p.fill_alpha > 0) {
    a += fmt::format(" fill=\"{}\"", Hex(p.fill));
    if (p.fill_alpha < 1) a += fmt::format(" fill-opacity=\"{:.3g}\"", p.fill_alpha);
  } else {
    a += " fill=\"none\"";
  }
  if (p.stroke_width > 0) {
    a += fmt::format(" stroke=\"{}\" stroke-width=\"{:.3g}\"", Hex(p.stroke), p.stroke_width);
  }
  return a;
}

std::string Points(const std::vector<Eigen::Vector2d>& points) {
  std::string s;
  for (const Eigen::Vector2d& p : points)
    s += fmt::format("{}{:.2f},{:.2f}", s.empty() ? "" : " ", p.x(), p.y());
  return s;
}

}  // namespace

std::string XmlEscape(const std::string& text) {
  std::string s;
  for (char c : text) {
    switch (c) {
      case '&':
        s += "&amp;";
        break;
      case '<':
        s += "&lt;";
        break;
      case '>':
        s += "&gt;";
        break;
      case '"':
        s += "&quot;";
        break;
      default:
        s += c;
    }
  }
  return s;
}

SvgCanvas::SvgCanvas(int width, int height) {
  out_
      << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << fmt::format(
             "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" "
             "height=\"{1}\" "
             "viewBox=\"0 0 {0} {1}\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n",
             width, height);
}

void SvgCanvas::Rectangle(double x, double y, double w, double h, const Paint& paint) {
  out_ << fmt::format("<rect {} x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"/>\n",
                      PaintAttributes(paint), x, y, w, h);
}

void SvgCanvas::Polygon(const std::vector<Eigen::Vector2d>& points, const Paint& paint) {
  out_ << fmt::format("<polygon {} points=\"{}\"/>\n", PaintAttributes(paint), Points(points));
}

void SvgCanvas::Polyline(const std::vector<Eigen::Vector2d>& points, const Paint& paint) {
  Paint p = paint;
  p.fill_alpha = 0;
  out_ << fmt::format("<polyline {} stroke-linejoin=\"round\" points=\"{}\"/>\n",
                      PaintAttributes(p), Points(points));
}

void SvgCanvas::Text(double x, double y, const std::string& text, double size, Anchor anchor,
                     bool vertical) {
  if (text.empty()) return;
  const char* a = anchor == Anchor::kStart ? "start" : anchor == Anchor::kMiddle ? "middle" : "end";
  const std::string rotate =
      vertical ? fmt::format(" transform=\"rotate(-90 {:.2f} {:.2f})\"", x, y) : "";
  out_ << fmt::format(
      "<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"{:.3g}\" text-anchor=\"{}\"{}>{}</text>\n", x, y,
      size, a, rotate, XmlEscape(text));
}

std::string SvgCanvas::Finish() {
  out_ << "</svg>\n";
  return out_.str();
}

}  // namespace cuik::plot
