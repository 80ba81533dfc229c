// The paired t-test and Wilcoxon's signed-rank test against SciPy 1.10.1 (Debian python3-scipy):
//   from scipy import stats
//   t = stats.ttest_rel(a, b); w = stats.wilcoxon(a, b)   # defaults: zero_method "wilcox", method "auto"
// on the 20 thesis pairs (each method's final best agents, trial k of ERL against trial k of RL
// only, the values erl2d report reads from golden/thesis) and on fixtures for each form of W's
// p-value: exact, exact with a tie (SciPy then reads W+ as a whole number), and the normal
// approximation (zero differences, ties, more than 50 pairs).
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "golden/golden_set.h"
#include "report/aggregate.h"
#include "report/paired_test.h"

namespace {

using erl2d::report::PairedTest;

struct ExpectedPaired {
  double t, t_p, w, w_p;
  bool exact;
};

void check_paired(const PairedTest& r, std::size_t n, const ExpectedPaired& e) {
  CHECK(r.n == static_cast<int>(n));
  CHECK(r.df == static_cast<int>(n) - 1);
  CHECK(r.t == Approx(e.t).epsilon(1e-12));
  CHECK(r.t_p == Approx(e.t_p).epsilon(1e-9));
  CHECK(r.w == e.w);
  CHECK(r.w_p == Approx(e.w_p).epsilon(1e-9));
  CHECK(r.w_exact == e.exact);
}

void check_paired(const std::vector<double>& a, const std::vector<double>& b, const ExpectedPaired& e) {
  check_paired(erl2d::report::paired_test(a, b), a.size(), e);
}

// Final best agents of golden/thesis, trials 0-19 (fitness as the golden's decimals, m).
const std::vector<double> kErlFitness = {169.24954, 27.06083,  63.752827, 151.38591, 96.06372,  105.567055, 94.363754,
                                         19.280855, 102.93172, 34.345535, 105.524765, 100.25314, 91.61657,  135.54286,
                                         87.98465,  44.178123, 104.19633, 29.663326,  166.3444,  61.405838};
const std::vector<double> kRlOnlyFitness = {150.44678, 45.34251,  41.537983, 46.18641,  44.7225,   42.343407, 40.83561,
                                            49.087658, 77.99453,  43.967655, 40.519184, 45.398834, 42.480873, 45.696796,
                                            45.032444, 34.3073,   63.71432,  97.4244,   37.52972,  42.515823};

}  // namespace

TEST_CASE("paired_test agrees with SciPy on the 20 thesis pairs (exact W)", "[report][stats]") {
  check_paired(kErlFitness, kRlOnlyFitness, {3.4464632557817283, 0.0027045092602556524, 29.0, 0.0031528472900390625, true});
}

TEST_CASE("paired_test agrees with SciPy: exact W with a tie", "[report][stats]") {
  check_paired({1.5, 2.5, 3.7, 0.4, 2.2, 3.1}, {1.1, 2.9, 2.6, 0.1, 1.3, 2.05},
               {2.372071560808483, 0.06378863170036772, 2.5, 0.15625, true});
}

TEST_CASE("paired_test agrees with SciPy: zero differences and ties, so W is approximated", "[report][stats]") {
  const std::vector<double> a = {5.0, 3.5, 7.25, 2.0, 9.0, 4.0, 6.5, 8.0, 1.0, 3.0, 7.0, 5.5};
  const std::vector<double> b = {4.0, 3.5, 6.25, 3.0, 7.0, 4.0, 5.0, 9.0, 1.5, 1.0, 6.0, 3.5};
  const PairedTest r = erl2d::report::paired_test(a, b);
  CHECK(r.zeros == 2);
  check_paired(r, a.size(), {2.034988076276673, 0.06667652124756979, 9.0, 0.05539216468655298, false});
}

TEST_CASE("paired_test agrees with SciPy: more than 50 pairs, so W is approximated", "[report][stats]") {
  std::vector<double> a, b;
  for (int i = 0; i < 60; ++i) {
    a.push_back(i * 0.37 + (i % 7) * 0.11);
    b.push_back(i * 0.36 + (i % 5) * 0.13);
  }
  check_paired(a, b, {8.265341250414002, 1.9498547342040426e-11, 112.0, 5.392447424621504e-09, false});
}

TEST_CASE("signed_rank_probability: the null distribution of W+ sums to 1 and is symmetric", "[report][stats]") {
  for (const int n : {1, 5, 20, 50}) {
    const int total = n * (n + 1) / 2;
    CHECK(erl2d::report::signed_rank_probability(n, 0, total) == 1.0);
    for (const int w : {0, 1, total / 3})
      CHECK(erl2d::report::signed_rank_probability(n, 0, w) == erl2d::report::signed_rank_probability(n, total - w, total));
  }
  CHECK(erl2d::report::signed_rank_probability(3, 3, 3) == 0.25);  // {3} and {1, 2} of 8 subsets
}

TEST_CASE("paired_test: degenerate pairs give NaN, and unequal sizes or NaN are refused", "[report][stats]") {
  const PairedTest one = erl2d::report::paired_test(std::vector<double>{1.0}, std::vector<double>{2.0});
  CHECK(std::isnan(one.t_p));
  CHECK(std::isnan(one.w_p));
  const PairedTest same = erl2d::report::paired_test(std::vector<double>{1.0, 2.0}, std::vector<double>{1.0, 2.0});
  CHECK(std::isnan(same.t));
  CHECK(std::isnan(same.w));
  CHECK(same.zeros == 2);
  CHECK_THROWS_AS(erl2d::report::paired_test(std::vector<double>{1.0, 2.0}, std::vector<double>{1.0}), std::invalid_argument);
  CHECK_THROWS_AS(erl2d::report::paired_test(std::vector<double>{1.0, NAN}, std::vector<double>{1.0, 2.0}),
                  std::invalid_argument);
}

TEST_CASE("the thesis report pairs ERL and RL only by seed and gives SciPy's paired numbers", "[report][stats][published]") {
  const erl2d::report::Summary s =
      erl2d::report::aggregate(erl2d::golden::golden_trial_tables(ERL2D_SOURCE_DIR "/golden/thesis"));
  REQUIRE(s.comparisons.size() == 1);
  const auto& c = s.comparisons[0];
  REQUIRE(c.paired_fitness);
  REQUIRE(c.paired_return);
  check_paired(*c.paired_fitness, 20, {3.4464632557817283, 0.0027045092602556524, 29.0, 0.0031528472900390625, true});
  check_paired(*c.paired_return, 20, {3.0281201265151414, 0.006916920936083356, 34.0, 0.006389617919921875, true});
}
