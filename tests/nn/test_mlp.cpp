#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/rng.h"
#include "nn/mlp.h"
#include "nn/nn_test_support.h"
#include "support/same_bits.h"

using erl2d::Purpose;
using erl2d::Stream;
using erl2d::nn::MatrixT;
using erl2d::nn::Mlp;
using erl2d::nn::MlpParams;
using erl2d::nn::VectorT;

namespace {

using erl2d::nn_test::random_matrix;

// Orthogonal weights plus nonzero biases, so every gradient path is exercised.
template <class T>
MlpParams<T> random_params(const Mlp<T>& mlp, Stream& rng) {
  MlpParams<T> p;
  mlp.init_orthogonal(p, rng, 1.4142135623730951, 1.0);
  for (auto& layer : p.layers) layer.bias = random_matrix<T>(rng, static_cast<int>(layer.bias.size()), 1, 0.3);
  return p;
}

// L = sum_ij c_ij * y_ij, so dL/dy = c.
double loss(const Mlp<double>& mlp, const MlpParams<double>& p, const MatrixT<double>& x, const MatrixT<double>& c) {
  auto ws = mlp.make_workspace(static_cast<int>(x.cols()));
  return (mlp.forward(p, x, ws).array() * c.array()).sum();
}

// Relative error |a - n| / max(|a|, |n|); pairs with both magnitudes below 1e-7 are compared
// absolutely instead (|a - n| < 1e-9), where the relative error is dominated by round-off.
bool close(double analytic, double numeric, double* worst) {
  const double scale = std::max(std::abs(analytic), std::abs(numeric));
  const double err = std::abs(analytic - numeric);
  if (scale < 1e-7) return err < 1e-9;
  *worst = std::max(*worst, err / scale);
  return err / scale < 1e-4;
}

using erl2d::test::same_bits;

}  // namespace

TEST_CASE("MLP backward matches central finite differences in double", "[nn][mlp]") {
  // Tolerance: central differences with h = 1e-6 in double have truncation error ~h^2 * f''' ~
  // 1e-12 and round-off ~eps * |L| / h ~ 1e-10; a relative error below 1e-4 (seen: 2.5e-8)
  // leaves room for both while any wrong term (a missing tanh', a transposed product) is O(1).
  Stream rng(3, Purpose::kTest, {1});
  const Mlp<double> mlp({5, 7, 6, 3});
  MlpParams<double> p = random_params(mlp, rng);
  const MatrixT<double> x = random_matrix<double>(rng, 5, 4);
  const MatrixT<double> c = random_matrix<double>(rng, 3, 4);

  auto ws = mlp.make_workspace(4);
  mlp.forward(p, x, ws);
  MlpParams<double> g = mlp.zero_params();
  MatrixT<double> dx;
  mlp.backward(p, c, ws, g, &dx);

  const double h = 1e-6;
  double worst = 0;
  int checked = 0;
  for (std::size_t l = 0; l < p.layers.size(); ++l) {
    for (Eigen::Index k = 0; k < p.layers[l].weight.size(); ++k) {
      double& w = p.layers[l].weight.data()[k];
      const double w0 = w;
      w = w0 + h;
      const double lp = loss(mlp, p, x, c);
      w = w0 - h;
      const double lm = loss(mlp, p, x, c);
      w = w0;
      CHECK(close(g.layers[l].weight.data()[k], (lp - lm) / (2 * h), &worst));
      ++checked;
    }
    for (Eigen::Index k = 0; k < p.layers[l].bias.size(); ++k) {
      double& b = p.layers[l].bias[k];
      const double b0 = b;
      b = b0 + h;
      const double lp = loss(mlp, p, x, c);
      b = b0 - h;
      const double lm = loss(mlp, p, x, c);
      b = b0;
      CHECK(close(g.layers[l].bias[k], (lp - lm) / (2 * h), &worst));
      ++checked;
    }
  }
  MatrixT<double> xp = x;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    xp.data()[k] = x.data()[k] + h;
    const double lp = loss(mlp, p, xp, c);
    xp.data()[k] = x.data()[k] - h;
    const double lm = loss(mlp, p, xp, c);
    xp.data()[k] = x.data()[k];
    CHECK(close(dx.data()[k], (lp - lm) / (2 * h), &worst));
    ++checked;
  }
  INFO("worst relative error " << worst << " over " << checked << " coefficients");
  CHECK(checked == (5 * 7 + 7) + (7 * 6 + 6) + (6 * 3 + 3) + 5 * 4);
  CHECK(worst < 1e-4);
}

