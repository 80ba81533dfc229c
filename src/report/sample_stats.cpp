#include "report/sample_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace erl2d::report {

MeanStd mean_std(std::span<const double> values) {
  MeanStd s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) {
    s.mean = s.std = s.min = s.max = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double sum = 0;
  bool nan = false;
  s.min = s.max = values.front();
  for (const double v : values) {
    sum += v;
    nan = nan || std::isnan(v);
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  if (nan) s.min = s.max = std::numeric_limits<double>::quiet_NaN();
  s.mean = sum / static_cast<double>(values.size());
  if (values.size() == 1) {
    s.std = std::isnan(s.mean) ? s.mean : 0.0;
    return s;
  }
  double sq = 0;
  for (const double v : values) sq += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(sq / static_cast<double>(values.size() - 1));  // sqrt is correctly rounded (IEEE)
  return s;
}

}  // namespace erl2d::report
