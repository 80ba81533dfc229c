#pragma once
// Recomputing an individual's evaluation from saved state, recording its last episode
// (erl2d replay). Nothing is read back from recorded positions: the episode runs again from the
// snapshot's body and controller, through the same code as a trial, and the caller checks that
// its final x, return and learner hash equal what the trial wrote.
//
// With a health rule that terminates (env.terminate_when_unhealthy) the last training episode (a
// rollout of env.episode_steps steps) can hold several environment episodes: the env is reset
// after each termination. The frames then say which environment episode they belong to, the
// pose the health rule ended each one at is always recorded, and `rollout_step` counts on over
// the resets (what a picture's clock shows).
#include <vector>

#include "exp/evaluation.h"
#include "sim/model.h"
#include "sim/world.h"

namespace erl2d::exp {

struct ReplayFrame {
  int step = 0;                        // steps of its environment episode done when recorded (0 = just after a reset)
  int rollout_step = 0;                // steps of the rollout done (= step without a termination before it)
  int episode = 0;                     // which environment episode of the rollout, 0 first (> 0: after a reset)
  bool terminated = false;             // the health rule ended the environment episode at this pose
  std::vector<sim::LinkState> links;   // every link's pose and velocity, Box2D frame
};

struct Replay {
  sim::Model model;                    // the body, compiled with the config's [sim]
  std::vector<EpisodeRecord> episodes; // every episode of the evaluation, in order
  // The last episode: rollout step 0, every `every` rollout steps, the rollout's last step, and,
  // with resets, each terminal pose and each restart (rollout_step never decreases).
  std::vector<ReplayFrame> frames;
};

// Runs task (as evaluate() does) and records the last episode every `every` >= 1 steps. `cancel`,
// when set by another thread, ends the replay at the next episode boundary with a RuntimeError
// (a page's server stopping).
Replay replay_evaluation(const EvaluationTask& task, const Config& config, int every,
                         const PauseFlag* cancel = nullptr);

}  // namespace erl2d::exp
