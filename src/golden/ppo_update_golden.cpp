#include "golden/ppo_update_golden.h"

#include <fmt/format.h>

#include <vector>

#include "core/hash.h"
#include "exp/config.h"
#include "exp/train_episode.h"
#include "golden/build_stamp.h"
#include "rl/ppo_learner.h"

namespace erl2d::golden {
namespace {

constexpr int kObs = 6;          // observation width
constexpr int kAct = 2;          // action width
constexpr int kUpdateSamples = 256;      // samples per update (4 minibatches of 64)
constexpr int kUpdates = 2;      // updates in a row (the second uses Adam's moments and the normalisers)
constexpr int kActionsShown = 3; // sampled actions recorded per update
constexpr std::uint64_t kUpdateSeed = 11;

// Parameters recorded: (tensor name, tensor, first index, count).
void add_parameters(Section& s, int update, const nn::PolicyParams& p) {
  auto put = [&](const char* name, const float* data, int count) {
    for (int i = 0; i < count; ++i) s.add({int_cell(update), text_cell(name), int_cell(i), f32_cell(data[i])});
  };
  put("actor.layer0.weight", p.actor.layers.front().weight.data(), 4);
  put("actor.head.weight", p.actor.layers.back().weight.data(), 4);
  put("actor.head.bias", p.actor.layers.back().bias.data(), kAct);
  put("log_std", p.log_std.data(), kAct);
  put("critic.layer0.bias", p.critic.layers.front().bias.data(), 4);
  put("critic.head.weight", p.critic.layers.back().weight.data(), 4);
  put("critic.head.bias", p.critic.layers.back().bias.data(), 1);
}

}  // namespace

GoldenFile make_ppo_update_golden() {
  const exp::Config config;  // default [ppo]
  GoldenFile g;
  g.name = "ppo_update";
  g.set_meta("what", fmt::format("PpoLearner, default [ppo], obs {} act {}, learner seeds ({}, {{0}}); per update a batch "
                                 "of {} steps: obs_t[k] = normal(), reward_t = uniform(-1, 1) from stream ({}, kTest, "
                                 "{{update}}); final obs from the same stream",
                                 kObs, kAct, kUpdateSeed, kUpdateSamples, kUpdateSeed));
  g.set_meta("command", "erl2d golden golden --write (tools/update-golden)");
  g.set_meta("config_hash", hex64(exp::config_hash(config)) + " (the default config)");
  stamp_build(g);
  Section updates{"updates", {{"update", Kind::kInt, true}, {"policy_loss", Kind::kF64}, {"value_loss", Kind::kF64},
                              {"entropy", Kind::kF64}, {"approx_kl", Kind::kF64}, {"clip_fraction", Kind::kF64},
                              {"grad_norm", Kind::kF64}, {"minibatches", Kind::kInt}, {"learner_hash", Kind::kHash}},
                  {}, {}};
  Section actions{"actions", {{"update", Kind::kInt, true}, {"step", Kind::kInt, true}, {"a0", Kind::kF32},
                              {"a1", Kind::kF32}}, {}, {}};
  Section params{"parameters", {{"update", Kind::kInt, true}, {"tensor", Kind::kText, true},
                                {"index", Kind::kInt, true}, {"value", Kind::kF32}}, {}, {}};
  rl::PpoLearner learner(kObs, kAct, kUpdateSamples, config.ppo, exp::learner_seeds(kUpdateSeed, {0}));
  add_parameters(params, 0, learner.policy().params());
  std::vector<float> obs(kObs);
  for (int u = 1; u <= kUpdates; ++u) {
    Stream batch(kUpdateSeed, Purpose::kTest, {static_cast<std::uint64_t>(u)});
    learner.begin_episode();
    for (int t = 0; t < kUpdateSamples; ++t) {
      for (float& x : obs) x = static_cast<float>(batch.normal());
      const auto a = learner.act(obs);
      if (t < kActionsShown) actions.add({int_cell(u), int_cell(t), f32_cell(a[0]), f32_cell(a[1])});
      learner.record(static_cast<float>(batch.uniform(-1.0, 1.0)));
    }
    for (float& x : obs) x = static_cast<float>(batch.normal());
    const rl::UpdateStats st = learner.end_episode(obs);
    updates.add({int_cell(u), f64_cell(st.policy_loss), f64_cell(st.value_loss), f64_cell(st.entropy),
                 f64_cell(st.approx_kl), f64_cell(st.clip_fraction), f64_cell(st.grad_norm), int_cell(st.minibatches),
                 hash_cell(learner.hash())});
    add_parameters(params, u, learner.policy().params());
  }
  g.sections = {updates, actions, params};
  return g;
}

}  // namespace erl2d::golden
