#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <vector>

#include "core/rng.h"
#include "nn/affine_kernel.h"
#include "nn/nn_test_support.h"
#include "support/same_bits.h"

namespace {

using erl2d::nn_test::randoms;

using erl2d::test::same_bits;

}  // namespace

TEST_CASE("SSE2 float kernel matches the scalar reference bit for bit", "[nn][affine]") {
  erl2d::Stream rng(11, erl2d::Purpose::kTest, {1});
  std::size_t bad = 0, total = 0;
  for (int out : {1, 2, 3, 4, 5, 7, 8, 12, 13, 16, 17, 31, 33, 64})
    for (int in : {1, 3, 8, 24, 64})
      for (int n : {1, 2, 3, 5, 8}) {
        const int ldx = in + 3, ldz = out + 1;  // padded columns: strides are honoured
        const auto W = randoms(rng, static_cast<std::size_t>(out) * in);
        const auto b = randoms(rng, out);
        const auto X = randoms(rng, static_cast<std::size_t>(ldx) * n);
        std::vector<float> z(static_cast<std::size_t>(ldz) * n, 0.0f), r(z.size(), 0.0f);
        erl2d::nn::affine_columns(W.data(), out, in, b.data(), X.data(), ldx, z.data(), ldz, n);
        erl2d::nn::affine_columns_scalar(W.data(), out, in, b.data(), X.data(), ldx, r.data(), ldz, n);
        for (std::size_t i = 0; i < z.size(); ++i, ++total) bad += !same_bits(z[i], r[i]);
      }
  INFO(bad << " of " << total << " coefficients differ");
  CHECK(bad == 0);
}

TEST_CASE("a sample's output does not depend on its batch", "[nn][affine]") {
  erl2d::Stream rng(12, erl2d::Purpose::kTest);
  const int out = 13, in = 23, n = 9;
  const auto W = randoms(rng, out * in);
  const auto b = randoms(rng, out);
  const auto X = randoms(rng, in * n);
  std::vector<float> batch(out * n);
  erl2d::nn::affine_columns(W.data(), out, in, b.data(), X.data(), in, batch.data(), out, n);
  for (int j = 0; j < n; ++j) {
    std::vector<float> one(out);
    erl2d::nn::affine_columns(W.data(), out, in, b.data(), X.data() + j * in, in, one.data(), out, 1);
    for (int i = 0; i < out; ++i) CHECK(same_bits(one[i], batch[j * out + i]));
  }
}
