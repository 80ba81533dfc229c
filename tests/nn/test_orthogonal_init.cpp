#include <catch2/catch.hpp>

#include <cmath>
#include <utility>

#include "core/rng.h"
#include "nn/mlp.h"
#include "nn/orthogonal_init.h"

using erl2d::Purpose;
using erl2d::Stream;
using erl2d::nn::MatrixT;

TEST_CASE("orthogonal init: orthonormal columns or rows, scaled by the gain", "[nn][init]") {
  for (auto [rows, cols] : {std::pair{64, 24}, std::pair{64, 64}, std::pair{8, 64}, std::pair{1, 64},
                            std::pair{24, 64}, std::pair{5, 5}, std::pair{7, 1}}) {
    for (double gain : {1.4142135623730951, 0.01, 1.0}) {
      Stream rng(9, Purpose::kPolicyInit, {static_cast<std::uint64_t>(rows), static_cast<std::uint64_t>(cols)});
      MatrixT<float> w(rows, cols);
      erl2d::nn::orthogonal_init(w, rng, gain);
      const Eigen::MatrixXd q = w.cast<double>() / gain;
      const Eigen::MatrixXd gram = rows >= cols ? Eigen::MatrixXd(q.transpose() * q) : Eigen::MatrixXd(q * q.transpose());
      const double err = (gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).cwiseAbs().maxCoeff();
      INFO(rows << " x " << cols << ", gain " << gain << ": max |Q^T Q - I| = " << err);
      CHECK(err < 1e-5);
    }
  }
}

TEST_CASE("orthogonal init follows torch: signs from R's diagonal, rows*cols normals drawn", "[nn][init]") {
  for (auto [rows, cols] : {std::pair{6, 4}, std::pair{3, 7}, std::pair{5, 5}}) {
    Stream rng(10, Purpose::kPolicyInit);
    Stream copy = rng;
    MatrixT<double> w(rows, cols);
    erl2d::nn::orthogonal_init(w, rng, 2.0);
    // The same normals, row-major as torch fills its tensor.
    Eigen::MatrixXd a(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) a(i, j) = copy.normal();
    CHECK(rng.state() == copy.state());  // exactly rows*cols draws
    // Tall orientation A = Q R with Q = the (sign-fixed) init / gain: Q^T A = R has a positive
    // diagonal, and Q^T A is upper triangular.
    const Eigen::MatrixXd q = rows >= cols ? Eigen::MatrixXd(w / 2.0) : Eigen::MatrixXd(w.transpose() / 2.0);
    const Eigen::MatrixXd tall = rows >= cols ? a : Eigen::MatrixXd(a.transpose());
    const Eigen::MatrixXd r = q.transpose() * tall;
    for (Eigen::Index c = 0; c < r.cols(); ++c) {
      CHECK(r(c, c) > 0.0);
      for (Eigen::Index i = c + 1; i < r.rows(); ++i) CHECK(std::abs(r(i, c)) < 1e-12);
    }
  }
}

TEST_CASE("orthogonal init is reproducible from a stream and differs between streams", "[nn][init]") {
  auto draw = [](std::uint64_t seed, std::uint64_t index) {
    Stream rng(seed, Purpose::kPolicyInit, {index});
    MatrixT<float> w(64, 24);
    erl2d::nn::orthogonal_init(w, rng, 1.4142135623730951);
    return w;
  };
  CHECK(draw(1, 2) == draw(1, 2));  // exact coefficient equality
  CHECK(draw(1, 2) != draw(1, 3));
  CHECK(draw(1, 2) != draw(2, 2));
}

TEST_CASE("MLP init: per-layer gains and zero biases", "[nn][init]") {
  const erl2d::nn::Mlp<float> mlp({24, 64, 64, 8});
  erl2d::nn::MlpParams<float> p;
  Stream rng(11, Purpose::kPolicyInit);
  mlp.init_orthogonal(p, rng, 1.4142135623730951, 0.01);
  REQUIRE(p.layers.size() == 3);
  for (const auto& layer : p.layers) CHECK(layer.bias.isZero(0.0));
  // Hidden 64x24: orthonormal columns times sqrt 2 -> each column's norm is sqrt 2.
  CHECK(std::abs(p.layers[0].weight.col(0).cast<double>().norm() - 1.4142135623730951) < 1e-5);
  // Head 8x64: orthonormal rows times 0.01.
  CHECK(std::abs(p.layers[2].weight.row(3).cast<double>().norm() - 0.01) < 1e-7);
}
