// NaN and infinity in physics and learning are caught where they arise, the individual is marked
// failed with a reason, and the trial goes on (issue: numerical faults).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "env/walker_env.h"
#include "exp/train_episode.h"
#include "morph/mjcf_reader.h"
#include "rl/ppo_learner.h"
#include "sim/model.h"
#include "support/run_cli.h"
#include "support/files.h"
#include "support/bodies.h"

using erl2d::test::slurp;
using namespace erl2d;
namespace fs = std::filesystem;

namespace {

using erl2d::test::kAntWalker;
const std::string kExploding = ERL2D_SOURCE_DIR "/tests/data/numerical/exploding_antwalker.xml";

struct Setup {
  sim::Model model;
  env::EnvParams params;
  explicit Setup(const std::string& body) : model(sim::compile(morph::read_morphology(body), sim::SimParams{})) {
    params.episode_steps = 300;
  }
};

exp::EpisodeRecord one_episode(const Setup& s, rl::PpoLearner& learner) {
  env::WalkerEnv env(s.model, s.params);
  Stream reset(3, Purpose::kEnvReset, {0, 0});
  return exp::train_episode(learner, env, reset);
}

rl::PpoLearner fresh(const Setup& s) {
  const env::WalkerEnv env(s.model, s.params);
  return rl::PpoLearner(env.obs_dim(), env.act_dim(), s.params.episode_steps, rl::PpoParams{},
                        exp::learner_seeds(5, {0}));
}

}  // namespace

TEST_CASE("physics that overflows ends the episode as failed, naming the step", "[exp][numerical]") {
  const Setup s(kExploding);
  rl::PpoLearner learner = fresh(s);
  const exp::EpisodeRecord r = one_episode(s, learner);
  INFO(r.failure);
  CHECK(r.failure.rfind("physics: the ", 0) == 0);
  CHECK(r.failure.find("after step ") != std::string::npos);
  CHECK(std::isnan(r.final_x));
  CHECK(std::isnan(r.episode_return));
  // The same failure at the same step every time.
  rl::PpoLearner again = fresh(s);
  CHECK(one_episode(s, again).failure == r.failure);
}

TEST_CASE("exploding gradients stop the update before they reach the weights", "[exp][numerical]") {
  const Setup s(kAntWalker);
  rl::LearnerState state = fresh(s).state();
  state.policy.critic.layers.back().weight.setConstant(1e38f);  // values overflow: advantages are NaN
  rl::PpoLearner learner(state, s.params.episode_steps, rl::PpoParams{});
  const exp::EpisodeRecord r = one_episode(s, learner);
  INFO(r.failure);
  CHECK(r.failure.rfind("learning: the gradient norm is ", 0) == 0);
  CHECK(r.failure.find("epoch 1 minibatch 1") != std::string::npos);
  CHECK(std::isnan(r.final_x));
}

TEST_CASE("a policy whose action is not finite fails at its first step", "[exp][numerical]") {
  const Setup s(kAntWalker);
  rl::LearnerState state = fresh(s).state();
  state.policy.actor.layers[0].weight(0, 0) = std::numeric_limits<float>::quiet_NaN();
  rl::PpoLearner learner(state, s.params.episode_steps, rl::PpoParams{});
  const exp::EpisodeRecord r = one_episode(s, learner);
  CHECK(r.failure == "learning: the policy's action is not finite at step 0");
}

TEST_CASE("a trial whose bodies explode goes on, ranks them last, lists why, and the report counts them",
          "[exp][numerical][cli]") {
  const fs::path base = fs::temp_directory_path() / "erl2d_test_numerical_trial";
  fs::remove_all(base);
  fs::create_directories(base);
  {
    std::ofstream cfg(base / "explode.toml");
    cfg << "[experiment]\ngenerations = 2\npopulation = 3\nepisodes_per_generation = 2\nmorphology = \"" << kExploding
        << "\"\nseeds = \"" ERL2D_SOURCE_DIR "/seeds/thesis.txt\"\n[env]\nepisode_steps = 300\n";
  }
  const auto run = test::run_cli("run " + (base / "explode.toml").string() + " --threads 2 --out " + (base / "run").string());
  INFO(run.output);
  REQUIRE(run.code == 0);
  CHECK(run.output.find("evaluation(s) failed with a NaN or infinity") != std::string::npos);
  const fs::path trial = base / "run" / "trial_00";
  const std::string generations = slurp(trial / "generations.csv"), failures = slurp(trial / "failures.csv");
  CHECK(slurp(trial / "manifest.json").find("\"complete\": true") != std::string::npos);
  CHECK(failures.rfind("generation,individual,episode,reason\n0,0,0,\"physics: the ", 0) == 0);
  CHECK(std::count(failures.begin(), failures.end(), '\n') == 1 + 2 * 3);
  CHECK(std::count(generations.begin(), generations.end(), '\n') == 1 + 2 * 3);
  CHECK(generations.find(",nan,nan,") != std::string::npos);
  // Deterministic: a second run writes the same files.
  REQUIRE(test::run_cli("run " + (base / "explode.toml").string() + " --out " + (base / "again").string()).code == 0);
  CHECK(slurp(base / "again" / "trial_00" / "failures.csv") == failures);
  CHECK(slurp(base / "again" / "trial_00" / "generations.csv") == generations);
  const auto report = test::run_cli("report " + (base / "run").string() + " -o " + (base / "report").string());
  INFO(report.output);
  CHECK(report.code == 0);
  CHECK(slurp(base / "report" / "report.md").find("6 of 6 evaluations failed with a NaN or infinity") !=
        std::string::npos);
  fs::remove_all(base);
}
