#include "exp/ppo_benchmark.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/error.h"
#include "exp/train_episode.h"
#include "nn/isa.h"
#include "rl/ppo_learner.h"

namespace erl2d::exp {
namespace {

using Clock = std::chrono::steady_clock;

// One learner on a synthetic episode (observations ~ N(0, 1), rewards ~ U(0, 1), drawn once),
// timed one episode at a time.
struct Run {
  rl::PpoLearner learner;
  std::vector<float> obs, rewards;
  int obs_dim, steps;
  double best_infer = 1e300, best_update = 1e300;

  Run(int obs_dim_, int act_dim, int steps_, const rl::PpoParams& params)
      : learner(obs_dim_, act_dim, steps_, params, learner_seeds(1, {0})), obs_dim(obs_dim_), steps(steps_) {
    Stream data(1, Purpose::kTest);
    obs.resize(static_cast<std::size_t>(steps + 1) * obs_dim);
    rewards.resize(steps);
    for (float& x : obs) x = static_cast<float>(data.normal());
    for (float& r : rewards) r = data.uniform_float();
  }

  void episode(bool timed) {
    learner.begin_episode();
    const auto t0 = Clock::now();
    for (int t = 0; t < steps; ++t) {
      learner.act(std::span<const float>(&obs[static_cast<std::size_t>(t) * obs_dim], obs_dim));
      learner.record(rewards[t]);
    }
    const auto t1 = Clock::now();
    learner.end_episode(std::span<const float>(&obs[static_cast<std::size_t>(steps) * obs_dim], obs_dim));
    const auto t2 = Clock::now();
    if (!timed) return;
    best_infer = std::min(best_infer, std::chrono::duration<double>(t1 - t0).count());
    best_update = std::min(best_update, std::chrono::duration<double>(t2 - t1).count());
  }

  PpoBenchmark result(int act_dim, const rl::PpoParams& params, int repetitions) const {
    PpoBenchmark b;
    b.obs_dim = obs_dim;
    b.act_dim = act_dim;
    b.steps = steps;
    b.repetitions = repetitions;
    b.infer_steps_per_s = steps / best_infer;
    b.update_samples_per_s = static_cast<double>(params.epochs) * steps / best_update;
    b.update_s_per_episode = best_update;
    return b;
  }
};

}  // namespace

PpoBenchmark benchmark_ppo(int obs_dim, int act_dim, int steps, const rl::PpoParams& params, int repetitions) {
  Run run(obs_dim, act_dim, steps, params);
  for (int rep = 0; rep < repetitions + 1; ++rep) run.episode(rep > 0);  // the first warms caches, untimed
  return run.result(act_dim, params, repetitions);
}

std::vector<PpoPathBenchmark> benchmark_ppo_paths(int obs_dim, int act_dim, int steps, const rl::PpoParams& params,
                                                  int repetitions) {
  const nn::Isa before = nn::active_isa();
  std::vector<nn::Isa> isas;
  std::vector<std::unique_ptr<Run>> runs;
  for (const nn::Isa isa : nn::kAllIsas)
    if (nn::isa_supported(isa)) {
      isas.push_back(isa);
      runs.push_back(std::make_unique<Run>(obs_dim, act_dim, steps, params));
    }
  for (int rep = 0; rep < repetitions + 1; ++rep)
    for (std::size_t i = 0; i < runs.size(); ++i) {
      nn::set_active_isa(isas[i]);
      runs[i]->episode(rep > 0);
    }
  nn::set_active_isa(before);
  std::vector<PpoPathBenchmark> out;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::uint64_t h0 = runs[0]->learner.hash(), h = runs[i]->learner.hash();
    if (h != h0)
      throw RuntimeError(fmt::format("bench: the {} path's learner ends with hash {:016x}, the {} path's with {:016x}",
                                     nn::isa_name(isas[i]), h, nn::isa_name(isas[0]), h0));
    out.push_back({nn::isa_name(isas[i]), runs[i]->result(act_dim, params, repetitions)});
  }
  return out;
}

}  // namespace erl2d::exp
