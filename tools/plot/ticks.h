// "Nice" axis ticks: steps of 1, 2 or 5 times a power of ten, with limits on tick values that
// cover the data range, and labels with just enough decimals to tell the ticks apart.
#pragma once

#include <string>
#include <vector>

namespace sdnav::tools::plot {

struct Ticks {
  double lo = 0.0;    // axis limits: the first and last tick
  double hi = 1.0;
  double step = 0.2;
  std::vector<double> values;
  int decimals = 1;   // decimals that label every tick exactly
};

// The 1-2-5 step that splits `span` into about `target_count` intervals.
double nice_step(double span, int target_count);

// Ticks covering [data_lo, data_hi]: lo <= data_lo, hi >= data_hi, both multiples of step.
// A zero-width range is widened around its value. Throws on non-finite input or target < 1.
Ticks nice_ticks(double data_lo, double data_hi, int target_count = 5);

// Ticks between fixed limits (an axis with a prescribed range): every multiple of the nice step
// inside [lo, hi], limits kept as given.
Ticks ticks_within(double lo, double hi, int target_count = 5);

// "1200", "0.25", "-3.5"; never "-0".
std::string format_tick(double value, int decimals);

}  // namespace sdnav::tools::plot
