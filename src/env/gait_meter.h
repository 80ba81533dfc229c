#pragma once
// Gait measures of one rollout (docs/experiments.md, "Gait measures"): read from the simulated
// state after every step, never changing it, so every other number of a run keeps its bits.
//
//   torso_height    mean over the steps of the torso's height above the ground under it, m
//   torso_contact  fraction of steps after which the torso touches the ground
//   upright         fraction of steps after which the torso is upright (WalkerEnv::upright)
//   falls           steps on which the torso goes from upright to not upright within an episode
//                   (a reset starts upright again)
//   terminations    episodes the health rule ended (env.terminate_when_unhealthy)
#include <limits>

#include "env/walker_env.h"

namespace erl2d::env {

struct GaitMeasures {
  double torso_height = 0;    // m
  double torso_contact = 0;  // fraction of steps, [0, 1]
  double upright = 0;         // fraction of steps, [0, 1]
  int falls = 0;              // count
  int terminations = 0;       // count
};

class GaitMeter {
 public:
  // After each reset of `env` (the first and those after a termination).
  void start_episode(const WalkerEnv& env);
  // After each step of `env`; `step` is what the step returned.
  void step(const WalkerEnv& env, const StepResult& step);
  // The measures over the steps so far; before the first step (an evaluation that failed at
  // once) the three means are NaN, "no steps to average", and the counts 0. A rollout that
  // failed later is measured over the steps it made.
  GaitMeasures measures() const;

 private:
  double height_sum_ = 0;  // torso heights summed in double, in step order
  int steps_ = 0, contact_steps_ = 0, upright_steps_ = 0, falls_ = 0, terminations_ = 0;
  bool was_upright_ = true;
};

}  // namespace erl2d::env
