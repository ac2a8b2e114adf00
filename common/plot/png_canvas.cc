#include "plot/png_canvas.h"

#include <cairo.h>

#include <stdexcept>

namespace cuik::plot {
namespace {

cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

PngCanvas::PngCanvas(int width, int height)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height)),
      cr_(cairo_create(surface_)) {
  if (cairo_status(cr_) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo: cannot create the image");
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

PngCanvas::~PngCanvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void PngCanvas::FillAndStroke(const Paint& p) {
  if (p.fill_alpha > 0) {
    cairo_set_source_rgba(cr_, p.fill.r, p.fill.g, p.fill.b, p.fill_alpha);
    if (p.stroke_width > 0) {
      cairo_fill_preserve(cr_);
    } else {
      cairo_fill(cr_);
    }
  }
  if (p.stroke_width > 0) {
    cairo_set_source_rgb(cr_, p.stroke.r, p.stroke.g, p.stroke.b);
    cairo_set_line_width(cr_, p.stroke_width);
    cairo_stroke(cr_);
  }
  cairo_new_path(cr_);
}

void PngCanvas::Rectangle(double x, double y, double w, double h, const Paint& paint) {
  cairo_rectangle(cr_, x, y, w, h);
  FillAndStroke(paint);
}

void PngCanvas::Polygon(const std::vector<Eigen::Vector2d>& points, const Paint& paint) {
  if (points.empty()) return;
  cairo_move_to(cr_, points[0].x(), points[0].y());
  for (size_t i = 1; i < points.size(); ++i) cairo_line_to(cr_, points[i].x(), points[i].y());
  cairo_close_path(cr_);
  FillAndStroke(paint);
}

void PngCanvas::Polyline(const std::vector<Eigen::Vector2d>& points, const Paint& paint) {
  if (points.empty()) return;
  cairo_move_to(cr_, points[0].x(), points[0].y());
  for (size_t i = 1; i < points.size(); ++i) cairo_line_to(cr_, points[i].x(), points[i].y());
  Paint p = paint;
  p.fill_alpha = 0;
  FillAndStroke(p);
}

void PngCanvas::Text(double x, double y, const std::string& text, double size, Anchor anchor,
                     bool vertical) {
  if (text.empty()) return;
  cairo_save(cr_);
  cairo_set_font_size(cr_, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr_, text.c_str(), &e);
  const double shift = anchor == Anchor::kStart    ? 0
                       : anchor == Anchor::kMiddle ? e.x_advance / 2
                                                   : e.x_advance;
  cairo_translate(cr_, x, y);
  if (vertical) cairo_rotate(cr_, -M_PI / 2);
  cairo_move_to(cr_, -shift, 0);
  cairo_set_source_rgb(cr_, 0, 0, 0);
  cairo_show_text(cr_, text.c_str());
  cairo_restore(cr_);
}

std::string PngCanvas::Finish() {
  cairo_surface_flush(surface_);
  std::string bytes;
  if (cairo_surface_write_to_png_stream(surface_, AppendToString, &bytes) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo: cannot encode the PNG");
  return bytes;
}

}  // namespace cuik::plot
