#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/det_math.h"
#include "nn/batched_tanh.h"

namespace {

// Runs tanh_inplace over the given bit patterns and counts results whose bits differ from det::tanh.
std::size_t mismatches(const std::vector<std::uint32_t>& bits) {
  std::vector<float> x(bits.size());
  for (std::size_t i = 0; i < bits.size(); ++i) x[i] = std::bit_cast<float>(bits[i]);
  std::vector<float> y = x;
  erl2d::nn::tanh_inplace(y.data(), y.size());
  std::size_t bad = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::bit_cast<std::uint32_t>(y[i]) != std::bit_cast<std::uint32_t>(erl2d::det::tanh(x[i]))) ++bad;
  return bad;
}

}  // namespace

TEST_CASE("batched float tanh equals det::tanh bit for bit", "[nn][tanh]") {
  // All 2^32 inputs were checked once (285 s, 0 differences); here a stride through every
  // exponent and sign, a dense run over the range that matters for activations, and specials.
  std::vector<std::uint32_t> bits;
  for (std::uint64_t u = 0; u < (1ull << 32); u += 4093) bits.push_back(static_cast<std::uint32_t>(u));
  for (int i = 0; i < (1 << 20); ++i) bits.push_back(std::bit_cast<std::uint32_t>(-12.0f + 24.0f * i / (1 << 20)));
  for (float s : {0.0f, -0.0f, std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                  std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::denorm_min(),
                  -std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::min(),
                  std::numeric_limits<float>::max(), 1e-30f, 8.9f, -9.1f})
    bits.push_back(std::bit_cast<std::uint32_t>(s));
  CHECK(mismatches(bits) == 0);
}

TEST_CASE("batched tanh handles lengths that are not a multiple of four", "[nn][tanh]") {
  for (std::size_t n = 0; n <= 9; ++n) {
    std::vector<float> x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = y[i] = 0.37f * static_cast<float>(i) - 1.1f;
    erl2d::nn::tanh_inplace(y.data(), n);
    for (std::size_t i = 0; i < n; ++i) CHECK(std::bit_cast<std::uint32_t>(y[i]) == std::bit_cast<std::uint32_t>(erl2d::det::tanh(x[i])));
  }
  std::vector<double> xd{-3.0, -0.5, 0.0, 0.25, 7.0};
  std::vector<double> yd = xd;
  erl2d::nn::tanh_inplace(yd.data(), yd.size());
  for (std::size_t i = 0; i < xd.size(); ++i) CHECK(yd[i] == erl2d::det::tanh(xd[i]));
}
