#pragma once
// One episode of experience, preallocated for the episode length so a rollout allocates
// nothing. Column t holds step t (one sample per column, as the nn minibatch layout).
#include <cstdint>
#include <vector>

#include "nn/tensor.h"

namespace erl2d::rl {

struct RolloutBuffer {
  nn::MatrixT<float> obs;        // obs_dim x capacity: normalised observations the policy saw
  nn::MatrixT<float> actions;    // act_dim x capacity: raw (unclipped) sampled actions
  std::vector<float> log_probs;  // log density of each action when it was sampled
  std::vector<float> values;     // V(obs_t) when it was sampled
  std::vector<float> rewards;    // scaled rewards
  std::vector<float> advantages; // GAE advantages (after the episode)
  std::vector<float> returns;    // advantages + values: the critic's targets
  std::vector<std::uint8_t> terminal;  // 1 where the step ended an episode by termination (health rules)
  int size = 0;                  // steps recorded so far
  int terminals = 0;             // terminal steps recorded so far

  RolloutBuffer(int obs_dim, int act_dim, int capacity)
      : obs(obs_dim, capacity), actions(act_dim, capacity), log_probs(capacity), values(capacity),
        rewards(capacity), advantages(capacity), returns(capacity), terminal(capacity) {}
  int capacity() const { return static_cast<int>(obs.cols()); }
};

}  // namespace erl2d::rl
