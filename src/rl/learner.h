#pragma once
// A body's controller that learns from its episodes: the interface every algorithm implements
// (PpoLearner is the one today). The environment loop lives with the caller (exp), so a learner
// sees observations, actions and rewards only:
//
//   env.Reset(rng); learner.begin_episode();
//   for (each of the rollout's steps) {
//     a = learner.act(env.observation()); r = env.Step(a); learner.record(r.reward);
//     if (r.terminated) { learner.terminate(); env.Reset(rng); }  // health rules only
//   }
//   stats = learner.end_episode(env.observation());
//
// A rollout is one "episode" of the learner's life (its episodes() count, its one update); with
// a health rule it may hold several of the environment's episodes, each ended by termination
// but the last, which the rollout's end cuts (bootstrapped, a truncation).
//
// Its whole state is a LearnerState (snapshots store it; `state()` and a constructor from it
// round-trip every bit). An algorithm is added in its own files, with its factory in exp's
// learner plug-ins (exp/learners/, one line in exp/learners/plugins.def), which config key
// experiment.learner names.
#include <cstdint>
#include <span>
#include <string>

#include "core/rng.h"
#include "rl/learner_state.h"

namespace erl2d::rl {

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

class Learner {
 public:
  virtual ~Learner() = default;

  virtual int obs_dim() const = 0;  // observation width it was made for
  virtual int act_dim() const = 0;  // action width

  virtual void begin_episode() = 0;
  // The action for `obs` (raw: the environment clips), recorded for the update.
  virtual std::span<const float> act(std::span<const float> obs) = 0;
  // The reward of the last act()'s step.
  virtual void record(float reward) = 0;
  // The last record()'s step ended the environment's episode by termination: nothing is
  // bootstrapped past it, and the next act() begins a new episode (after the caller's reset).
  virtual void terminate() = 0;
  // Ends the episode with the observation after its last step and learns from it.
  virtual UpdateStats end_episode(std::span<const float> final_obs) = 0;
  // The deterministic action for evaluation and replays; changes no state.
  virtual std::span<const float> act_deterministic(std::span<const float> obs) = 0;
  // An action drawn as act() draws it, from `rng` instead of the learner's own stream, with the
  // observation statistics frozen: a trained controller put to use (erl2d.Policy). Changes no state.
  virtual std::span<const float> act_sampled(std::span<const float> obs, Stream& rng) = 0;

  virtual std::uint64_t episodes() const = 0;  // completed episodes
  virtual LearnerState state() const = 0;      // everything the next episode reads
  std::uint64_t hash() const { return hash_learner_state(state()); }  // the learner hash of the results files
};

}  // namespace erl2d::rl
