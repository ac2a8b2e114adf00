// A Canvas rasterised with cairo (antialiased shapes, text through fontconfig) into PNG bytes.
#pragma once

#include <string>
#include <vector>

#include "plot/canvas.h"

typedef struct _cairo_surface cairo_surface_t;
typedef struct _cairo cairo_t;

namespace cuik::plot {

/// A width x height ARGB image. Owns its cairo surface and context.
class PngCanvas : public Canvas {
 public:
  /// A transparent image.
  PngCanvas(int width, int height);
  ~PngCanvas() override;
  PngCanvas(const PngCanvas&) = delete;
  PngCanvas& operator=(const PngCanvas&) = delete;

  void Rectangle(double x, double y, double w, double h, const Paint& paint) override;
  void Polygon(const std::vector<Eigen::Vector2d>& points, const Paint& paint) override;
  void Polyline(const std::vector<Eigen::Vector2d>& points, const Paint& paint) override;
  void Text(double x, double y, const std::string& text, double size, Anchor anchor,
            bool vertical) override;
  /// The PNG file bytes.
  std::string Finish() override;

 private:
  void FillAndStroke(const Paint& paint);
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

}  // namespace cuik::plot
