#pragma once
// Speed of the real PPO learner (rl::PpoLearner) on the baseline body's shapes: rollout-step
// inference and the per-episode update, with synthetic observations so that only the learner
// is timed.
#include "rl/ppo_params.h"

namespace erl2d::exp {

struct PpoBenchmark {
  int obs_dim = 0, act_dim = 0;       // network shapes measured
  int steps = 0;                      // samples per episode
  int repetitions = 0;                // timed episodes (best one reported)
  double infer_steps_per_s = 0;       // act(): normalise, actor mean, sample, log-prob, critic value, record
  double update_samples_per_s = 0;    // end_episode(): GAE + epochs x steps sample-gradients with Adam
  double update_s_per_episode = 0;    // seconds of one update
};

PpoBenchmark benchmark_ppo(int obs_dim, int act_dim, int steps, const rl::PpoParams& params, int repetitions);

}  // namespace erl2d::exp
