#pragma once
// PPO on one body (rl/learner.h's interface, registered as "ppo"): collects an episode step by
// step, then updates the policy (one update per episode, docs/ppo.md's reference).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "nn/gaussian_policy.h"
#include "rl/learner.h"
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

class PpoLearner final : public Learner {
 public:
  static constexpr const char* kAlgorithm = "ppo";  // its registry name, in every state it writes

  // A freshly initialised learner sized to the body (obs_dim, act_dim), for episodes of at
  // most `max_steps` steps.
  PpoLearner(int obs_dim, int act_dim, int max_steps, const PpoParams& params, LearnerSeeds seeds);
  // A learner continuing from a saved state.
  PpoLearner(const LearnerState& state, int max_steps, const PpoParams& params);

  int obs_dim() const override { return policy_.obs_dim(); }
  int act_dim() const override { return policy_.act_dim(); }

  void begin_episode() override;
  // Normalises obs (updating the running statistics), samples the action (raw; the environment clips), records the step.
  std::span<const float> act(std::span<const float> obs) override;
  // The reward of the last act()'s step (scaled and recorded).
  void record(float reward) override;
  // Marks the last recorded step terminal (GAE stops there) and restarts the reward scaler's
  // discounted return, as at an episode's start.
  void terminate() override;
  // Bootstraps from the observation after the last step (time-limit truncation), computes GAE
  // and runs the PPO update. When the last step was terminal, final_obs is not read: no
  // bootstrap, and no update of the observation statistics.
  UpdateStats end_episode(std::span<const float> final_obs) override;

  // The deterministic action (the Gaussian mean) for evaluation and replays; no recording,
  // no normaliser update.
  std::span<const float> act_deterministic(std::span<const float> obs) override;
  std::span<const float> act_sampled(std::span<const float> obs, Stream& rng) override;

  std::uint64_t episodes() const override { return episodes_; }  // completed episodes (updates)
  LearnerState state() const override;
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
