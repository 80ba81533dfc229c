#include "golden/train_golden.h"

#include <fmt/format.h>

#include "core/hash.h"
#include "env/walker_env.h"
#include "exp/train_episode.h"
#include "golden/body_file.h"
#include "golden/build_stamp.h"

namespace erl2d::golden {
namespace {

constexpr int kEpisodes = 3;
constexpr std::uint64_t kTrainSeed = 1;

}  // namespace

GoldenFile make_train_golden(const std::string& root) {
  const auto body = load_baseline(root);
  GoldenFile g;
  g.name = "train";
  g.set_meta("what", "PPO on the baseline, one update per episode, streams as erl2d train: learner seeds (seed, {0}), "
                     "reset stream (seed, kEnvReset, {0, episode})");
  g.set_meta("command", fmt::format("erl2d train {} --episodes {} --seed {} --json", kBaselineBody, kEpisodes, kTrainSeed));
  g.set_meta("config_hash", hex64(exp::config_hash(body->config)) + " (the default config)");
  stamp_build(g);
  Section eps{"episodes", {{"episode", Kind::kInt, true}, {"episode_return", Kind::kF64}, {"final_x", Kind::kF32},
                           {"learner_hash", Kind::kHash}, {"policy_loss", Kind::kF64}, {"value_loss", Kind::kF64},
                           {"entropy", Kind::kF64}, {"approx_kl", Kind::kF64}, {"clip_fraction", Kind::kF64},
                           {"grad_norm", Kind::kF64}},
              {}, {}};
  Section fin{"final", {{"episodes", Kind::kInt, true}, {"final_learner_hash", Kind::kHash}}, {}, {}};
  env::WalkerEnv env(body->model, body->config.env);
  rl::PpoLearner learner(env.obs_dim(), env.act_dim(), body->config.env.episode_steps, body->config.ppo,
                         exp::learner_seeds(kTrainSeed, {0}));
  for (int e = 0; e < kEpisodes; ++e) {
    Stream reset(kTrainSeed, Purpose::kEnvReset, {0, static_cast<std::uint64_t>(e)});
    const exp::EpisodeRecord r = exp::train_episode(learner, env, reset);
    eps.add({int_cell(static_cast<std::int64_t>(r.episode)), f64_cell(r.episode_return), f32_cell(r.final_x),
             hash_cell(r.learner_hash), f64_cell(r.update.policy_loss), f64_cell(r.update.value_loss),
             f64_cell(r.update.entropy), f64_cell(r.update.approx_kl), f64_cell(r.update.clip_fraction),
             f64_cell(r.update.grad_norm)});
  }
  fin.add({int_cell(kEpisodes), hash_cell(learner.hash())});
  g.sections = {eps, fin};
  return g;
}

}  // namespace erl2d::golden
