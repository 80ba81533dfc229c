#pragma once
// Speed of the real PPO learner (rl::PpoLearner) on the baseline body's shapes: rollout-step
// inference and the per-episode update, with synthetic observations so that only the learner
// is timed.
#include <string>
#include <vector>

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

// benchmark_ppo once per vector path this machine runs (nn/isa.h: sse2, avx2, avx512), each with
// that path active, interleaved repetition by repetition so that load on the machine falls on
// every path alike; the path in use is restored. The learners of all paths end with the same
// hash (checked: a difference throws RuntimeError, since it would break the determinism contract).
struct PpoPathBenchmark {
  std::string isa;  // nn::isa_name
  PpoBenchmark b;
};
std::vector<PpoPathBenchmark> benchmark_ppo_paths(int obs_dim, int act_dim, int steps, const rl::PpoParams& params,
                                                  int repetitions);

}  // namespace erl2d::exp
