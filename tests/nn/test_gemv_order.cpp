// nn/gemv_order.h: the two GEMV-shaped products of Mlp<float>::backward give Eigen's bits (the
// x86-64 SSE2 build's, which the goldens pin) on every shape of the paths where Eigen takes them;
// and a plain sequential sum would not, so the comparison cannot pass by accident.
#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <vector>

#include "core/rng.h"
#include "nn/gemv_order.h"
#include "nn/tensor.h"
#include "nn/nn_test_support.h"
#include "support/same_bits.h"

namespace {

using erl2d::Purpose;
using erl2d::Stream;
namespace nn = erl2d::nn;

using erl2d::nn_test::random_matrix;

using erl2d::test::same_bits;

}  // namespace

TEST_CASE("gemv_row_of_outer gives Eigen's d * a^T for a 1-row d", "[nn][gemv_order]") {
  Stream rng(11, Purpose::kTest);
  int checked = 0, sequential_differs = 0;
  for (int in : {2, 3, 7, 17, 18, 19, 33, 64, 65, 130}) {
    for (int batch : {1, 2, 5, 16, 17, 63, 64, 127, 128, 129, 200, 300}) {
      if (!nn::gemv_row_path(1, in, batch)) continue;
      const nn::MatrixT<float> a = random_matrix(rng, in, batch), d = random_matrix(rng, 1, batch);
      nn::MatrixT<float> eigen(1, in);
      eigen.noalias() = d * a.transpose();
      std::vector<float> mine(in), seq(in);
      nn::gemv_row_of_outer(a.data(), in, in, batch, d.data(), mine.data());
      INFO("in " << in << ", batch " << batch);
      CHECK(same_bits(mine.data(), eigen.data(), in));
      for (int j = 0; j < in; ++j) {
        float acc = 0.0f;
        for (int k = 0; k < batch; ++k) acc += a(j, k) * d(0, k);
        seq[j] = acc;
      }
      sequential_differs += !same_bits(seq.data(), eigen.data(), in);
      ++checked;
    }
  }
  CHECK(checked > 60);
  CHECK(sequential_differs > 0);  // blocks of 16 from batch 128 on: not one plain sum
}

TEST_CASE("gemv_transposed gives Eigen's W^T d for one sample", "[nn][gemv_order]") {
  Stream rng(12, Purpose::kTest);
  int checked = 0, sequential_differs = 0;
  for (int in : {2, 3, 7, 8, 9, 16, 31, 64, 65}) {
    for (int out : {1, 2, 3, 4, 5, 7, 8, 11, 16, 17, 63, 64, 65}) {
      if (!nn::gemv_column_path(in, 1, out)) continue;
      const nn::MatrixT<float> w = random_matrix(rng, out, in), d = random_matrix(rng, out, 1);
      nn::MatrixT<float> eigen(in, 1);
      eigen.noalias() = w.transpose() * d;
      std::vector<float> mine(in), seq(in);
      nn::gemv_transposed(w.data(), out, in, out, d.data(), mine.data());
      INFO("in " << in << ", out " << out);
      CHECK(same_bits(mine.data(), eigen.data(), in));
      for (int i = 0; i < in; ++i) {
        float acc = 0.0f;
        for (int j = 0; j < out; ++j) acc += w(j, i) * d(j, 0);
        seq[i] = acc;
      }
      sequential_differs += !same_bits(seq.data(), eigen.data(), in);
      ++checked;
    }
  }
  CHECK(checked > 60);
  CHECK(sequential_differs > 0);  // four lanes and SSE2's horizontal sum: not one plain sum
}
