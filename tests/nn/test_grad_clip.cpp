#include <catch2/catch.hpp>

#include "core/rng.h"
#include "nn/gaussian_policy.h"
#include "nn/grad_clip.h"
#include "nn/mlp.h"

using erl2d::nn::MlpParams;

TEST_CASE("clip_grad_norm scales by max_norm / (norm + 1e-6) above the limit", "[nn][clip]") {
  // Two layers 1 -> 1 -> 1: weights 3 and 4, biases 0 and 12: norm sqrt(9 + 16 + 144) = 13.
  MlpParams<float> g = erl2d::nn::Mlp<float>({1, 1, 1}).zero_params();
  g.layers[0].weight(0, 0) = 3;
  g.layers[1].weight(0, 0) = 4;
  g.layers[1].bias(0) = 12;
  const double norm = erl2d::nn::clip_grad_norm(g, 0.5);
  CHECK(norm == 13.0);
  const double c = 0.5 / (13.0 + 1e-6);  // 0.038461535503...
  CHECK(g.layers[0].weight(0, 0) == static_cast<float>(c) * 3.0f);
  CHECK(g.layers[1].weight(0, 0) == static_cast<float>(c) * 4.0f);
  CHECK(g.layers[1].bias(0) == static_cast<float>(c) * 12.0f);
  CHECK(g.layers[0].bias(0) == 0.0f);
  // After clipping the norm is max_norm (up to the 1e-6 and float rounding).
  MlpParams<float> again = g;
  CHECK(erl2d::nn::clip_grad_norm(again, 1e9) == Approx(0.5).epsilon(1e-6));
}

TEST_CASE("clip_grad_norm leaves small gradients untouched", "[nn][clip]") {
  MlpParams<double> g = erl2d::nn::Mlp<double>({2, 3}).zero_params();
  g.layers[0].weight.setConstant(0.1);  // 6 coefficients: sum of squares 0.06
  g.layers[0].bias << 0.2, -0.1, 0.05;  // + 0.0525
  const MlpParams<double> before = g;
  const double norm = erl2d::nn::clip_grad_norm(g, 0.5);
  CHECK(norm == Approx(std::sqrt(0.06 + 0.0525)).epsilon(1e-15));
  CHECK(g.layers[0].weight == before.layers[0].weight);
  CHECK(g.layers[0].bias == before.layers[0].bias);
}

TEST_CASE("the policy's gradient norm covers actor, log_std and critic", "[nn][clip]") {
  erl2d::Stream init(1, erl2d::Purpose::kPolicyInit);
  const erl2d::nn::GaussianPolicy policy(4, 2, init, {{3}});
  erl2d::nn::PolicyGradients g = policy.zero_gradients();
  g.actor.layers[1].bias(1) = 2;
  g.log_std(0) = 3;
  g.critic.layers[0].weight(2, 3) = 6;
  CHECK(erl2d::nn::clip_grad_norm(g, 100.0) == 7.0);
  CHECK(g.log_std(0) == 3.0f);
}
