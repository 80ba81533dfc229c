#pragma once
// Cost of the environment step against raw b2World::Step on the same world in the same run.
#include "env/walker_env.h"

namespace erl2d::exp {

struct EnvBenchmark {
  int steps = 0;               // steps per timed repetition
  int repetitions = 0;         // timed repetitions of each loop (best one is reported)
  double raw_step_us = 0;      // b2World::Step with the same motor targets, microseconds
  double env_step_us = 0;      // WalkerEnv::Step (actions, physics, torques, reward, observation)
  double env_to_raw_ratio = 0; // env_step_us / raw_step_us; target <= 1.15
  int ground_contacts = 0;     // touching contact points at the end (the work Box2D does)
};

// Both loops replay the same pre-drawn random actions from the same reset, so Box2D does the
// same work in each; the loops alternate and the fastest repetition of each is kept.
EnvBenchmark benchmark_env(const sim::Model& model, const env::EnvParams& params, int steps, int repetitions);

}  // namespace erl2d::exp
