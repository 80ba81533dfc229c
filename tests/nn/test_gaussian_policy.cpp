#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/det_math.h"
#include "core/hash.h"
#include "core/rng.h"
#include "nn/adam.h"
#include "nn/diag_gaussian.h"
#include "nn/gaussian_policy.h"
#include "nn/grad_clip.h"
#include "nn/nn_test_support.h"
#include "support/same_bits.h"

using erl2d::Purpose;
using erl2d::Stream;
using erl2d::nn::GaussianPolicy;
using erl2d::nn::MatrixT;
namespace nn = erl2d::nn;

namespace {

using erl2d::test::same_bits;

GaussianPolicy make(std::uint64_t seed, std::uint64_t individual, int obs = 24, int act = 8) {
  Stream init(seed, Purpose::kPolicyInit, {0, individual});
  return GaussianPolicy(obs, act, init);
}

using erl2d::nn_test::random_matrix;

// A few PPO-shaped updates on fixed data (stand-in losses: advantage-weighted log-prob and a
// squared value error), to check that whole updates are deterministic.
void train_policy(GaussianPolicy& policy, int steps) {
  Stream data(5, Purpose::kTest, {7});
  const int obs = policy.obs_dim(), act = policy.act_dim(), batch = 64;
  auto ws = policy.make_workspace(batch);
  auto grads = policy.zero_gradients();
  auto adam = nn::make_adam_state(policy.params());
  std::vector<float> lp(batch), dlp(batch);
  MatrixT<float> d_mu, d_v(1, batch);
  for (int s = 0; s < steps; ++s) {
    const MatrixT<float> x = random_matrix(data, obs, batch), a = random_matrix(data, act, batch);
    const auto mu = policy.mean_batch(x, ws);
    const auto v = policy.value_batch(x, ws);
    const auto log_std = nn::flat(std::as_const(policy.params().log_std));
    nn::gaussian_log_prob_columns(mu, log_std, a, lp);
    for (int j = 0; j < batch; ++j) {
      dlp[j] = -static_cast<float>(data.normal()) / batch;
      d_v(0, j) = (v(0, j) - static_cast<float>(data.normal())) / batch;
    }
    nn::gaussian_log_prob_backward_columns(mu, log_std, a, dlp, d_mu, nn::flat(grads.log_std));
    policy.actor_backward(d_mu, ws, grads);
    policy.critic_backward(d_v, ws, grads);
    nn::clip_grad_norm(grads, 0.5);
    nn::adam_step(adam, nn::AdamDef{}, policy.params(), grads);
  }
}

}  // namespace

TEST_CASE("policies from the same stream are identical, from another stream different", "[nn][policy]") {
  const GaussianPolicy a = make(42, 3), b = make(42, 3), c = make(42, 4), d = make(43, 3);
  CHECK(a.hash() == b.hash());
  CHECK(a.hash() != c.hash());
  CHECK(a.hash() != d.hash());
  GaussianPolicy e = make(42, 3);
  e.params().log_std(5) = std::bit_cast<float>(std::bit_cast<std::uint32_t>(0.0f) + 1);  // one bit of log_std
  CHECK(e.hash() != a.hash());
  GaussianPolicy f = make(42, 3);
  f.params().critic.layers[2].bias(0) = -0.0f;  // +0 and -0 hash differently
  CHECK(f.hash() != a.hash());
}

