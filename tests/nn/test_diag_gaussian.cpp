#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/det_math.h"
#include "core/rng.h"
#include "nn/diag_gaussian.h"
#include "support/same_bits.h"

using erl2d::Purpose;
using erl2d::Stream;
using erl2d::nn::MatrixT;
namespace nn = erl2d::nn;
namespace det = erl2d::det;

namespace {

using erl2d::test::same_bits;

}  // namespace

TEST_CASE("Gaussian log-prob and entropy match their closed forms", "[nn][gaussian]") {
  // sigma = (1, 2, 0.5): log_std = (0, log 2, -log 2). Per dimension
  // log N(a; mu, sigma) = -0.5 ((a - mu)/sigma)^2 - log sigma - 0.5 log(2 pi).
  const double ln2 = 0.69314718055994530942;
  const std::vector<double> mu{0.5, -1.0, 2.0}, log_std{0.0, ln2, -ln2}, a{1.5, 3.0, 2.25};
  const std::vector<double> sigma{1.0, 2.0, 0.5};
  double expected = 0, expected_entropy = 0;
  for (int i = 0; i < 3; ++i) {
    const double z = (a[i] - mu[i]) / sigma[i];
    expected += -0.5 * z * z - det::log(sigma[i]) - 0.5 * det::log(2 * det::kPi);
    expected_entropy += 0.5 + 0.5 * det::log(2 * det::kPi) + det::log(sigma[i]);
  }
  // Hand values: z = (1, 2, 0.5): -0.5 * (1 + 4 + 0.25) - (0 + ln2 - ln2) - 3 * 0.918938533 = -5.381815599...
  CHECK(expected == Approx(-5.3818155996140182).epsilon(1e-14));
  CHECK(nn::gaussian_log_prob(mu, log_std, a) == Approx(expected).epsilon(1e-14));
  CHECK(nn::gaussian_entropy(log_std) == Approx(expected_entropy).epsilon(1e-14));
  // One standard normal dimension: entropy 0.5 + 0.5 log(2 pi) = 1.4189385332046727.
  CHECK(nn::gaussian_entropy(std::vector<double>{0.0}) == Approx(1.4189385332046727).epsilon(1e-15));

  // Float evaluates the same formula to float precision.
  const std::vector<float> muf{0.5f, -1.0f, 2.0f}, lsf{0.0f, static_cast<float>(ln2), static_cast<float>(-ln2)},
      af{1.5f, 3.0f, 2.25f};
  CHECK(nn::gaussian_log_prob(muf, lsf, af) == Approx(expected).epsilon(1e-6));
  CHECK(nn::gaussian_entropy(lsf) == Approx(expected_entropy).epsilon(1e-6));
}

TEST_CASE("Gaussian log-prob gradients match central finite differences", "[nn][gaussian]") {
  // Same tolerance argument as the MLP check: h = 1e-6 in double, relative error < 1e-6 here
  // (a smooth function of 8 variables, no products of layers).
  Stream rng(21, Purpose::kTest);
  std::vector<double> mu(8), log_std(8), a(8);
  for (int i = 0; i < 8; ++i) {
    mu[i] = rng.normal();
    log_std[i] = 0.5 * rng.normal();
    a[i] = rng.normal();
  }
  std::vector<double> d_mu(8), d_ls(8);
  nn::gaussian_log_prob_grad(mu, log_std, a, d_mu, d_ls);
  const double h = 1e-6;
  for (int i = 0; i < 8; ++i) {
    for (auto [vec, grad] : {std::pair{&mu, d_mu[i]}, std::pair{&log_std, d_ls[i]}}) {
      const double x0 = (*vec)[i];
      (*vec)[i] = x0 + h;
      const double lp = nn::gaussian_log_prob(mu, log_std, a);
      (*vec)[i] = x0 - h;
      const double lm = nn::gaussian_log_prob(mu, log_std, a);
      (*vec)[i] = x0;
      CHECK(grad == Approx((lp - lm) / (2 * h)).epsilon(1e-6).margin(1e-9));
    }
  }
}

