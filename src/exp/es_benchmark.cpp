#include "exp/es_benchmark.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "core/rng.h"
#include "exp/train_episode.h"
#include "rl/es_learner.h"

namespace erl2d::exp {

EsBenchmark benchmark_es(int obs_dim, int act_dim, const rl::EsParams& params, int repetitions) {
  using clock = std::chrono::steady_clock;
  constexpr int kInferSteps = 3000, kUpdates = 50;
  EsBenchmark b;
  b.obs_dim = obs_dim;
  b.act_dim = act_dim;
  rl::EsLearner learner(obs_dim, act_dim, params, learner_seeds(1, {0}));
  rl::LearnerState s = learner.state();
  nn::for_each_tensor([&](auto t) { b.parameters += static_cast<int>(t.size()); }, s.policy);
  Stream data(1, Purpose::kTest, {0});
  std::vector<float> obs(static_cast<std::size_t>(obs_dim));
  for (float& x : obs) x = static_cast<float>(data.normal());
  std::vector<double> returns(2 * static_cast<std::size_t>(params.pairs));
  for (double& r : returns) r = data.normal();
  nn::AdamDef def;
  def.lr = params.learning_rate;
  def.eps = params.adam_eps;
  std::vector<std::vector<float>> noise(static_cast<std::size_t>(params.pairs));
  double best_infer = 0, best_update = 0;
  float sink = 0;
  for (int rep = 0; rep < std::max(repetitions, 1); ++rep) {
    learner.begin_episode();
    auto t0 = clock::now();
    for (int k = 0; k < kInferSteps; ++k) sink += learner.act(obs)[0];
    best_infer = std::max(best_infer, kInferSteps / std::chrono::duration<double>(clock::now() - t0).count());
    t0 = clock::now();
    for (int u = 0; u < kUpdates; ++u) {
      for (std::size_t i = 0; i < noise.size(); ++i) rl::es_noise(s.action_stream, s.adam.step, i, s.policy, noise[i]);
      rl::es_update(s.policy, s.adam, def, params.weight_decay, noise, returns);
    }
    best_update = std::max(best_update, kUpdates / std::chrono::duration<double>(clock::now() - t0).count());
  }
  if (sink == 12345.678f) b.parameters += 0;  // keeps the inference loop from being optimised away
  b.infer_steps_per_s = best_infer;
  b.updates_per_s = best_update;
  return b;
}

}  // namespace erl2d::exp
