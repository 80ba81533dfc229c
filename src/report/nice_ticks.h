#pragma once
// Axis ticks at 1, 2 or 5 times a power of ten, as a reader expects them.
#include <vector>

namespace erl2d::report {

struct Ticks {
  double lo = 0;               // axis start (a tick when `snap`), data units
  double hi = 1;               // axis end (a tick when `snap`), data units
  double step = 1;             // distance between ticks, data units
  std::vector<double> values;  // tick positions in [lo, hi], ascending
  int decimals = 0;            // decimals that print every tick exactly enough
};

// About `target` intervals over [lo, hi] (widened when empty), step at least `min_step`
// (0: none). `snap` widens the axis to whole ticks; otherwise it stays [lo, hi] and only the
// ticks inside are listed. No libm beyond floor/ceil (exact), so the output is the same everywhere.
Ticks nice_ticks(double lo, double hi, int target, double min_step, bool snap);

}  // namespace erl2d::report
