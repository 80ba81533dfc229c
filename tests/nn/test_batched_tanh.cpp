#include <catch2/catch.hpp>

#include "support/ulp.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/det_math.h"
#include "nn/batched_tanh.h"

namespace {

using erl2d::test::ulp_distance;


// A stride through every exponent and sign, a dense run over the activations' range, specials.
std::vector<float> samples() {
  std::vector<float> x;
  for (std::uint64_t u = 0; u < (1ull << 32); u += 4093) x.push_back(std::bit_cast<float>(static_cast<std::uint32_t>(u)));
  for (int i = 0; i < (1 << 20); ++i) x.push_back(-12.0f + 24.0f * static_cast<float>(i) / (1 << 20));
  for (float s : {0.0f, -0.0f, std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                  std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(),
                  std::numeric_limits<float>::min(), std::numeric_limits<float>::max(), 1e-30f, 0.0004f,
                  -0.0004f, 7.9053111f, 8.9f, -9.1f})
    x.push_back(s);
  return x;
}

}  // namespace

TEST_CASE("the SSE2 tanh equals the scalar rational tanh bit for bit", "[nn][tanh]") {
  const std::vector<float> x = samples();
  std::vector<float> y = x;
  erl2d::nn::tanh_inplace(y.data(), y.size());
  std::size_t bad = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const float s = erl2d::nn::rational_tanh(x[i]);
    if (std::isnan(s) ? !std::isnan(y[i]) : std::bit_cast<std::uint32_t>(s) != std::bit_cast<std::uint32_t>(y[i])) ++bad;
  }
  CHECK(bad == 0);
}

TEST_CASE("the rational tanh is within 8 ulp of det::tanh and keeps NaN", "[nn][tanh]") {
  std::int64_t worst = 0;
  for (float v : samples()) {
    if (std::isnan(v)) continue;
    const float r = erl2d::nn::rational_tanh(v);
    REQUIRE(std::abs(r) <= 1.0f);
    worst = std::max(worst, ulp_distance(r, erl2d::det::tanh(v)));
  }
  INFO("worst distance " << worst << " ulp");
  CHECK(worst <= 8);
  CHECK(std::isnan(erl2d::nn::rational_tanh(std::numeric_limits<float>::quiet_NaN())));
  std::vector<float> nan4(5, std::numeric_limits<float>::quiet_NaN());
  erl2d::nn::tanh_inplace(nan4.data(), nan4.size());
  for (float v : nan4) CHECK(std::isnan(v));
  CHECK(erl2d::nn::rational_tanh(-0.0f) == 0.0f);
  CHECK(std::signbit(erl2d::nn::rational_tanh(-0.0f)));
}

TEST_CASE("batched tanh handles lengths that are not a multiple of four", "[nn][tanh]") {
  for (std::size_t n = 0; n <= 9; ++n) {
    std::vector<float> x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = y[i] = 0.37f * static_cast<float>(i) - 1.1f;
    erl2d::nn::tanh_inplace(y.data(), n);
    for (std::size_t i = 0; i < n; ++i)
      CHECK(std::bit_cast<std::uint32_t>(y[i]) == std::bit_cast<std::uint32_t>(erl2d::nn::rational_tanh(x[i])));
  }
  std::vector<double> xd{-3.0, -0.5, 0.0, 0.25, 7.0};
  std::vector<double> yd = xd;
  erl2d::nn::tanh_inplace(yd.data(), yd.size());
  for (std::size_t i = 0; i < xd.size(); ++i) CHECK(yd[i] == erl2d::det::tanh(xd[i]));
}
