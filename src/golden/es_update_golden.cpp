#include "golden/es_update_golden.h"

#include <fmt/format.h>

#include <vector>

#include "core/hash.h"
#include "exp/config.h"
#include "exp/train_episode.h"
#include "golden/build_stamp.h"
#include "rl/es_learner.h"

namespace erl2d::golden {
namespace {  // (the unity build joins this file with ppo_update_golden.cpp: names of their own)

constexpr int kEsObs = 6;                 // observation width
constexpr int kEsAct = 2;                 // action width
constexpr int kEsSteps = 64;              // steps per synthetic rollout
constexpr int kEsIterations = 2;          // updates in a row (the second uses Adam's moments and the normaliser)
constexpr std::uint64_t kEsUpdateSeed = 11;

// Parameters recorded: (tensor name, tensor, count).
void add_es_parameters(Section& s, int update, const nn::PolicyParams& p) {
  auto put = [&](const char* name, const float* data, int count) {
    for (int i = 0; i < count; ++i) s.add({int_cell(update), text_cell(name), int_cell(i), f32_cell(data[i])});
  };
  put("actor.layer0.weight", p.actor.layers.front().weight.data(), 4);
  put("actor.layer0.bias", p.actor.layers.front().bias.data(), 4);
  put("actor.head.weight", p.actor.layers.back().weight.data(), 4);
  put("actor.head.bias", p.actor.layers.back().bias.data(), kEsAct);
}

}  // namespace

GoldenFile make_es_update_golden() {
  exp::Config config;
  config.experiment.learner = "es";  // default [es]
  GoldenFile g;
  g.name = "es_update";
  g.set_meta("what", fmt::format("EsLearner, default [es], obs {} act {}, learner seeds ({}, {{0}}); rollout r of {} steps: "
                                 "obs_t[k] = normal(), reward_t = uniform(-1, 1) + 0.1 * a_t[0] from stream ({}, kTest, "
                                 "{{r}})",
                                 kEsObs, kEsAct, kEsUpdateSeed, kEsSteps, kEsUpdateSeed));
  g.set_meta("command", "erl2d golden golden --write (tools/update-golden)");
  g.set_meta("config_hash", hex64(exp::config_hash(config)) + " (the default config, learner es)");
  stamp_build(g);
  Section rollouts{"rollouts", {{"rollout", Kind::kInt, true}, {"return", Kind::kF64}, {"a0", Kind::kF32},
                                {"a1", Kind::kF32}, {"learner_hash", Kind::kHash}},
                   {}, {}};
  Section updates{"updates", {{"update", Kind::kInt, true}, {"grad_norm", Kind::kF64}, {"adam_step", Kind::kInt},
                              {"learner_hash", Kind::kHash}},
                  {}, {}};
  Section params{"parameters", {{"update", Kind::kInt, true}, {"tensor", Kind::kText, true},
                                {"index", Kind::kInt, true}, {"value", Kind::kF32}}, {}, {}};
  rl::EsLearner learner(kEsObs, kEsAct, config.es, exp::learner_seeds(kEsUpdateSeed, {0}));
  add_es_parameters(params, 0, learner.state().policy);
  std::vector<float> obs(kEsObs);
  int update = 0;
  const int per_iteration = learner.rollouts_per_iteration();
  for (int r = 0; r < kEsIterations * per_iteration; ++r) {
    Stream batch(kEsUpdateSeed, Purpose::kTest, {static_cast<std::uint64_t>(r)});
    learner.begin_episode();
    double ret = 0;
    float a0 = 0, a1 = 0;
    for (int t = 0; t < kEsSteps; ++t) {
      for (float& x : obs) x = static_cast<float>(batch.normal());
      const auto a = learner.act(obs);
      if (t == 0) a0 = a[0], a1 = a[1];
      const float reward = static_cast<float>(batch.uniform(-1.0, 1.0)) + 0.1f * a[0];
      ret += reward;
      learner.record(reward);
    }
    const rl::UpdateStats st = learner.end_episode(obs);
    rollouts.add({int_cell(r), f64_cell(ret), f32_cell(a0), f32_cell(a1), hash_cell(learner.hash())});
    if (st.minibatches > 0) {
      ++update;
      updates.add({int_cell(update), f64_cell(st.grad_norm), int_cell(static_cast<int>(learner.state().adam.step)),
                   hash_cell(learner.hash())});
      add_es_parameters(params, update, learner.state().policy);
    }
  }
  g.sections = {rollouts, updates, params};
  return g;
}

}  // namespace erl2d::golden
