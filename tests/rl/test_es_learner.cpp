// OpenAI-ES (rl/es_learner.h, experiment.learner = "es"): the update's arithmetic on a crafted
// case (centred ranks, antithetic weights, Adam's first step), the noise being counter-based,
// its state round-tripping and continuing exactly from inside an iteration, its parts through
// every format that carries learners (snapshot version 5, the evaluation task codec, policy file
// version 2) while PPO's bytes stay as they were, bad states refused, the [es] section left out
// while default, and a trial on 1 and 2 threads and across a stop inside a generation.
#include <catch2/catch.hpp>

#include <filesystem>

#include "core/error.h"
#include "env/walker_env.h"
#include "exp/config.h"
#include "exp/evaluation.h"
#include "exp/learner_registry.h"
#include "exp/seed_list.h"
#include "exp/task_codec.h"
#include "exp/train_episode.h"
#include "exp/trial.h"
#include "io/policy_file.h"
#include "io/snapshot_file.h"
#include "io/snapshot_format.h"
#include "io/snapshot_payload.h"
#include "morph/mjcf_reader.h"
#include "nn/param_hash.h"
#include "rl/es_learner.h"
#include "sim/model.h"
#include "support/files.h"
#include "support/trial_three_ways.h"

namespace fs = std::filesystem;
using namespace erl2d;
using erl2d::test::fresh_dir;
using erl2d::test::slurp;
using Catch::Matchers::Contains;

namespace {

exp::Config es_config(std::vector<std::string> sets = {}) {
  return exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke-es.toml", sets);
}

// n rollouts of `learner` on the antwalker (reset streams keyed by the rollout count).
void rollouts(rl::Learner& learner, env::WalkerEnv& env, int n) {
  for (int e = 0; e < n; ++e) {
    Stream reset(5, Purpose::kEnvReset, {0, learner.episodes()});
    const exp::EpisodeRecord r = exp::train_episode(learner, env, reset);
    REQUIRE(r.failure.empty());
  }
}

}  // namespace

TEST_CASE("es_update: centred ranks, antithetic weights and Adam's first step", "[rl][es]") {
  nn::PolicyParams theta;
  theta.actor.layers.resize(1);
  theta.actor.layers[0].weight = nn::MatrixT<float>::Zero(1, 2);
  theta.actor.layers[0].bias = nn::VectorT<float>::Zero(1);
  theta.actor.layers[0].weight(0, 0) = 1.0f;  // weight decay pulls it back
  auto adam = nn::make_adam_state(theta);
  nn::AdamDef def;
  def.lr = 0.01;
  def.eps = 1e-8;
  // Two pairs over three weights (w0, w1, b): returns +0: 3, -0: 1, +1: 0, -1: 2.
  const std::vector<std::vector<float>> noise = {{1.0f, 0.0f, 2.0f}, {0.0f, 1.0f, -1.0f}};
  const std::vector<double> returns = {3, 1, 0, 2};
  // Ranks 3, 1, 0, 2 -> shaped 0.5, -1/6, -0.5, 1/6; pair weights 2/3 and -2/3; g = sum w eps / 4.
  const double g0 = (2.0 / 3) / 4, g1 = (-2.0 / 3) / 4, gb = (2.0 / 3 * 2 + 2.0 / 3) / 4;
  const double norm = rl::es_update(theta, adam, def, 0.005, noise, returns);
  CHECK(norm == Approx(std::sqrt(g0 * g0 + g1 * g1 + gb * gb)).epsilon(1e-12));
  // Adam's first step moves every weight by lr against its gradient's sign: -g + 0.005 theta.
  CHECK(theta.actor.layers[0].weight(0, 0) == Approx(1.0 + 0.01).epsilon(1e-6));   // -g0 + 0.005 < 0
  CHECK(theta.actor.layers[0].weight(0, 1) == Approx(-0.01).epsilon(1e-6));        // -g1 > 0
  CHECK(theta.actor.layers[0].bias(0) == Approx(0.01).epsilon(1e-6));
  CHECK(adam.step == 1);
  // Equal returns rank by index; a wrong count is refused.
  CHECK_THROWS_AS(rl::es_update(theta, adam, def, 0, noise, std::vector<double>{1, 2, 3}), std::invalid_argument);
}

