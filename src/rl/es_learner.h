#pragma once
// OpenAI-ES on one body (Salimans, Ho, Chen, Sidor and Sutskever 2017, "Evolution Strategies as
// a Scalable Alternative to Reinforcement Learning"), registered as "es" (docs/es.md): the
// controller's weights are searched directly, with antithetic Gaussian perturbations, centred
// ranks and Adam, instead of a policy gradient. rl/learner.h's interface, one rollout per
// learner episode:
//
//   an iteration is es.pairs antithetic pairs of rollouts, theta + sigma eps_i then
//   theta - sigma eps_i for i = 0 .. pairs-1, and (es.evaluate_mean) one rollout of theta
//   itself, last; after its last rollout the update:
//     F_j = rank_j / (n - 1) - 1/2 over the n = 2 x es.pairs perturbed returns (ties: lower index first)
//     g = sum_i (F_{+i} - F_{-i}) eps_i / n               (summed over i in order, in double)
//     Adam step on -g + weight_decay * theta              (it minimises: ascent on g)
//   eps_i of update t is the stream Stream(noise key).split(t).split(i): fill_normals
//   (core/normal_fill.h: Box-Muller, both values of each pair of uniforms), one standard normal per
//   weight in the tensor order of nn::for_each_tensor (the actor's layers, weights before biases).
//
// A rollout's return is the sum of its rewards, every environment episode inside it (with a
// health rule) included. Actions are the network's output, deterministic: ES explores in weight
// space, so act_sampled acts as act_deterministic. Observations are normalised by the statistics
// as they stood at the iteration's start (LearnerState::obs_stats), so every rollout of an
// iteration sees the same normaliser; the running statistics of every observation are taken up
// at the update.
//
// State (rl::LearnerState): policy.actor = theta (log_std and critic empty), adam, obs_stats = the
// iteration's normaliser, action_stream = the noise key (never advanced), minibatch_stream
// unused, episodes; parts "running_obs_mean", "running_obs_var", "running_obs_count" and
// "iteration_returns" (this iteration's returns so far: fewer than its rollouts).
#include <cstdint>
#include <optional>
#include <utility>
#include <span>
#include <vector>

#include "nn/adam.h"
#include "nn/mlp.h"
#include "nn/policy_params.h"
#include "rl/es_params.h"
#include "rl/learner.h"
#include "rl/learner_state.h"
#include "rl/ppo_learner.h"
#include "rl/running_stats.h"

namespace erl2d::rl {

// The ES gradient step (the update above) on theta, given every pair's noise and the
// perturbed returns (returns[2i] of theta + sigma eps_i, returns[2i+1] of theta - sigma eps_i).
// Returns the norm of g. Also what `erl2d bench` times against the PyTorch anchor.
double es_update(nn::PolicyParams& theta, nn::AdamState<nn::PolicyParams>& adam, const nn::AdamDef& def,
                 double weight_decay, std::span<const std::vector<float>> noise, std::span<const double> returns);

// eps of pair `pair` of update `update`: one standard normal (as float, fill_normals) per weight
// of `shape`, in for_each_tensor order.
void es_noise(const StreamState& key, std::uint64_t update, std::uint64_t pair, const nn::PolicyParams& shape,
              std::vector<float>& out);

class EsLearner final : public Learner {
 public:
  static constexpr const char* kAlgorithm = "es";  // its registry name, in every state it writes

  // A fresh learner sized to the body: weights from seeds.init as PPO's actor is initialised
  // (orthogonal, gain sqrt 2, head 0.01), the noise key seeds.actions.
  EsLearner(int obs_dim, int act_dim, const EsParams& params, LearnerSeeds seeds);
  // A learner continuing from a saved state; InputError when the state is not an ES state of
  // these params (its parts, its network's widths).
  EsLearner(const LearnerState& state, const EsParams& params);

  int obs_dim() const override { return net_.in_dim(); }
  int act_dim() const override { return net_.out_dim(); }
  int rollouts_per_iteration() const;

  void begin_episode() override;
  std::span<const float> act(std::span<const float> obs) override;
  void record(float reward) override;
  void terminate() override {}  // the rollout's return goes on: the sum of all its rewards
  UpdateStats end_episode(std::span<const float> final_obs) override;
  std::span<const float> act_deterministic(std::span<const float> obs) override;
  std::span<const float> act_sampled(std::span<const float> obs, Stream& rng) override;

  std::uint64_t episodes() const override { return episodes_; }
  LearnerState state() const override;

 private:
  void normalize(std::span<const float> obs);
  UpdateStats update();

  EsParams params_;
  nn::Mlp<float> net_;
  nn::PolicyParams theta_;                 // actor = the mean weights; log_std, critic empty
  nn::AdamState<nn::PolicyParams> adam_;
  nn::AdamDef adam_def_;
  ObsNormalizer normalizer_;               // the iteration's (obs_stats)
  RunningStats running_;                   // every observation so far
  StreamState noise_key_;
  StreamState unused_minibatch_;
  std::vector<double> returns_;            // this iteration's rollouts so far
  std::uint64_t episodes_ = 0;

  double episode_return_ = 0;              // the current rollout's
  nn::MlpParams<float> current_;           // the current rollout's weights
  nn::MlpScratch<float> scratch_;
  std::vector<float> noise_;               // one pair's eps
  std::optional<std::pair<std::uint64_t, std::uint64_t>> noise_of_;  // the (update, pair) noise_ holds
  std::vector<float> norm_obs_, action_;
};

}  // namespace erl2d::rl