TEST_CASE("Gaussian sampling draws mean + exp(log_std) * Stream::normal", "[nn][gaussian]") {
  const std::vector<float> mu{0.25f, -2.0f, 1.0f}, log_std{0.0f, -1.0f, 0.5f};
  Stream rng(22, Purpose::kPolicySample, {3});
  Stream copy = rng;
  std::vector<float> action(3);
  nn::gaussian_sample(mu, log_std, rng, action);
  for (int i = 0; i < 3; ++i) {
    const float expected = mu[i] + det::exp(log_std[i]) * static_cast<float>(copy.normal());
    CHECK(same_bits(action[i], expected));
  }
  CHECK(rng.state() == copy.state());

  // sample_log_prob: the same action and the same log-prob bits as the two separate calls.
  Stream r1(23, Purpose::kPolicySample), r2(23, Purpose::kPolicySample);
  std::vector<float> a1(3), a2(3);
  const float lp1 = nn::gaussian_sample_log_prob(mu, log_std, r1, a1);
  nn::gaussian_sample(mu, log_std, r2, a2);
  const float lp2 = nn::gaussian_log_prob(mu, log_std, a2);
  for (int i = 0; i < 3; ++i) CHECK(same_bits(a1[i], a2[i]));
  CHECK(same_bits(lp1, lp2));

  // Moments over many draws.
  const int n = 20000;
  double sum[3] = {}, sq[3] = {};
  for (int k = 0; k < n; ++k) {
    nn::gaussian_sample(mu, log_std, rng, action);
    for (int i = 0; i < 3; ++i) {
      sum[i] += action[i];
      sq[i] += double(action[i]) * action[i];
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double mean = sum[i] / n, sd = std::sqrt(sq[i] / n - mean * mean), sigma = det::exp(double(log_std[i]));
    CHECK(std::abs(mean - mu[i]) < 4 * sigma / std::sqrt(double(n)));
    CHECK(std::abs(sd / sigma - 1) < 0.03);
  }
}

TEST_CASE("batch log-prob and its backward equal the per-sample functions", "[nn][gaussian]") {
  Stream rng(24, Purpose::kTest);
  const int act = 7, batch = 10;
  MatrixT<float> mu(act, batch), a(act, batch);
  std::vector<float> log_std(act), up(batch);
  for (int i = 0; i < act; ++i) log_std[i] = static_cast<float>(0.3 * rng.normal());
  for (int j = 0; j < batch; ++j) {
    up[j] = static_cast<float>(rng.normal());
    for (int i = 0; i < act; ++i) {
      mu(i, j) = static_cast<float>(rng.normal());
      a(i, j) = static_cast<float>(rng.normal());
    }
  }
  std::vector<float> lp(batch);
  nn::gaussian_log_prob_columns(mu, log_std, a, lp);
  MatrixT<float> d_mu;
  std::vector<float> d_ls(act);
  nn::gaussian_log_prob_backward_columns(mu, log_std, a, up, d_mu, d_ls);
  REQUIRE(d_mu.rows() == act);
  REQUIRE(d_mu.cols() == batch);
  std::vector<double> d_ls_sum(act, 0.0);
  for (int j = 0; j < batch; ++j) {
    const std::span<const float> mj(mu.col(j).data(), act), aj(a.col(j).data(), act);
    CHECK(same_bits(lp[j], nn::gaussian_log_prob(mj, log_std, aj)));
    std::vector<float> gm(act), gs(act);
    nn::gaussian_log_prob_grad(mj, log_std, aj, gm, gs);
    for (int i = 0; i < act; ++i) {
      CHECK(same_bits(d_mu(i, j), up[j] * gm[i]));
      d_ls_sum[i] += double(up[j]) * gs[i];
    }
  }
  for (int i = 0; i < act; ++i) CHECK(d_ls[i] == Approx(d_ls_sum[i]).epsilon(1e-5).margin(1e-6));
}
