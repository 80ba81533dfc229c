#pragma once
// Two independent samples compared the way a results section does: the difference of the means,
// Welch's t-test and the Mann-Whitney U test (both two-sided), Cohen's d and the rank-biserial
// correlation. The distributions come from Boost.Math; the rules match SciPy's
// `ttest_ind(a, b, equal_var=False)` and `mannwhitneyu(a, b)` (method "auto"), so a reader can
// check every number there.
#include <span>
#include <string>

namespace erl2d::report {

struct TwoSampleTest {
  int n_a = 0, n_b = 0;     // sample sizes
  double mean_a = 0;        // mean of a
  double mean_b = 0;        // mean of b
  double mean_diff = 0;     // mean(a) - mean(b)
  double welch_t = 0;       // Welch's t statistic (a - b); NaN when undefined (n < 2, both variances 0)
  double welch_df = 0;      // Welch-Satterthwaite degrees of freedom
  double welch_p = 0;       // two-sided p-value of the t statistic
  double cohens_d = 0;      // (mean_a - mean_b) / pooled sample std; NaN when the pooled std is 0
  double u = 0;             // Mann-Whitney U of a: pairs with a > b, plus half the ties
  double mwu_p = 0;         // two-sided p-value of U
  bool mwu_exact = false;   // true: exact null distribution (no ties, a sample of <= 8); false: normal approximation
                            // with tie and continuity corrections
  double rank_biserial = 0; // 2 U / (n_a n_b) - 1, in [-1, 1]; > 0 when a tends to be larger
};

// Compares a with b. Values are used in the order given (sums left to right), so the same
// samples give the same bits. NaN values are not allowed (std::invalid_argument); a sample of
// fewer than two values gives NaN statistics and p-values.
TwoSampleTest two_sample_test(std::span<const double> a, std::span<const double> b);

}  // namespace erl2d::report
