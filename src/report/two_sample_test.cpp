#include "report/two_sample_test.h"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "report/ranks.h"
#include "report/sample_stats.h"

namespace erl2d::report {
namespace {

// P(U >= u) under the null hypothesis, without ties. The number of orderings of m a's and n
// b's whose U is k obeys f(m, n, k) = f(m - 1, n, k - n) + f(m, n - 1, k): the largest value
// is an a (above all n b's) or a b. U's distribution is the same for (m, n) and (n, m), so m is
// the smaller size; rows over n are kept for the previous m only. Counts are doubles, exact up
// to 2^53 orderings (far beyond the sizes where the exact test is used).
double exact_upper_tail(int n_a, int n_b, int u) {
  const int m_max = std::min(n_a, n_b), n_max = std::max(n_a, n_b);
  using Row = std::vector<std::vector<double>>;  // [n][k]
  auto base = [&] {  // m = 0: one ordering, U = 0
    Row r(static_cast<std::size_t>(n_max) + 1);
    for (auto& v : r) v.assign(1, 1.0);
    return r;
  };
  Row prev = base();
  for (int m = 1; m <= m_max; ++m) {
    Row cur(static_cast<std::size_t>(n_max) + 1);
    cur[0].assign(1, 1.0);
    for (int n = 1; n <= n_max; ++n) {
      const std::vector<double>& a_last = prev[static_cast<std::size_t>(n)];     // f(m - 1, n, .)
      const std::vector<double>& b_last = cur[static_cast<std::size_t>(n - 1)];  // f(m, n - 1, .)
      std::vector<double>& f = cur[static_cast<std::size_t>(n)];
      f.assign(static_cast<std::size_t>(m * n) + 1, 0.0);
      for (std::size_t k = 0; k < a_last.size(); ++k) f[k + static_cast<std::size_t>(n)] += a_last[k];
      for (std::size_t k = 0; k < b_last.size(); ++k) f[k] += b_last[k];
    }
    prev = std::move(cur);
  }
  const std::vector<double>& dist = prev[static_cast<std::size_t>(n_max)];
  double total = 0, tail = 0;
  for (std::size_t k = 0; k < dist.size(); ++k) {
    total += dist[k];
    if (static_cast<int>(k) >= u) tail += dist[k];
  }
  return tail / total;
}

}  // namespace

TwoSampleTest two_sample_test(std::span<const double> a, std::span<const double> b) {
  for (std::span<const double> s : {a, b})
    for (double x : s)
      if (std::isnan(x)) throw std::invalid_argument("two_sample_test: a value is NaN");
  TwoSampleTest r;
  r.n_a = static_cast<int>(a.size());
  r.n_b = static_cast<int>(b.size());
  const MeanStd sa = mean_std(a), sb = mean_std(b);
  r.mean_a = sa.mean;
  r.mean_b = sb.mean;
  r.mean_diff = sa.mean - sb.mean;
  if (r.n_a < 2 || r.n_b < 2) {
    r.welch_t = r.welch_df = r.welch_p = r.cohens_d = r.u = r.mwu_p = r.rank_biserial = kNaN;
    return r;
  }
  const double na = r.n_a, nb = r.n_b;

  // Welch: t = (ma - mb) / sqrt(va/na + vb/nb), df by Welch-Satterthwaite.
  const double va = sa.std * sa.std, vb = sb.std * sb.std;
  const double qa = va / na, qb = vb / nb, se2 = qa + qb;
  if (se2 > 0) {
    r.welch_t = r.mean_diff / std::sqrt(se2);
    r.welch_df = se2 * se2 / (qa * qa / (na - 1) + qb * qb / (nb - 1));
    const boost::math::students_t_distribution<double, QuietPolicy> t(r.welch_df);
    r.welch_p = 2 * boost::math::cdf(boost::math::complement(t, std::fabs(r.welch_t)));
  } else {
    r.welch_t = r.welch_df = r.welch_p = kNaN;
  }
  const double pooled = std::sqrt(((na - 1) * va + (nb - 1) * vb) / (na + nb - 2));
  r.cohens_d = pooled > 0 ? r.mean_diff / pooled : kNaN;

  // Mann-Whitney: U of a from the rank sum of a over the pooled sample.
  std::vector<double> both(a.begin(), a.end());
  both.insert(both.end(), b.begin(), b.end());
  double tie_term = 0;
  const std::vector<double> rank = average_ranks(both, tie_term);
  double ra = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ra += rank[i];
  r.u = ra - na * (na + 1) / 2;
  r.rank_biserial = 2 * r.u / (na * nb) - 1;
  const double u_big = std::max(r.u, na * nb - r.u);  // the two-sided test looks at the larger U
  r.mwu_exact = tie_term == 0 && std::min(r.n_a, r.n_b) <= 8;
  if (r.mwu_exact) {
    r.mwu_p = std::min(1.0, 2 * exact_upper_tail(r.n_a, r.n_b, static_cast<int>(u_big)));
  } else {
    const double n = na + nb;
    const double sigma = std::sqrt(na * nb / 12 * ((n + 1) - tie_term / (n * (n - 1))));
    if (sigma > 0) {
      const double z = (u_big - na * nb / 2 - 0.5) / sigma;  // continuity correction
      const boost::math::normal_distribution<double, QuietPolicy> normal;
      r.mwu_p = std::min(1.0, 2 * boost::math::cdf(boost::math::complement(normal, z)));
    } else {
      r.mwu_p = kNaN;  // every value equal
    }
  }
  return r;
}

}  // namespace erl2d::report