TEST_CASE("ES noise is counter-based: keyed by update and pair, never by use", "[rl][es]") {
  const exp::Config c = es_config();
  const rl::LearnerState s = exp::make_learner(c, 5, 2, 1, 2, std::nullopt)->state();
  std::vector<float> a, b, d;
  rl::es_noise(s.action_stream, 3, 1, s.policy, a);
  rl::es_noise(s.action_stream, 3, 1, s.policy, b);
  rl::es_noise(s.action_stream, 3, 0, s.policy, d);
  CHECK(a.size() == static_cast<std::size_t>(5 * 64 + 64 + 64 * 64 + 64 + 64 * 2 + 2));
  CHECK(a == b);
  CHECK(a != d);
  CHECK(s.algorithm == "es");
  CHECK(s.policy.critic.layers.empty());
  CHECK(s.policy.log_std.size() == 0);
  REQUIRE(s.parts.size() == 4);
  CHECK(s.parts[3].name == "iteration_returns");
}

TEST_CASE("an ES learner continues exactly from a state saved inside an iteration", "[rl][es]") {
  const exp::Config c = es_config();
  const morph::Morphology body = morph::read_morphology(ERL2D_SOURCE_DIR "/morphologies/antwalker.xml", {});
  const sim::Model model = sim::compile(body, c.sim);
  env::WalkerEnv env(model, c.env);
  auto whole = exp::make_learner(c, env.obs_dim(), env.act_dim(), 7, 1, std::nullopt);
  rollouts(*whole, env, 8);  // one iteration of 5, then 3 of the next
  auto first = exp::make_learner(c, env.obs_dim(), env.act_dim(), 7, 1, std::nullopt);
  rollouts(*first, env, 3);
  const rl::LearnerState mid = first->state();
  CHECK(rl::find_part(mid, "iteration_returns")->values.size() == 3);
  CHECK(mid.adam.step == 0);
  auto rest = exp::make_learner(c, env.obs_dim(), env.act_dim(), 7, 1, mid);
  CHECK(rest->state() == mid);
  CHECK(rest->hash() == first->hash());
  rollouts(*rest, env, 5);
  CHECK(rest->state() == whole->state());
  CHECK(whole->state().adam.step == 1);
  // The parts enter the hash: another return, another learner hash.
  rl::LearnerState other = mid;
  other.parts[3].values[0] += 1;
  CHECK(rl::hash_learner_state(other) != rl::hash_learner_state(mid));
  CHECK_FALSE(other == mid);
  // A state without its parts, or with a wrong count of returns, is refused naming the part.
  rl::LearnerState bad = mid;
  bad.parts.pop_back();
  CHECK_THROWS_WITH(exp::make_learner(c, env.obs_dim(), env.act_dim(), 7, 1, bad), Contains("iteration_returns"));
  bad = mid;
  bad.parts[3].values.push_back(0);
  CHECK_THROWS_AS(exp::make_learner(c, env.obs_dim(), env.act_dim(), 7, 1, bad), InputError);
  // A PPO state is not an ES state, and the other way round.
  const exp::Config ppo = exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml");
  CHECK_THROWS_AS(exp::make_learner(ppo, env.obs_dim(), env.act_dim(), 7, 1, mid), InputError);
}

TEST_CASE("ES parts travel through snapshots, the task codec and policy files, and PPO's bytes stay", "[rl][es][io]") {
  const exp::Config c = es_config();
  const std::uint64_t seed = exp::read_seed_list(c.experiment.seeds_path()).at(0);
  const fs::path dir = fresh_dir("rl_es_formats");
  exp::ThreadDispatcher pool(2);
  exp::StopRule inside;
  inside.after_episodes = 27;  // inside generation 1, inside iterations
  CHECK(exp::run_trial(c, 0, seed, dir.string(), pool, {}, inside).stopped);
  const std::string bytes = slurp(dir / "snapshot.bin");
  const io::LoadedSnapshot loaded = io::read_snapshot_file((dir / "snapshot.bin").string());
  REQUIRE(!loaded.snapshot.learners.empty());
  CHECK(!loaded.snapshot.learners[0].learner.parts.empty());
  CHECK(io::encode_payload(loaded.snapshot).substr(1, 4) == std::string("\x05\0\0\0", 4));  // version 5
  CHECK(io::encode_snapshot(loaded.snapshot) == bytes);
  CHECK(io::decode_snapshot(io::encode_snapshot(loaded.snapshot), "t") == loaded.snapshot);
  // The evaluation task and its result (what MPI ranks exchange).
  exp::EvaluationTask task;
  task.trial_seed = seed;
  task.individual = loaded.snapshot.learners[0].individual;
  task.morphology = loaded.snapshot.population[0].morphology;
  task.learner = loaded.snapshot.learners[0].learner;
  task.episodes = 2;
  const exp::EvaluationTask back = exp::decode_task(exp::encode_task(task), "task");
  REQUIRE(back.learner);
  CHECK(*back.learner == *task.learner);
  exp::EvaluationResult result;
  result.learner = *task.learner;
  CHECK(exp::decode_result(exp::encode_result(result), "result").learner == result.learner);
  // A policy file of version 2 (parts), and a PPO one still of version 1.
  io::PolicyFile p;
  p.config_toml = loaded.snapshot.config_toml;
  p.body = task.morphology;
  p.learner = *task.learner;
  const std::string policy = io::encode_policy(p);
  CHECK(io::decode_policy(policy, "p").learner == p.learner);
  const exp::Config ppo = exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml");
  p.learner = exp::make_learner(ppo, 27, 8, 1, 2, std::nullopt)->state();
  const std::string ppo_policy = io::encode_policy(p);
  CHECK(ppo_policy.find(std::string("\x01\0\0\0", 4)) != std::string::npos);
  CHECK(io::decode_policy(ppo_policy, "p").learner == p.learner);
  // A corrupt part name is refused naming what is wrong.
  io::TrialSnapshot evil = loaded.snapshot;
  evil.learners[0].learner.parts[0].name = "Bad Name";
  try {
    io::decode_payload(io::encode_payload(evil), "evil.bin");
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("evil.bin") && Contains("part's name"));
  }
  fs::remove_all(dir);
}

