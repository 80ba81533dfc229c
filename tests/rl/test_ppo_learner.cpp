#include <catch2/catch.hpp>

#include <vector>

#include "env/walker_env.h"
#include "exp/train_episode.h"
#include "morph/mjcf_reader.h"
#include "rl/ppo_learner.h"
#include "sim/model.h"
#include "support/bodies.h"

using namespace erl2d;

namespace {

using erl2d::test::kAntWalker;

struct ShortTask {
  sim::Model model = sim::compile(morph::read_morphology(kAntWalker), sim::SimParams{});
  env::EnvParams env_params;
  ShortTask(int steps, float height_weight) {
    env_params.episode_steps = steps;
    env_params.height_weight = height_weight;
  }
};

std::vector<exp::EpisodeRecord> train_learner(const ShortTask& task, std::uint64_t seed, int episodes) {
  env::WalkerEnv env(task.model, task.env_params);
  rl::PpoLearner learner(env.obs_dim(), env.act_dim(), task.env_params.episode_steps, rl::PpoParams{},
                         exp::learner_seeds(seed, {0}));
  std::vector<exp::EpisodeRecord> out;
  for (int e = 0; e < episodes; ++e) {
    Stream reset(seed, Purpose::kEnvReset, {0, static_cast<std::uint64_t>(e)});
    out.push_back(exp::train_episode(learner, env, reset));
  }
  return out;
}

double mean_return(const std::vector<exp::EpisodeRecord>& r, std::size_t from, std::size_t to) {
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += r[i].episode_return;
  return s / static_cast<double>(to - from);
}

}  // namespace

TEST_CASE("a learner is sized to the body and reproducible from its seed", "[rl][ppo]") {
  const ShortTask task(200, 1.0f);
  const auto a = train_learner(task, 5, 3), b = train_learner(task, 5, 3), c = train_learner(task, 6, 3);
  for (int e = 0; e < 3; ++e) {
    CHECK(a[e].learner_hash == b[e].learner_hash);
    CHECK(a[e].episode_return == b[e].episode_return);
  }
  CHECK(a[2].learner_hash != c[2].learner_hash);
  CHECK(a[0].learner_hash != a[1].learner_hash);
  CHECK(a[0].update.minibatches == 10 * 4);  // 200 samples in minibatches of 64: 4 per epoch
}

TEST_CASE("a learner rebuilt from its state continues bit-identically", "[rl][ppo][resume]") {
  const ShortTask task(200, 1.0f);
  env::WalkerEnv env(task.model, task.env_params);
  rl::PpoLearner straight(env.obs_dim(), env.act_dim(), 200, rl::PpoParams{}, exp::learner_seeds(9, {0}));
  for (std::uint64_t e = 0; e < 2; ++e) {
    Stream reset(9, Purpose::kEnvReset, {e});
    exp::train_episode(straight, env, reset);
  }
  const rl::LearnerState saved = straight.state();
  rl::PpoLearner resumed(saved, 200, rl::PpoParams{});
  CHECK(resumed.state() == saved);
  CHECK(resumed.hash() == straight.hash());
  Stream r1(9, Purpose::kEnvReset, {2}), r2(9, Purpose::kEnvReset, {2});
  const exp::EpisodeRecord x = exp::train_episode(straight, env, r1);
  const exp::EpisodeRecord y = exp::train_episode(resumed, env, r2);
  CHECK(x.learner_hash == y.learner_hash);
  CHECK(x.episode_return == y.episode_return);
  CHECK(straight.state() == resumed.state());
}

TEST_CASE("a rollout ending on a terminal step neither bootstraps nor lets its last observation into the statistics",
          "[rl][ppo][health]") {
  const ShortTask task(200, 1.0f);
  env::WalkerEnv env(task.model, task.env_params);
  Stream reset(3, Purpose::kEnvReset, {0});
  env.Reset(reset);
  // Two learners fed the same 50 steps, ending on a terminal step; then one final observation
  // each, as different as can be.
  auto rollout = [&](bool terminal, float final_value) {
    rl::PpoLearner l(env.obs_dim(), env.act_dim(), 200, rl::PpoParams{}, exp::learner_seeds(3, {0}));
    l.begin_episode();
    std::vector<float> obs(env.obs_dim());
    for (int t = 0; t < 50; ++t) {
      for (int i = 0; i < env.obs_dim(); ++i) obs[i] = 0.01f * static_cast<float>((t * 7 + i * 3) % 11);
      l.act(obs);
      l.record(0.1f * static_cast<float>(t % 5));
    }
    if (terminal) l.terminate();
    l.end_episode(std::vector<float>(env.obs_dim(), final_value));
    return l.state();
  };
  CHECK(rollout(true, 0.0f) == rollout(true, 1000.0f));      // the terminal observation is not read
  CHECK_FALSE(rollout(false, 0.0f) == rollout(false, 1000.0f));  // a truncation's is: statistics and bootstrap
}

// The fast learning check: 40 short episodes (500 steps) with the velocity term only, so
// improvement is visible within seconds. Measured margins of mean return, last 10 over first
// 10 episodes: seed 1 +68.6, seed 2 +49.8, seed 3 +49.8, seed 4 +75.6 (mean +61.0).
TEST_CASE("PPO learns to move forward on a short task", "[rl][ppo][learning][whole-run]") {
  const ShortTask task(500, 0.0f);
  double margin = 0;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const auto r = train_learner(task, seed, 40);
    const double first = mean_return(r, 0, 10), last = mean_return(r, 30, 40);
    INFO("seed " << seed << ": mean return first 10 " << first << ", last 10 " << last);
    CHECK(last > first);
    margin += (last - first) / 4.0;
  }
  INFO("mean margin " << margin);
  CHECK(margin > 20.0);
}

// The thesis-size check (about 10 s per seed): 50 episodes of 3000 steps on the baseline with
// the thesis reward. With the thesis observation the policy cannot see the torso, learns gaits
// that tip it over and trades height reward for speed, so this check observes the torso
// (env.observe_torso; see docs/ppo.md). Measured margins of mean return, last 10 over first
// 10 episodes: seed 1 +648, seed 2 +194, seed 3 +650, seed 4 +847 (mean +585); mean final x
// of the last 10 episodes 18.0, 16.5, 17.0, 18.6 m against about 2 m for random actions.
TEST_CASE("PPO raises the return on the baseline AntWalker over 50 episodes", "[rl][ppo][learning][slow]") {
  ShortTask task(3000, 1.0f);
  task.env_params.observe_torso = true;
  const sim::Model& model = task.model;
  env::WalkerEnv random_env(model, env::EnvParams{});
  Stream actions(1, Purpose::kSimActions);
  Stream reset(1, Purpose::kEnvReset);
  random_env.Reset(reset);
  std::vector<float> a(random_env.act_dim());
  for (int t = 0; t < 3000; ++t) {
    for (float& x : a) x = static_cast<float>(actions.uniform(-1, 1));
    random_env.Step(a);
  }
  const float random_x = random_env.fitness();
  double margin = 0;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const auto r = train_learner(task, seed, 50);
    const double first = mean_return(r, 0, 10), last = mean_return(r, 40, 50);
    double last_x = 0;
    for (int e = 40; e < 50; ++e) last_x += r[e].final_x / 10.0;
    INFO("seed " << seed << ": return first 10 " << first << ", last 10 " << last << "; x last 10 " << last_x
                 << " m vs random actions " << random_x << " m");
    CHECK(last_x > random_x + 5.0);
    margin += (last - first) / 4.0;
  }
  INFO("mean margin " << margin);
  CHECK(margin > 300.0);
}
