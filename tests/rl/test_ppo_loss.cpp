// The PPO loss gradient against central finite differences of the same float loss.
//
// Tolerance: the loss is computed in float (forward passes) and summed in double; a float
// forward has relative rounding ~6e-8, so with step h = 2e-3 the difference quotient carries
// an error of about |L| * 6e-8 / h ~ 3e-5 absolute, and truncation O(h^2 |L'''|) is smaller.
// Components are compared with |fd - g| <= 2e-3 * max(|g|, 0.05): a wrong sign, a missing
// term or a factor of 2 anywhere fails by orders of magnitude more.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "nn/diag_gaussian.h"
#include "nn/gaussian_policy.h"
#include "rl/ppo_loss.h"

using namespace erl2d;

TEST_CASE("PPO loss gradient matches finite differences", "[rl][ppo][gradcheck]") {
  const int obs_dim = 5, act_dim = 3, b = 16;
  Stream init(1, Purpose::kTest, {1});
  nn::PolicyDef def;
  def.hidden = {8, 8};
  def.actor_head_gain = 1.0;  // a larger head than PPO's 0.01 so the actor's gradient is not tiny
  nn::GaussianPolicy policy(obs_dim, act_dim, init, def);
  for (int i = 0; i < act_dim; ++i) policy.params().log_std[i] = -0.3f + 0.2f * i;

  Stream data(2, Purpose::kTest);
  nn::MatrixT<float> obs(obs_dim, b), actions(act_dim, b);
  for (int j = 0; j < b; ++j)
    for (int i = 0; i < obs_dim; ++i) obs(i, j) = static_cast<float>(data.normal());
  nn::PolicyWorkspace ws = policy.make_workspace(b);
  const auto mu = policy.mean_batch(obs, ws);
  for (int j = 0; j < b; ++j)
    for (int i = 0; i < act_dim; ++i) actions(i, j) = mu(i, j) + static_cast<float>(data.normal() * 0.7);
  std::vector<float> logp(b), old_logp(b), adv(b), ret(b);
  nn::gaussian_log_prob_columns(policy.mean_batch(obs, ws), nn::flat(policy.params().log_std), actions, logp);
  // Old log-probs put half the ratios well inside the clip range and half well outside, so no
  // finite-difference step crosses a kink of the clipped objective.
  for (int j = 0; j < b; ++j) {
    const double shift = (j % 2 == 0) ? 0.05 * ((j % 4) - 1) : ((j % 4 == 1) ? 0.6 : -0.6);
    old_logp[j] = logp[j] - static_cast<float>(shift);
    adv[j] = static_cast<float>(data.normal());
    ret[j] = static_cast<float>(data.normal() * 2);
  }
  rl::PpoParams params;
  params.entropy_coef = 0.01f;  // exercise the entropy term too
  const rl::Minibatch mb{obs, actions, old_logp, adv, ret};
  rl::LossScratch scratch;
  nn::PolicyGradients grads = policy.zero_gradients();
  const rl::LossParts base = rl::ppo_loss(policy, ws, mb, params, scratch, &grads);
  CHECK(base.clipped == b / 2);

  // Flatten parameters and gradients in for_each_tensor order.
  std::vector<float*> p;
  std::vector<float> g;
  nn::for_each_tensor(
      [&](auto pt, auto gt) {
        for (std::size_t i = 0; i < pt.size(); ++i) {
          p.push_back(&pt[i]);
          g.push_back(gt[i]);
        }
      },
      policy.params(), grads);
  const float h = 2e-3f;
  int checked = 0, large = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const float saved = *p[k];
    *p[k] = saved + h;
    const double lp = rl::ppo_loss(policy, ws, mb, params, scratch, nullptr).total;
    *p[k] = saved - h;
    const double lm = rl::ppo_loss(policy, ws, mb, params, scratch, nullptr).total;
    *p[k] = saved;
    const double fd = (lp - lm) / (2.0 * h);
    INFO("parameter " << k << ": analytic " << g[k] << ", finite difference " << fd);
    REQUIRE(std::abs(fd - g[k]) <= 2e-3 * std::max(std::abs(static_cast<double>(g[k])), 0.05));
    ++checked;
    large += std::abs(g[k]) > 0.05 ? 1 : 0;
  }
  CHECK(checked == static_cast<int>(p.size()));
  CHECK(large > 20);  // the check is not vacuous
}
