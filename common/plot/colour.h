// Colours of plots: an RGB triple, the colour map used for costs and the fixed colours of chart
// states and trees.
#pragma once

#include <cstdint>
#include <string>

namespace cuik::plot {

/// An RGB colour, each channel in [0, 1]. Value type.
struct Rgb {
  double r = 0;  ///< red
  double g = 0;  ///< green
  double b = 0;  ///< blue
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// The colour of t in [0, 1] (clamped) on a perceptually ordered map (dark blue, teal, green,
/// yellow: the viridis stops), so that costs read from dark (low) to light (high).
Rgb CostColour(double t);
/// `#rrggbb`.
std::string Hex(const Rgb& c);
/// A channel as a byte (0..255), rounded.
uint8_t Byte(double channel);

/// The default colour of boxes.
inline constexpr Rgb kBoxColour{0.27, 0.51, 0.71};
/// Charts: closed (fully surrounded by neighbours).
inline constexpr Rgb kClosedChart{0.40, 0.60, 0.85};
/// Charts: open (an unexplored vertex outside the ball, MAX_CHARTS stopped the atlas).
inline constexpr Rgb kOpenChart{0.98, 0.80, 0.20};
/// Charts: frontier (an expansion left the domain).
inline constexpr Rgb kFrontierChart{0.90, 0.30, 0.25};
/// Charts: singular (a bifurcation point).
inline constexpr Rgb kSingularChart{0.75, 0.20, 0.75};
/// Tree rooted at the start.
inline constexpr Rgb kStartTree{0.20, 0.45, 0.80};
/// Tree rooted at the goal.
inline constexpr Rgb kGoalTree{0.20, 0.65, 0.30};
/// Paths.
inline constexpr Rgb kPathColour{0.85, 0.15, 0.15};

}  // namespace cuik::plot
