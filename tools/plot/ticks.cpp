#include "tools/plot/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sdnav::tools::plot {
namespace {

void require_finite_range(double lo, double hi, int target_count, const char* what) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::runtime_error(std::string(what) + ": the range must be finite, got [" +
                             std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  if (target_count < 1) {
    throw std::runtime_error(std::string(what) + ": target tick count must be >= 1, got " +
                             std::to_string(target_count));
  }
}

int decimals_for(double step) {
  // A 1-2-5 step 10^k * m needs max(0, -k) decimals; the epsilon guards log10(0.1) = -0.9999...
  return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
}

// Multiples of step from lo to hi; the index form avoids drift from repeated addition.
std::vector<double> multiples(double first_index, double last_index, double step) {
  std::vector<double> v;
  for (double i = first_index; i <= last_index + 1e-9; i += 1.0) v.push_back(i * step);
  return v;
}

}  // namespace

double nice_step(double span, int target_count) {
  const double raw = span / std::max(1, target_count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / magnitude;
  // Round the mantissa to the nearest of 1, 2, 5, 10 on a log scale (thresholds are the
  // geometric means: sqrt(2), sqrt(10), sqrt(50)).
  const double nice = m < 1.4142 ? 1.0 : m < 3.1623 ? 2.0 : m < 7.0711 ? 5.0 : 10.0;
  return nice * magnitude;
}

Ticks nice_ticks(double data_lo, double data_hi, int target_count) {
  require_finite_range(data_lo, data_hi, target_count, "nice_ticks");
  if (data_lo > data_hi) std::swap(data_lo, data_hi);
  if (data_hi - data_lo < 1e-12 * std::max(1.0, std::abs(data_hi))) {
    const double pad = data_lo == 0.0 ? 1.0 : 0.1 * std::abs(data_lo);
    data_lo -= pad;
    data_hi += pad;
  }
  Ticks t;
  t.step = nice_step(data_hi - data_lo, target_count);
  double first = std::floor(data_lo / t.step + 1e-9);
  double last = std::ceil(data_hi / t.step - 1e-9);
  // index * step may round past the data by an ulp: then take one more step.
  if (first * t.step > data_lo) first -= 1.0;
  if (last * t.step < data_hi) last += 1.0;
  t.lo = first * t.step;
  t.hi = last * t.step;
  t.values = multiples(first, last, t.step);
  t.decimals = decimals_for(t.step);
  return t;
}

Ticks ticks_within(double lo, double hi, int target_count) {
  require_finite_range(lo, hi, target_count, "ticks_within");
  if (!(hi > lo)) {
    throw std::runtime_error("ticks_within: the upper limit must exceed the lower, got [" +
                             std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  Ticks t;
  t.lo = lo;
  t.hi = hi;
  t.step = nice_step(hi - lo, target_count);
  t.values = multiples(std::ceil(lo / t.step - 1e-9), std::floor(hi / t.step + 1e-9), t.step);
  t.decimals = decimals_for(t.step);
  return t;
}

std::string format_tick(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, decimals), value);
  std::string s(buf);
  // "-0", "-0.00": a tick at zero computed as -1e-17 must read as zero.
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace sdnav::tools::plot
