#include "plot/ticks.h"

#include <cmath>
#include <cstdio>

namespace cuik::plot {

double NiceStep(double lo, double hi, int target) {
  const double span = hi - lo;
  if (!(span > 0) || target < 1) return 0;
  const double raw = span / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / power;  // in [1, 10)
  const double nice = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
  return nice * power;
}

std::vector<double> NiceTicks(double lo, double hi, int target) {
  const double step = NiceStep(lo, hi, target);
  if (step == 0) return {lo};
  std::vector<double> ticks;
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first; k * step <= hi + step * 1e-9; k += 1) {
    const double v = k * step;
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  return ticks;
}

std::string TickLabel(double value, double step) {
  if (std::abs(value) < std::abs(step) * 1e-9) value = 0;
  char text[32];
  const double magnitude = std::max(std::abs(value), std::abs(step));
  if (step > 0 && (magnitude >= 1e5 || magnitude < 1e-3)) {
    std::snprintf(text, sizeof text, "%.3g", value);
  } else {
    const int decimals =
        step > 0 ? std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9))) : 3;
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
  }
  return text;
}

}  // namespace cuik::plot
