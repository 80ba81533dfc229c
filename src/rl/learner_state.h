#pragma once
// The complete state of one individual's learner: everything the next episode reads. A plain
// value type (== compares every bit of it) that snapshots serialise member by member, tagged
// with the algorithm that made it. Its parts (a Gaussian MLP policy and critic, Adam, the
// normalisers, two streams) are PPO's; an algorithm whose state has other parts extends it.
#include <cstdint>
#include <string>

#include "core/rng.h"
#include "nn/adam.h"
#include "nn/policy_params.h"
#include "rl/running_stats.h"

namespace erl2d::rl {

struct LearnerState {
  std::string algorithm = "ppo";             // the learner that made it, by its registry name (exp/learner_registry.h);
                                             // in no hash: the config, whose hash every result carries, names it
  int obs_dim = 0;                           // observation width the learner was made for
  int act_dim = 0;                           // action width
  nn::PolicyParams policy;                   // actor and critic weights and biases, log_std
  nn::AdamState<nn::PolicyParams> adam;      // Adam moments, step count, beta powers
  RunningStats obs_stats;                    // observation normaliser
  RunningStats return_stats;                 // reward scaler: statistics of the discounted return
  double discounted_return = 0;              // reward scaler: running return of the current episode
  StreamState action_stream;                 // Gaussian action sampling (Purpose::kPolicySample)
  StreamState minibatch_stream;              // minibatch permutations (Purpose::kMinibatch)
  std::uint64_t episodes = 0;                // completed episodes (= PPO updates)
};

bool operator==(const LearnerState& a, const LearnerState& b);

// Hash of every bit of the state (the learner hash printed by `erl2d train`).
std::uint64_t hash_learner_state(const LearnerState& s);

}  // namespace erl2d::rl