TEST_CASE("float MLP forward agrees with the double one", "[nn][mlp]") {
  Stream rng(4, Purpose::kTest);
  const Mlp<double> md({24, 64, 64, 8});
  const Mlp<float> mf({24, 64, 64, 8});
  const MlpParams<double> pd = random_params(md, rng);
  MlpParams<float> pf = mf.zero_params();
  for (std::size_t l = 0; l < pd.layers.size(); ++l) {
    pf.layers[l].weight = pd.layers[l].weight.cast<float>();
    pf.layers[l].bias = pd.layers[l].bias.cast<float>();
  }
  const MatrixT<double> x = random_matrix<double>(rng, 24, 16);
  auto wsd = md.make_workspace();
  auto wsf = mf.make_workspace();
  const MatrixT<double> yd = md.forward(pd, x, wsd);
  const MatrixT<float> yf = mf.forward(pf, x.cast<float>(), wsf);
  CHECK((yf.cast<double>() - yd).cwiseAbs().maxCoeff() < 1e-5);
}

TEST_CASE("single-observation forward equals the batch forward's column bit for bit", "[nn][mlp]") {
  Stream rng(5, Purpose::kTest);
  for (const std::vector<int>& sizes : {std::vector<int>{24, 64, 64, 8}, std::vector<int>{23, 64, 64, 7},
                                        std::vector<int>{23, 64, 64, 1}, std::vector<int>{3, 5, 2}}) {
    const Mlp<float> mlp(sizes);
    const MlpParams<float> p = random_params(mlp, rng);
    auto ws = mlp.make_workspace(8);  // smaller than most batches below: capacity must grow
    auto scratch = mlp.make_scratch();
    for (int batch : {1, 3, 64, 65}) {
      const MatrixT<float> x = random_matrix<float>(rng, sizes.front(), batch);
      const MatrixT<float> y = mlp.forward(p, x, ws);
      std::vector<float> one(sizes.back());
      std::size_t bad = 0;
      for (int j = 0; j < batch; ++j) {
        mlp.forward_one(p, std::span<const float>(x.col(j).data(), sizes.front()), one, scratch);
        for (int i = 0; i < sizes.back(); ++i) bad += !same_bits(one[i], y(i, j));
      }
      INFO("sizes " << sizes.front() << "->" << sizes.back() << ", batch " << batch);
      CHECK(bad == 0);
    }
  }
}

TEST_CASE("results do not depend on workspace history or capacity", "[nn][mlp]") {
  Stream rng(6, Purpose::kTest);
  const Mlp<float> mlp({23, 64, 64, 7});
  const MlpParams<float> p = random_params(mlp, rng);
  const MatrixT<float> x = random_matrix<float>(rng, 23, 56);
  const MatrixT<float> dy = random_matrix<float>(rng, 7, 56);

  auto fresh = mlp.make_workspace(56);
  const MatrixT<float> y0 = mlp.forward(p, x, fresh);
  MlpParams<float> g0 = mlp.zero_params();
  mlp.backward(p, dy, fresh, g0);

  // A bigger workspace that has seen other batches first.
  auto used = mlp.make_workspace(200);
  const MatrixT<float> other = random_matrix<float>(rng, 23, 64);
  mlp.forward(p, other, used);
  MlpParams<float> g1 = mlp.zero_params();
  mlp.backward(p, random_matrix<float>(rng, 7, 64), used, g1);
  const MatrixT<float> y1 = mlp.forward(p, x, used);
  mlp.backward(p, dy, used, g1);

  CHECK(y0 == y1);
  for (std::size_t l = 0; l < g0.layers.size(); ++l) {
    CHECK(g0.layers[l].weight == g1.layers[l].weight);  // Eigen == compares coefficients exactly
    CHECK(g0.layers[l].bias == g1.layers[l].bias);
  }
}

TEST_CASE("MLP shapes and argument checks", "[nn][mlp]") {
  CHECK_THROWS_AS(Mlp<float>({3}), std::invalid_argument);
  CHECK_THROWS_AS(Mlp<float>({3, 0, 2}), std::invalid_argument);
  const Mlp<float> mlp({4, 6, 2});
  CHECK(mlp.in_dim() == 4);
  CHECK(mlp.out_dim() == 2);
  CHECK(mlp.num_layers() == 2);
  const MlpParams<float> p = mlp.zero_params();
  REQUIRE(p.layers.size() == 2);
  CHECK(p.layers[0].weight.rows() == 6);
  CHECK(p.layers[0].weight.cols() == 4);
  CHECK(p.layers[1].bias.size() == 2);
  auto ws = mlp.make_workspace(2);
  CHECK_THROWS_AS(mlp.forward(p, MatrixT<float>::Zero(5, 2), ws), std::invalid_argument);
  MlpParams<float> g = mlp.zero_params();
  CHECK_THROWS_AS(mlp.backward(p, MatrixT<float>::Zero(2, 2), ws, g), std::invalid_argument);  // no forward yet
  mlp.forward(p, MatrixT<float>::Zero(4, 2), ws);
  CHECK_THROWS_AS(mlp.backward(p, MatrixT<float>::Zero(2, 3), ws, g), std::invalid_argument);
  auto scratch = mlp.make_scratch();
  std::vector<float> x(4), y(3);
  CHECK_THROWS_AS(mlp.forward_one(p, x, y, scratch), std::invalid_argument);
}
