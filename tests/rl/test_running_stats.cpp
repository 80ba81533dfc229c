#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "rl/running_stats.h"

using namespace erl2d;

TEST_CASE("running statistics equal a two-pass computation", "[rl][normalizer]") {
  Stream s(11, Purpose::kTest);
  const int n = 5000, dim = 3;
  std::vector<std::vector<float>> xs(n, std::vector<float>(dim));
  for (auto& x : xs)
    for (int d = 0; d < dim; ++d) x[d] = static_cast<float>(s.normal() * (d + 1) + 10.0 * d);
  rl::RunningStats rs(dim);
  for (const auto& x : xs) rs.update(x);
  for (int d = 0; d < dim; ++d) {
    double mean = 0;
    for (const auto& x : xs) mean += x[d];
    mean /= n;
    double var = 0;
    for (const auto& x : xs) var += (x[d] - mean) * (x[d] - mean);
    var /= n;
    // The 1e-4 pseudo-count of the prior (mean 0, var 1) shifts the result by about 1e-4 / n.
    CHECK(rs.mean[d] == Approx(mean).epsilon(1e-6).margin(1e-6));
    CHECK(rs.var[d] == Approx(var).epsilon(1e-5));
  }
  CHECK(rs.count == Approx(n + 1e-4));
}

TEST_CASE("observation normaliser centres, scales and clips", "[rl][normalizer]") {
  rl::ObsNormalizer norm(2, 10.0f);
  std::vector<float> out(2);
  for (int i = 0; i < 1000; ++i) {
    const std::vector<float> x = {static_cast<float>(i % 2 ? 3 : 1), 5.0f};
    norm.normalize(x, out, true);
  }
  const std::vector<float> probe = {3.0f, 1000.0f};
  norm.normalize(probe, out, false);
  CHECK(out[0] == Approx(1.0).epsilon(1e-3));  // mean 2, std 1
  CHECK(out[1] == 10.0f);                      // clipped
}

TEST_CASE("reward scaler divides by the std of the discounted return", "[rl][normalizer]") {
  rl::RewardScaler scaler(0.9, 10.0f);
  rl::RunningStats ref(1);
  double ret = 0;
  for (int t = 0; t < 200; ++t) {
    const float r = static_cast<float>(t % 3);
    const float scaled = scaler.scale(r);
    ret = ret * 0.9 + r;
    ref.update_scalar(ret);
    REQUIRE(scaled == static_cast<float>(std::min(10.0, std::max(-10.0, r / std::sqrt(ref.var[0] + 1e-8)))));
  }
  scaler.end_episode();
  CHECK(scaler.discounted_return() == 0.0);
}
