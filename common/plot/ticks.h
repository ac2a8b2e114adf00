// Axis ticks at "nice" values (1, 2 or 5 times a power of ten), as plotting programs choose them.
#pragma once

#include <string>
#include <vector>

namespace cuik::plot {

/// Evenly spaced tick values covering [lo, hi]: the step is 1, 2 or 5 times a power of ten,
/// chosen so that there are about `target` intervals; the ticks returned lie within [lo, hi].
/// lo == hi gives that single value.
std::vector<double> NiceTicks(double lo, double hi, int target = 6);
/// The step NiceTicks uses (0 when lo == hi).
double NiceStep(double lo, double hi, int target = 6);
/// A tick label with just the digits the step needs ("0.5", "-3", "1e-05"), without "-0".
std::string TickLabel(double value, double step);

}  // namespace cuik::plot
