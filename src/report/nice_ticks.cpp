#include "report/nice_ticks.h"

#include <algorithm>
#include <cmath>

namespace erl2d::report {

Ticks nice_ticks(double lo, double hi, int target, double min_step, bool snap) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {  // nothing to show: a unit axis
    lo = -1;
    hi = 1;
  }
  if (!(hi > lo)) {  // one value (or none): give it room around it
    const double d = std::max(1.0, std::fabs(lo) * 0.05);
    lo -= d;
    hi += d;
  }
  // Spans too wide for double (near 1e308) or too narrow for the values' own precision give no
  // usable steps (and loops that never end): fall back to a plain axis around the values.
  if (!std::isfinite(hi - lo) || (hi - lo) < 1e-9 * std::max(std::fabs(lo), std::fabs(hi))) {
    const double mid = std::isfinite(lo + hi) ? 0.5 * lo + 0.5 * hi : 0.0;
    const double half = std::isfinite(mid) ? std::max(1.0, std::fabs(mid) * 0.05) : 1.0;
    Ticks t;
    t.lo = mid - half;
    t.hi = mid + half;
    t.step = half;
    t.decimals = 0;
    t.values = {t.lo, mid, t.hi};
    return t;
  }
  const double raw = std::max((hi - lo) / std::max(target, 1), min_step);
  double p = 1;
  int decimals = 0;
  while (p * 10 <= raw) p *= 10;
  while (p > raw) {
    p /= 10;
    ++decimals;
  }
  double step = 10 * p;
  for (const double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  if (step >= 10 * p) decimals = std::max(decimals - 1, 0);
  Ticks t;
  t.step = step;
  t.decimals = std::min(decimals, 12);
  const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
  if (snap) {
    t.lo = std::min(lo, std::floor(lo / step + 1e-9) * step);
    t.hi = std::max(hi, std::ceil(hi / step - 1e-9) * step);
  } else {
    t.lo = lo;
    t.hi = hi;
  }
  const double from = snap ? std::floor(lo / step + 1e-9) : first, to = snap ? std::ceil(hi / step - 1e-9) : last;
  for (double k = from; k <= to && t.values.size() < 1000; k += 1)
    t.values.push_back(k * step + 0.0);  // + 0.0: no "-0" label
  return t;
}

}  // namespace erl2d::report