TEST_CASE("an ES trial: the same files on 1 and 2 threads and across a stop, the es section left out while default",
          "[rl][es][trial]") {
  const exp::Config c = es_config();
  const std::uint64_t seed = exp::read_seed_list(c.experiment.seeds_path()).at(1);
  const fs::path root = fresh_dir("rl_es_trial");
  erl2d::test::require_same_trial_three_ways(c, 1, seed, root, 23,
                                             {"generations.csv", "episodes.csv", "snapshot.bin", "best/gen_002.xml"});
  fs::remove_all(root);
  CHECK(exp::to_toml(c).find("[es]") == std::string::npos);
  const exp::Config three = es_config({"es.pairs=3"});
  CHECK_THAT(exp::to_toml(three), Contains("[es]\npairs = 3\n"));
  CHECK(exp::config_hash(three) != exp::config_hash(c));
  CHECK_THROWS_WITH(es_config({"es.sigma=0"}), Contains("es.sigma"));
  CHECK_THROWS_WITH(es_config({"es.pairs=0"}), Contains("es.pairs"));
}

TEST_CASE("a format version that carries learner parts, without any, is refused (one state, one encoding)",
          "[rl][es][io]") {
  const exp::Config ppo = exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml");
  const exp::Config es = es_config();
  const rl::LearnerState plain = exp::make_learner(ppo, 27, 8, 1, 2, std::nullopt)->state();
  const rl::LearnerState with_parts = exp::make_learner(es, 27, 8, 1, 2, std::nullopt)->state();
  // A task: version 3 is written only with parts; its bytes with the parts list emptied are refused.
  exp::EvaluationTask task;
  task.morphology = morph::read_morphology(ERL2D_SOURCE_DIR "/morphologies/antwalker.xml", {});
  task.episodes = 1;
  task.learner = plain;
  const std::string v1 = exp::encode_task(task);
  CHECK(v1.substr(1, 8) == std::string("\x01\0\0\0\0\0\0\0", 8));
  task.learner = with_parts;
  std::string v3 = exp::encode_task(task);
  CHECK(v3.substr(1, 8) == std::string("\x03\0\0\0\0\0\0\0", 8));
  CHECK(exp::decode_task(v3, "t").learner == with_parts);
  // The same learner with its parts removed, written in version 3's layout by hand: the parts
  // count is the u64 after the learner; patch it to 0 and cut the parts' bytes.
  task.learner->parts.clear();
  const std::string no_parts = exp::encode_task(task);  // version 1: learner, then episodes, no controller
  CHECK(no_parts.substr(1, 8) == std::string("\x01\0\0\0\0\0\0\0", 8));
  std::string forged = no_parts;
  forged[1] = 3;
  const std::size_t tail = 4;  // version 1 ends with the episode count (i32); version 3 adds parts count and controller
  forged.insert(forged.size() - tail, std::string(8, '\0'));
  forged += std::string(4, '\0');
  CHECK_THROWS_WITH(exp::decode_task(forged, "rank 2"), Contains("rank 2") && Contains("no parts"));
}
