#pragma once
// PPO on one body: collects an episode step by step, then updates the policy (one update per
// episode, docs/ppo.md's reference). The environment loop lives with the caller (exp), so
// rl depends on nn and core only:
//
//   env.Reset(rng); learner.begin_episode();
//   while (!done) { a = learner.act(env.observation()); r = env.Step(a); learner.record(r.reward); }
//   stats = learner.end_episode(env.observation());
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "nn/gaussian_policy.h"
#include "rl/learner_state.h"
#include "rl/ppo_loss.h"
#include "rl/ppo_params.h"
#include "rl/rollout_buffer.h"
#include "rl/running_stats.h"

namespace erl2d::rl {

// Streams of a fresh learner, keyed by the caller (trial seed, individual ...).
struct LearnerSeeds {
  Stream init;       // weight initialisation (Purpose::kPolicyInit)
  Stream actions;    // action sampling (Purpose::kPolicySample)
  Stream minibatch;  // minibatch permutations (Purpose::kMinibatch)
};

// What one update did (averages over its minibatches, in order).
struct UpdateStats {
  double policy_loss = 0;   // clipped surrogate loss
  double value_loss = 0;    // 0.5 * mean squared error of the value
  double entropy = 0;       // policy entropy
  double approx_kl = 0;     // mean of (ratio - 1) - log ratio
  double clip_fraction = 0; // fraction of samples whose ratio was clipped
  double grad_norm = 0;     // global gradient norm before clipping
  int minibatches = 0;      // gradient steps taken
  std::string fault;        // non-empty: a NaN or infinity arose (what and where); the learner is then unusable
};

class PpoLearner {
 public:
  // A freshly initialised learner sized to the body (obs_dim, act_dim), for episodes of at
  // most `max_steps` steps.
  PpoLearner(int obs_dim, int act_dim, int max_steps, const PpoParams& params, LearnerSeeds seeds);
  // A learner continuing from a saved state.
  PpoLearner(const LearnerState& state, int max_steps, const PpoParams& params);

  int obs_dim() const { return policy_.obs_dim(); }
  int act_dim() const { return policy_.act_dim(); }

  void begin_episode();
  // Normalises obs (updating the running statistics), samples the action (raw; the environment clips), records the step.
  std::span<const float> act(std::span<const float> obs);
  // The reward of the last act()'s step (scaled and recorded).
  void record(float reward);
  // Bootstraps from the observation after the last step (time-limit truncation), computes
  // GAE and runs the PPO update.
  UpdateStats end_episode(std::span<const float> final_obs);

  // The deterministic action (the Gaussian mean) for evaluation and replays; no recording,
  // no normaliser update.
  std::span<const float> act_deterministic(std::span<const float> obs);

  std::uint64_t episodes() const { return episodes_; }  // completed episodes (updates)
  LearnerState state() const;
  std::uint64_t hash() const { return hash_learner_state(state()); }
  const nn::GaussianPolicy& policy() const { return policy_; }

 private:
  void normalize(std::span<const float> obs, bool update);
  UpdateStats update();

  PpoParams params_;
  nn::GaussianPolicy policy_;
  nn::AdamState<nn::PolicyParams> adam_;
  nn::AdamDef adam_def_;
  ObsNormalizer obs_norm_;
  RewardScaler reward_scaler_;
  Stream action_rng_;
  Stream minibatch_rng_;
  std::uint64_t episodes_ = 0;

  // Buffers, allocated once.
  RolloutBuffer buffer_;
  nn::PolicyScratch scratch_;
  nn::PolicyWorkspace workspace_;
  nn::PolicyGradients grads_;
  std::vector<float> norm_obs_;       // obs_dim: the current normalised observation
  std::vector<float> action_;         // act_dim: the current action
  std::vector<int> permutation_;      // capacity: minibatch order
  nn::MatrixT<float> mb_obs_, mb_actions_;        // obs_dim / act_dim x minibatch: gathered columns
  std::vector<float> mb_old_log_probs_, mb_adv_, mb_returns_;  // minibatch: gathered samples
  LossScratch loss_scratch_;
};

}  // namespace erl2d::rl
