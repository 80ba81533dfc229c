#pragma once
// Mean and sample standard deviation of a few values, summed in the order given (in double),
// so the same trials in the same order give the same bits.
#include <limits>
#include <span>

namespace erl2d::report {

// A statistic with no value (no values to take it of): the reports print it as "n/a".
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct MeanStd {
  double mean = 0;  // arithmetic mean; NaN when there are no values or one is NaN
  double std = 0;   // sample standard deviation (n - 1 denominator); 0 for one value
  int n = 0;        // number of values
  double min = 0;   // smallest value; NaN when there are no values or one is NaN
  double max = 0;   // largest value; likewise
};

// Two passes (mean, then squared deviations), left to right; no compensation needed for the
// tens of values a report averages, and none would change the printed 3 decimals.
MeanStd mean_std(std::span<const double> values);

}  // namespace erl2d::report
