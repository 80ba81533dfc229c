#pragma once
// The complete state of one individual's learner: everything the next episode reads. A plain
// value type (== compares every bit of it) that snapshots serialise member by member, tagged
// with the algorithm that made it. The named members are what every erl2d learner has: a
// policy network (PPO's Gaussian actor and critic; another algorithm may leave the critic and
// log_std empty), its Adam state, the normalisers and two streams. Whatever else an algorithm
// keeps goes in `parts`, named arrays of doubles that io stores without knowing them, so a
// learner of another shape is added without changing io (docs/snapshots.md, "Learner parts").
#include <cstdint>
#include <string>
#include <vector>

#include "core/rng.h"
#include "nn/adam.h"
#include "nn/policy_params.h"
#include "rl/running_stats.h"

namespace erl2d::rl {

// One array of an algorithm's own state (a double holds every float and every integer below
// 2^53 exactly). Its name is the algorithm's business: lower-case letters, digits and '_'.
struct LearnerPart {
  std::string name;            // e.g. "iteration_returns"
  std::vector<double> values;  // any length, up to io's stated limits (io/snapshot_limits.h)
};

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
  std::vector<LearnerPart> parts;            // the algorithm's other state, in its own order; PPO has none
};

// The part called `name`, or null.
const LearnerPart* find_part(const LearnerState& s, const std::string& name);

bool operator==(const LearnerState& a, const LearnerState& b);

// Hash of every bit of the state (the learner hash printed by `erl2d train`); the parts enter
// it only when there are any, so a PPO state hashes as before they existed.
std::uint64_t hash_learner_state(const LearnerState& s);

}  // namespace erl2d::rl
