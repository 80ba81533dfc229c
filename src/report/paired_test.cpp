#include "report/paired_test.h"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "report/ranks.h"
#include "report/sample_stats.h"

namespace erl2d::report {
namespace {

// How many subsets of 1..n sum to each s (0 .. n(n+1)/2): adding rank r either leaves a subset or
// joins it. Counts are doubles, exact up to 2^53 (n <= 50 needs at most 2^50).
std::vector<double> subset_sum_counts(int n) {
  std::vector<double> c(static_cast<std::size_t>(n * (n + 1) / 2) + 1, 0.0);
  c[0] = 1;
  for (int r = 1; r <= n; ++r)
    for (std::size_t s = static_cast<std::size_t>(r * (r + 1) / 2); s >= static_cast<std::size_t>(r); --s)
      c[s] += c[s - static_cast<std::size_t>(r)];
  return c;
}

}  // namespace

double signed_rank_probability(int n, int lo, int hi) {
  const std::vector<double> c = subset_sum_counts(n);
  double sum = 0;
  for (int s = std::max(lo, 0); s <= hi && s < static_cast<int>(c.size()); ++s) sum += c[static_cast<std::size_t>(s)];
  return sum / std::ldexp(1.0, n);
}

PairedTest paired_test(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) throw std::invalid_argument("paired_test: the samples differ in size");
  PairedTest r;
  r.n = static_cast<int>(a.size());
  r.df = r.n - 1;
  std::vector<double> d(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (std::isnan(a[k]) || std::isnan(b[k])) throw std::invalid_argument("paired_test: a value is NaN");
    d[k] = a[k] - b[k];
  }
  const MeanStd sd = mean_std(d);
  r.mean_diff = sd.mean;
  r.t = r.t_p = r.w = r.w_p = kNaN;
  if (r.n < 2) return r;

  // Paired t: the one-sample t-test of the differences against 0.
  if (sd.std > 0) {
    r.t = sd.mean / (sd.std / std::sqrt(static_cast<double>(r.n)));
    const boost::math::students_t_distribution<double, QuietPolicy> t(r.df);
    r.t_p = 2 * boost::math::cdf(boost::math::complement(t, std::fabs(r.t)));
  }

  // Wilcoxon: rank |d| over the nonzero differences.
  std::vector<double> nonzero, magnitude;
  for (const double x : d)
    if (x != 0) nonzero.push_back(x), magnitude.push_back(std::fabs(x));
  r.zeros = r.n - static_cast<int>(nonzero.size());
  const int count = static_cast<int>(nonzero.size());
  if (count == 0) return r;  // every pair equal: no test (SciPy raises)
  double tie_term = 0;
  const std::vector<double> rank = average_ranks(magnitude, tie_term);
  double r_plus = 0, r_minus = 0;
  for (std::size_t k = 0; k < nonzero.size(); ++k) (nonzero[k] > 0 ? r_plus : r_minus) += rank[k];
  r.w = std::min(r_plus, r_minus);
  r.w_exact = r.n <= 50 && r.zeros == 0;
  if (r.w_exact) {
    // Two-sided: twice the smaller tail of W+ (SciPy reads W+ as a whole number), 1 at the centre.
    const int wp = static_cast<int>(r_plus), total = count * (count + 1) / 2;
    if (2 * wp == total) {
      r.w_p = 1;
    } else {
      const double p_less = signed_rank_probability(count, 0, wp), p_greater = signed_rank_probability(count, wp, total);
      r.w_p = std::min(1.0, 2 * std::min(p_less, p_greater));
    }
  } else {
    const double n = count;
    const double mean = n * (n + 1) / 4;
    const double se = std::sqrt((n * (n + 1) * (2 * n + 1) - tie_term / 2) / 24);
    if (se > 0) {
      const double z = (r.w - mean) / se;
      const boost::math::normal_distribution<double, QuietPolicy> normal;
      r.w_p = 2 * boost::math::cdf(boost::math::complement(normal, std::fabs(z)));
    }
  }
  return r;
}

}  // namespace erl2d::report
