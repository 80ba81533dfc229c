#include "rl/ppo_learner.h"

#include <stdexcept>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/det_math.h"
#include "core/error.h"
#include "nn/grad_clip.h"
#include "nn/param_hash.h"
#include "nn/zeros_like.h"
#include "rl/gae.h"

namespace erl2d::rl {
namespace {

nn::PolicyDef policy_def(const PpoParams& p) {
  nn::PolicyDef d;
  d.hidden = p.hidden;
  d.log_std_init = p.init_log_std;
  return d;
}

nn::AdamDef adam_def(const PpoParams& p) {
  nn::AdamDef d;
  d.lr = p.learning_rate;
  d.eps = p.adam_eps;
  return d;
}

}  // namespace

PpoLearner::PpoLearner(int obs_dim, int act_dim, int max_steps, const PpoParams& params, LearnerSeeds seeds)
    : params_(params),
      policy_(obs_dim, act_dim, seeds.init, policy_def(params)),
      adam_(nn::make_adam_state(policy_.params())),
      adam_def_(adam_def(params)),
      obs_norm_(obs_dim, params.obs_clip),
      reward_scaler_(params.gamma, params.reward_clip),
      action_rng_(seeds.actions),
      minibatch_rng_(seeds.minibatch),
      buffer_(obs_dim, act_dim, max_steps),
      scratch_(policy_.make_scratch()),
      workspace_(policy_.make_workspace(params.minibatch)),
      grads_(policy_.zero_gradients()),
      norm_obs_(obs_dim),
      action_(act_dim),
      permutation_(max_steps),
      mb_obs_(obs_dim, params.minibatch),
      mb_actions_(act_dim, params.minibatch),
      mb_old_log_probs_(params.minibatch),
      mb_adv_(params.minibatch),
      mb_returns_(params.minibatch) {
  validate(params_);
}

PpoLearner::PpoLearner(const LearnerState& s, int max_steps, const PpoParams& params)
    : PpoLearner(s.obs_dim, s.act_dim, max_steps, params,
                 LearnerSeeds{Stream(0, Purpose::kPolicyInit), Stream(s.action_stream), Stream(s.minibatch_stream)}) {
  if (s.algorithm != kAlgorithm)
    throw std::invalid_argument("rl::PpoLearner: a state made by learner '" + s.algorithm + "', not ppo");
  policy_.params() = s.policy;
  adam_ = s.adam;
  obs_norm_.stats() = s.obs_stats;
  reward_scaler_.stats() = s.return_stats;
  reward_scaler_.set_discounted_return(s.discounted_return);
  episodes_ = s.episodes;
}

LearnerState PpoLearner::state() const {
  LearnerState s;
  s.algorithm = kAlgorithm;
  s.obs_dim = obs_dim();
  s.act_dim = act_dim();
  s.policy = policy_.params();
  s.adam = adam_;
  s.obs_stats = obs_norm_.stats();
  s.return_stats = reward_scaler_.stats();
  s.discounted_return = reward_scaler_.discounted_return();
  s.action_stream = action_rng_.state();
  s.minibatch_stream = minibatch_rng_.state();
  s.episodes = episodes_;
  return s;
}

void PpoLearner::normalize(std::span<const float> obs, bool update) {
  if (params_.normalize_observation) obs_norm_.normalize(obs, norm_obs_, update);
  else std::copy(obs.begin(), obs.end(), norm_obs_.begin());
}

void PpoLearner::begin_episode() {
  buffer_.size = 0;
  buffer_.terminals = 0;
  reward_scaler_.end_episode();
}

std::span<const float> PpoLearner::act(std::span<const float> obs) {
  const int t = buffer_.size;
  if (t >= buffer_.capacity()) throw RuntimeError("PPO learner: episode longer than the rollout buffer");
  normalize(obs, true);
  const nn::PolicyStep step = policy_.act(norm_obs_, action_rng_, action_, scratch_);
  std::copy(norm_obs_.begin(), norm_obs_.end(), buffer_.obs.col(t).data());
  std::copy(action_.begin(), action_.end(), buffer_.actions.col(t).data());
  buffer_.log_probs[t] = step.log_prob;
  buffer_.values[t] = step.value;
  return action_;
}

void PpoLearner::record(float reward) {
  const int t = buffer_.size;
  buffer_.rewards[t] = params_.normalize_reward ? reward_scaler_.scale(reward) : reward;
  buffer_.terminal[t] = 0;
  buffer_.size = t + 1;
}

void PpoLearner::terminate() {
  const int t = buffer_.size - 1;
  if (t < 0) throw RuntimeError("PPO learner: terminate() before any recorded step");
  buffer_.terminal[t] = 1;
  ++buffer_.terminals;
  reward_scaler_.end_episode();
}

std::span<const float> PpoLearner::act_deterministic(std::span<const float> obs) {
  normalize(obs, false);
  policy_.mean(norm_obs_, action_, scratch_);
  return action_;
}

std::span<const float> PpoLearner::act_sampled(std::span<const float> obs, Stream& rng) {
  normalize(obs, false);
  policy_.act(norm_obs_, rng, action_, scratch_);
  return action_;
}

UpdateStats PpoLearner::end_episode(std::span<const float> final_obs) {
  const int n = buffer_.size;
  // A rollout whose last step was terminal has nothing to bootstrap, and its terminal
  // observation is no input the policy will act on: like every terminal observation inside a
  // rollout (the reset's follows it), it stays out of the observation statistics (SB3's
  // VecNormalize keeps terminal observations out too). Without terminations: the thesis' path.
  const bool ends_terminal = buffer_.terminals > 0 && n > 0 && buffer_.terminal[n - 1] != 0;
  float bootstrap = 0;
  if (!ends_terminal) {
    normalize(final_obs, true);
    bootstrap = policy_.value(norm_obs_, scratch_);
  }
  // Terminal flags only when the rollout has a termination: without, GAE runs its thesis loop.
  const std::span<const std::uint8_t> terminal =
      buffer_.terminals > 0 ? std::span<const std::uint8_t>(buffer_.terminal.data(), n) : std::span<const std::uint8_t>();
  compute_gae(std::span<const float>(buffer_.rewards.data(), n), std::span<const float>(buffer_.values.data(), n),
              bootstrap, params_.gamma, params_.gae_lambda, std::span<float>(buffer_.advantages.data(), n),
              std::span<float>(buffer_.returns.data(), n), terminal);
  const UpdateStats stats = update();
  ++episodes_;
  return stats;
}

UpdateStats PpoLearner::update() {
  const int n = buffer_.size;
  const int mb = params_.minibatch;
  UpdateStats st;
  for (int epoch = 0; epoch < params_.epochs; ++epoch) {
    // Fisher-Yates from the individual's own stream: a permutation of 0..n-1.
    for (int i = 0; i < n; ++i) permutation_[i] = i;
    for (int i = n - 1; i > 0; --i)
      std::swap(permutation_[i], permutation_[minibatch_rng_.below(static_cast<std::uint64_t>(i) + 1)]);
    for (int start = 0; start < n; start += mb) {
      const int b = std::min(mb, n - start);
      // Gather the minibatch columns.
      double adv_mean = 0;
      for (int j = 0; j < b; ++j) {
        const int t = permutation_[start + j];
        mb_obs_.col(j) = buffer_.obs.col(t);
        mb_actions_.col(j) = buffer_.actions.col(t);
        mb_adv_[j] = buffer_.advantages[t];
        mb_old_log_probs_[j] = buffer_.log_probs[t];
        mb_returns_[j] = buffer_.returns[t];
        adv_mean += mb_adv_[j];
      }
      if (params_.normalize_advantage) {
        // torch's (g - g.mean()) / (g.std() + 1e-8) with the unbiased std, in double.
        adv_mean /= b;
        double ss = 0;
        for (int j = 0; j < b; ++j) ss += (mb_adv_[j] - adv_mean) * (mb_adv_[j] - adv_mean);
        const double sd = b > 1 ? std::sqrt(ss / (b - 1)) : 0.0;
        for (int j = 0; j < b; ++j) mb_adv_[j] = static_cast<float>((mb_adv_[j] - adv_mean) / (sd + 1e-8));
      }
      const Minibatch batch{mb_obs_.leftCols(b), mb_actions_.leftCols(b),
                            std::span<const float>(mb_old_log_probs_.data(), b),
                            std::span<const float>(mb_adv_.data(), b), std::span<const float>(mb_returns_.data(), b)};
      const LossParts loss = ppo_loss(policy_, workspace_, batch, params_, loss_scratch_, &grads_);
      const double norm = nn::clip_grad_norm(grads_, params_.max_grad_norm);
      if (!std::isfinite(norm)) {  // exploding or NaN gradients: stop before they reach the weights
        st.fault = fmt::format("learning: the gradient norm is {} in epoch {} minibatch {} of the PPO update "
                               "(policy loss {}, value loss {})",
                               norm, epoch + 1, start / mb + 1, loss.policy, loss.value);
        return st;
      }
      st.grad_norm += norm;
      nn::adam_step(adam_, adam_def_, policy_.params(), grads_);

      st.policy_loss += loss.policy;
      st.value_loss += loss.value;
      st.approx_kl += loss.approx_kl;
      st.clip_fraction += static_cast<double>(loss.clipped) / b;
      ++st.minibatches;
    }
  }
  if (st.minibatches > 0) {
    const double k = 1.0 / st.minibatches;
    st.policy_loss *= k;
    st.value_loss *= k;
    st.approx_kl *= k;
    st.clip_fraction *= k;
    st.grad_norm *= k;
  }
  st.entropy = policy_.entropy();  // state-independent: the same for every sample
  bool finite = true;
  nn::for_each_tensor(
      [&finite](auto t) {
        for (const float w : t) finite = finite && std::isfinite(w);
      },
      policy_.params());
  if (!finite) st.fault = "learning: a policy or value weight is not finite after the PPO update";
  return st;
}

}  // namespace erl2d::rl
