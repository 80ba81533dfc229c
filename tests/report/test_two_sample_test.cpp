// Welch's t-test, Mann-Whitney U and the effect sizes against SciPy 1.10.1 (Debian
// python3-scipy), computed independently with:
//   from scipy import stats; import numpy as np
//   t = stats.ttest_ind(a, b, equal_var=False); u = stats.mannwhitneyu(a, b)
//   d = (mean(a) - mean(b)) / sqrt(((na-1) var(a, ddof=1) + (nb-1) var(b, ddof=1)) / (na+nb-2))
//   df = Welch-Satterthwaite from var(a, ddof=1)/na and var(b, ddof=1)/nb; r = 2 U / (na nb) - 1
// The fixtures cover a tie (normal approximation with tie correction), small samples without
// ties (exact U distribution) and two samples of a dozen (normal approximation).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "report/two_sample_test.h"

namespace {

struct Expected {
  double t, df, t_p, d, u, u_p, r;
  bool exact;
};

void check(const std::vector<double>& a, const std::vector<double>& b, const Expected& e) {
  const erl2d::report::TwoSampleTest r = erl2d::report::two_sample_test(a, b);
  CHECK(r.n_a == static_cast<int>(a.size()));
  CHECK(r.n_b == static_cast<int>(b.size()));
  CHECK(r.welch_t == Approx(e.t).epsilon(1e-12));
  CHECK(r.welch_df == Approx(e.df).epsilon(1e-12));
  CHECK(r.welch_p == Approx(e.t_p).epsilon(1e-9));
  CHECK(r.cohens_d == Approx(e.d).epsilon(1e-12));
  CHECK(r.u == e.u);
  CHECK(r.mwu_p == Approx(e.u_p).epsilon(1e-9));
  CHECK(r.rank_biserial == Approx(e.r).epsilon(1e-12));
  CHECK(r.mwu_exact == e.exact);
}

}  // namespace

TEST_CASE("two_sample_test agrees with SciPy: a tie, so the U test is approximated", "[report][stats]") {
  check({5.2, 3.1, 4.8, 6.0, 2.9, 5.5}, {2.0, 3.3, 1.8, 2.9, 4.1, 2.2, 3.0},
        {2.9956138393252, 8.204464021102346, 0.016700783942825453, 1.7280106661551558, 36.5, 0.03188840334133075,
         0.7380952380952381, false});
}

TEST_CASE("two_sample_test agrees with SciPy: small samples without ties, exact U", "[report][stats]") {
  check({1.5, 2.5, 3.7, 0.4, 2.2}, {3.9, 4.4, 2.6, 5.1, 3.3, 4.0},
        {-2.801667400680398, 7.059061248308626, 0.026234055779843442, -1.7544732347350103, 2.0, 0.017316017316017316,
         -0.8666666666666667, true});
}

TEST_CASE("two_sample_test agrees with SciPy: a dozen values each", "[report][stats]") {
  check({169.25, 150.1, 120.7, 180.3, 99.5, 140.2, 160.0, 171.9, 133.3, 155.5, 148.8, 162.4},
        {150.447, 140.0, 131.2, 145.9, 120.1, 138.8, 149.9, 128.4, 152.2, 141.7, 136.6},
        {1.3359353404592287, 15.329480863161791, 0.20106595360388652, 0.5406798273112484, 93.0, 0.10289828405120355,
         0.40909090909090917, false});
}

TEST_CASE("two_sample_test: degenerate samples give NaN, not an error", "[report][stats]") {
  const auto one = erl2d::report::two_sample_test(std::vector<double>{1.0}, std::vector<double>{2.0, 3.0});
  CHECK(std::isnan(one.welch_p));
  CHECK(std::isnan(one.mwu_p));
  CHECK(one.mean_diff == -1.5);
  const auto flat = erl2d::report::two_sample_test(std::vector<double>{2.0, 2.0}, std::vector<double>{2.0, 2.0, 2.0});
  CHECK(std::isnan(flat.welch_t));
  CHECK(std::isnan(flat.cohens_d));
  CHECK(std::isnan(flat.mwu_p));
  CHECK(flat.rank_biserial == 0.0);
  CHECK_THROWS_AS(erl2d::report::two_sample_test(std::vector<double>{NAN, 1.0}, std::vector<double>{2.0, 3.0}),
                  std::invalid_argument);
}
