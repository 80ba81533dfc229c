#pragma once
// Two samples paired element by element (trial k of both methods ran from seed k, so their first
// generations are the same bits): the paired t-test and Wilcoxon's signed-rank test of the
// differences a[k] - b[k], both two-sided. The rules match SciPy's `ttest_rel(a, b)` and
// `wilcoxon(a, b)` (defaults: zero differences dropped, no continuity correction, method "auto"),
// so a reader can check every number there.
#include <span>

namespace erl2d::report {

struct PairedTest {
  int n = 0;               // pairs
  double mean_diff = 0;    // mean of a[k] - b[k]
  double t = 0;            // paired t statistic; NaN when undefined (n < 2, every difference equal)
  int df = 0;              // its degrees of freedom, n - 1
  double t_p = 0;          // two-sided p-value of t (Boost.Math's Student's t)
  double w = 0;            // Wilcoxon's statistic: the smaller of the rank sums of the positive and
                           // of the negative differences (ranks of |a[k] - b[k]|, ties averaged)
  double w_p = 0;          // two-sided p-value of w
  bool w_exact = false;    // true: the exact null distribution (n <= 50 and no zero difference, as
                           // SciPy's "auto"); false: the normal approximation with the tie correction
  int zeros = 0;           // pairs with a[k] == b[k], left out of w
};

// Compares a[k] with b[k]. Throws std::invalid_argument when the sizes differ or a value is NaN.
PairedTest paired_test(std::span<const double> a, std::span<const double> b);

// P(lo <= W+ <= hi) under the null hypothesis for n nonzero differences without ties: W+ is the
// sum of the ranks of a random subset of 1..n, each of the 2^n subsets equally likely.
double signed_rank_probability(int n, int lo, int hi);

}  // namespace erl2d::report
