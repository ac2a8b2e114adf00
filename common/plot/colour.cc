#include "plot/colour.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace cuik::plot {

Rgb CostColour(double t) {
  // Five stops of matplotlib's viridis, linearly interpolated.
  static constexpr std::array<Rgb, 5> kStops{{{0.267, 0.005, 0.329},
                                              {0.230, 0.322, 0.546},
                                              {0.128, 0.567, 0.551},
                                              {0.369, 0.789, 0.383},
                                              {0.993, 0.906, 0.144}}};
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0) * (kStops.size() - 1);
  const size_t i = std::min(static_cast<size_t>(t), kStops.size() - 2);
  const double f = t - i;
  const Rgb& a = kStops[i];
  const Rgb& b = kStops[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

uint8_t Byte(double channel) {
  return static_cast<uint8_t>(std::lround(std::clamp(channel, 0.0, 1.0) * 255));
}

std::string Hex(const Rgb& c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", Byte(c.r), Byte(c.g), Byte(c.b));
  return text;
}

}  // namespace cuik::plot
