#include "exp/ppo_benchmark.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "exp/train_episode.h"
#include "rl/ppo_learner.h"

namespace erl2d::exp {

PpoBenchmark benchmark_ppo(int obs_dim, int act_dim, int steps, const rl::PpoParams& params, int repetitions) {
  using Clock = std::chrono::steady_clock;
  rl::PpoLearner learner(obs_dim, act_dim, steps, params, learner_seeds(1, {0}));
  // Synthetic episode: observations ~ N(0, 1), rewards ~ U(0, 1), drawn once.
  Stream data(1, Purpose::kTest);
  std::vector<float> obs(static_cast<std::size_t>(steps + 1) * obs_dim), rewards(steps);
  for (float& x : obs) x = static_cast<float>(data.normal());
  for (float& r : rewards) r = data.uniform_float();

  PpoBenchmark b;
  b.obs_dim = obs_dim;
  b.act_dim = act_dim;
  b.steps = steps;
  b.repetitions = repetitions;
  double best_infer = 1e300, best_update = 1e300;
  for (int rep = 0; rep < repetitions + 1; ++rep) {  // the first repetition warms caches, untimed
    learner.begin_episode();
    const auto t0 = Clock::now();
    for (int t = 0; t < steps; ++t) {
      learner.act(std::span<const float>(&obs[static_cast<std::size_t>(t) * obs_dim], obs_dim));
      learner.record(rewards[t]);
    }
    const auto t1 = Clock::now();
    learner.end_episode(std::span<const float>(&obs[static_cast<std::size_t>(steps) * obs_dim], obs_dim));
    const auto t2 = Clock::now();
    if (rep == 0) continue;
    best_infer = std::min(best_infer, std::chrono::duration<double>(t1 - t0).count());
    best_update = std::min(best_update, std::chrono::duration<double>(t2 - t1).count());
  }
  b.infer_steps_per_s = steps / best_infer;
  b.update_samples_per_s = static_cast<double>(params.epochs) * steps / best_update;
  b.update_s_per_episode = best_update;
  return b;
}

}  // namespace erl2d::exp