TEST_CASE("policy init follows the PPO reference", "[nn][policy]") {
  Stream init(1, Purpose::kPolicyInit);
  Stream copy = init;
  const GaussianPolicy p(24, 8, init);
  CHECK(p.obs_dim() == 24);
  CHECK(p.act_dim() == 8);
  CHECK(p.actor().sizes() == std::vector<int>{24, 64, 64, 8});
  CHECK(p.critic().sizes() == std::vector<int>{24, 64, 64, 1});
  CHECK(p.params().log_std.isZero(0.0));
  CHECK(p.entropy() == Approx(8 * 1.4189385332046727).epsilon(1e-6));
  // The actor's layers are drawn first, then the critic's, from the one stream.
  nn::MlpParams<float> actor, critic;
  p.actor().init_orthogonal(actor, copy, 1.4142135623730951, 0.01);
  p.critic().init_orthogonal(critic, copy, 1.4142135623730951, 1.0);
  CHECK(copy.state() == init.state());
  for (int l = 0; l < 3; ++l) {
    CHECK(actor.layers[l].weight == p.params().actor.layers[l].weight);
    CHECK(critic.layers[l].weight == p.params().critic.layers[l].weight);
    CHECK(p.params().actor.layers[l].bias.isZero(0.0));
    CHECK(p.params().critic.layers[l].bias.isZero(0.0));
  }
  // Critic head 1x64 with gain 1: a unit row.
  CHECK(p.params().critic.layers[2].weight.cast<double>().norm() == Approx(1.0).epsilon(1e-6));
}

TEST_CASE("act() is mean + exp(log_std) * normal, with its log-prob and value", "[nn][policy]") {
  GaussianPolicy p = make(7, 0, 23, 7);
  for (int i = 0; i < 7; ++i) p.params().log_std(i) = -0.1f * i;
  Stream data(8, Purpose::kTest);
  const MatrixT<float> obs = random_matrix(data, 23, 5);
  auto s = p.make_scratch();
  auto ws = p.make_workspace();
  const MatrixT<float> mu_batch = p.mean_batch(obs, ws);
  const MatrixT<float> v_batch = p.value_batch(obs, ws);
  Stream rng(9, Purpose::kPolicySample, {1});
  for (int j = 0; j < 5; ++j) {
    const std::span<const float> o(obs.col(j).data(), 23);
    Stream copy = rng, before = rng;
    std::vector<float> action(7), mu(7);
    const nn::PolicyStep step = p.act(o, rng, action, s);
    p.mean(o, mu, s);
    for (int i = 0; i < 7; ++i) {
      CHECK(same_bits(mu[i], mu_batch(i, j)));  // rollout and update see the same mean
      CHECK(same_bits(s.mean(i), mu[i]));
      const float expected = mu[i] + erl2d::det::exp(p.params().log_std(i)) * static_cast<float>(copy.normal());
      CHECK(same_bits(action[i], expected));
    }
    CHECK(copy.state() == rng.state());
    CHECK(same_bits(step.log_prob, p.log_prob(mu, action)));
    CHECK(same_bits(step.value, p.value(o, s)));
    CHECK(same_bits(step.value, v_batch(0, j)));  // and the same value
    // The separate calls reproduce act()'s action.
    std::vector<float> resampled(7);
    p.sample(mu, before, resampled);
    for (int i = 0; i < 7; ++i) CHECK(same_bits(resampled[i], action[i]));
    std::vector<float> d_mu(7), d_ls(7);
    p.log_prob_grad(mu, action, d_mu, d_ls);
    CHECK(d_mu[0] == Approx((action[0] - mu[0]) / erl2d::det::exp(2.0f * p.params().log_std(0))));
  }
}

TEST_CASE("training updates are deterministic", "[nn][policy]") {
  GaussianPolicy a = make(11, 0), b = make(11, 0);
  const std::uint64_t h0 = a.hash();
  train_policy(a, 5);
  train_policy(b, 5);
  CHECK(a.hash() != h0);
  CHECK(a.hash() == b.hash());
}

TEST_CASE("policy hashes are pinned (goldens)", "[nn][policy][golden]") {
  // These pin the whole nn numerics: Philox + Box-Muller, Householder QR, the affine kernel,
  // the rational tanh, Eigen's GEMM at fixed blocking, Adam, clipping. They must be the same on every
  // x86-64 machine and may change only with a deliberate, documented change of numerics.
  GaussianPolicy p = make(2024, 1);
  CHECK(erl2d::hex64(p.hash()) == "86fd8c481348d85f");  // after init
  train_policy(p, 3);
  CHECK(erl2d::hex64(p.hash()) == "aa285de783a1bbb9");  // after 3 updates
}
