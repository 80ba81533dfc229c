#pragma once
// Recomputing an individual's evaluation from saved state, recording its last episode
// (erl2d replay). Nothing is read back from recorded positions: the episode runs again from the
// snapshot's body and controller, through the same code as a trial, and the caller checks that
// its final x, return and learner hash equal what the trial wrote.
#include <vector>

#include "exp/evaluation.h"
#include "sim/model.h"
#include "sim/world.h"

namespace erl2d::exp {

struct ReplayFrame {
  int step = 0;                        // steps done when recorded (0 = just after the reset)
  std::vector<sim::LinkState> links;   // every link's pose and velocity, Box2D frame
};

struct Replay {
  sim::Model model;                    // the body, compiled with the config's [sim]
  std::vector<EpisodeRecord> episodes; // every episode of the evaluation, in order
  std::vector<ReplayFrame> frames;     // the last episode: step 0, every `every` steps, and the last step
};

// Runs task (as evaluate() does) and records the last episode every `every` >= 1 steps.
Replay replay_evaluation(const EvaluationTask& task, const Config& config, int every);

}  // namespace erl2d::exp
