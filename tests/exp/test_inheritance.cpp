// Lamarckian inheritance (experiment.inheritance): the signal names beside the environment's
// vectors, the weights moving by name (a reordered body acts as its parent does; a removed
// segment's weights go, an added one's are fresh), the trial wiring (every mutant's controller in
// the snapshot is its parent's trained one moved over; with two controllers each slot from the
// parent's best), the same files on 1 and 2 threads and across a stop inside a generation, and
// the key's default leaving configs and hashes as they were.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "core/error.h"
#include "env/walker_env.h"
#include "evo/add_segment.h"
#include "evo/remove_segment.h"
#include "exp/config.h"
#include "exp/evaluation.h"
#include "exp/inheritance.h"
#include "exp/learner_registry.h"
#include "exp/seed_list.h"
#include "exp/train_episode.h"
#include "exp/trial.h"
#include "io/snapshot_file.h"
#include "morph/mjcf_reader.h"
#include "nn/param_hash.h"
#include "sim/model.h"
#include "support/files.h"
#include "support/trial_three_ways.h"

namespace fs = std::filesystem;
using namespace erl2d;
using erl2d::test::fresh_dir;
using erl2d::test::slurp;
using Catch::Matchers::Contains;

namespace {

exp::Config smoke_config(std::vector<std::string> sets = {}) {
  return exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke-lamarckian.toml", sets);
}
morph::Morphology antwalker() {
  return morph::read_morphology(ERL2D_SOURCE_DIR "/morphologies/antwalker.xml", {});
}

// A learner of `config` on `body` trained for two episodes.
rl::LearnerState trained(const exp::Config& config, const morph::Morphology& body, std::uint64_t id) {
  const sim::Model model = sim::compile(body, config.sim);
  env::WalkerEnv env(model, config.env);
  auto learner = exp::make_learner(config, env.obs_dim(), env.act_dim(), 11, id, std::nullopt);
  for (std::uint64_t e = 0; e < 2; ++e) {
    Stream reset(11, Purpose::kEnvReset, {id, e});
    exp::train_episode(*learner, env, reset);
  }
  return learner->state();
}

std::vector<float> act(const exp::Config& config, const rl::LearnerState& s, const std::vector<float>& obs) {
  auto l = exp::make_learner(config, s.obs_dim, s.act_dim, 0, 0, s);
  const auto a = l->act_deterministic(obs);
  return {a.begin(), a.end()};
}

}  // namespace

TEST_CASE("signal names list the observation and action entries, one name each", "[exp][inheritance]") {
  for (const bool torso : {false, true}) {
    exp::Config c = smoke_config({torso ? "env.observe_torso=true" : "env.observe_torso=false"});
    const sim::Model model = sim::compile(antwalker(), c.sim);
    const env::WalkerEnv env(model, c.env);
    const env::SignalNames n = env::signal_names(model, c.env);
    CHECK(static_cast<int>(n.observation.size()) == env.obs_dim());
    CHECK(static_cast<int>(n.action.size()) == env.act_dim());
    CHECK(std::set<std::string>(n.observation.begin(), n.observation.end()).size() == n.observation.size());
    CHECK(n.observation.front() == "q front_upper_thigh_joint");
    CHECK(n.action.front() == "on front_upper_thigh_joint");
    CHECK(n.observation[16] == "last action on front_upper_thigh_joint");
  }
}

TEST_CASE("a body with its motors in another order acts as its parent, moved by name", "[exp][inheritance]") {
  const exp::Config c = smoke_config();
  const morph::Morphology parent = antwalker();
  morph::Morphology child = parent;
  std::reverse(child.motors.begin(), child.motors.end());  // the same motors, actions in reverse order
  const rl::LearnerState p = trained(c, parent, 3);
  const exp::SignalSources s = exp::signal_sources(parent, child, c);
  CHECK(s.kept_motors == 8);
  const rl::LearnerState k = exp::inherited_learner(c, parent, child, p, 11, 9, 0);
  // Streams are the child's own, the episode count restarts, the rest is the parent's.
  const rl::LearnerState fresh = exp::make_learner(c, k.obs_dim, k.act_dim, 11, 9, std::nullopt)->state();
  CHECK(k.action_stream == fresh.action_stream);
  CHECK(k.minibatch_stream == fresh.minibatch_stream);
  CHECK(k.episodes == 0);
  CHECK(k.adam.step == p.adam.step);
  CHECK(k.obs_stats.count == p.obs_stats.count);
  CHECK(k.return_stats == p.return_stats);
  // The parent's observation, rearranged as the child sees it, gives the parent's actions rearranged.
  std::vector<float> obs(static_cast<std::size_t>(p.obs_dim));
  for (std::size_t i = 0; i < obs.size(); ++i) obs[i] = 0.1f * static_cast<float>(i % 7) - 0.3f;
  std::vector<float> child_obs(obs.size());
  for (std::size_t i = 0; i < obs.size(); ++i) child_obs[i] = obs[static_cast<std::size_t>(s.observation[i])];
  const std::vector<float> a = act(c, p, obs), b = act(c, k, child_obs);
  REQUIRE(b.size() == a.size());
  for (std::size_t r = 0; r < b.size(); ++r) CHECK(b[r] == Approx(a[static_cast<std::size_t>(s.action[r])]).margin(1e-5));
  // The identical body inherits every weight, bit for bit.
  const rl::LearnerState same = exp::inherited_learner(c, parent, parent, p, 11, 9, 0);
  CHECK(nn::hash_params(same.policy) == nn::hash_params(p.policy));
  CHECK(nn::hash_params(same.adam.v) == nn::hash_params(p.adam.v));
  CHECK(same.obs_stats == p.obs_stats);
}

TEST_CASE("a removed segment's weights go, an added segment's start fresh", "[exp][inheritance]") {
  const exp::Config c = smoke_config();
  const morph::Morphology parent = antwalker();
  const rl::LearnerState p = trained(c, parent, 3);
  const auto removed = evo::remove_body(parent, "front_upper_shin");
  REQUIRE(removed);
  const exp::SignalSources r = exp::signal_sources(parent, removed->child, c);
  CHECK(r.kept_motors == 7);
  CHECK(std::count(r.observation.begin(), r.observation.end(), -1) == 0);  // every remaining signal is the parent's
  const rl::LearnerState kr = exp::inherited_learner(c, parent, removed->child, p, 11, 9, 0);
  CHECK(kr.obs_dim == p.obs_dim - 3);
  for (int col = 0; col < kr.obs_dim; ++col)
    CHECK(kr.policy.actor.layers[0].weight.col(col) == p.policy.actor.layers[0].weight.col(r.observation[col]));
  CHECK(kr.policy.actor.layers[1].weight == p.policy.actor.layers[1].weight);  // hidden: the parent's
  CHECK(kr.policy.critic.layers.back().weight == p.policy.critic.layers.back().weight);

  const auto added = evo::add_segment_to(parent, "front_upper_shin", {});
  REQUIRE(added);
  const exp::SignalSources a = exp::signal_sources(parent, added->child, c);
  CHECK(a.kept_motors == 8);
  CHECK(std::count(a.observation.begin(), a.observation.end(), -1) == 3);  // q, dq and last action of the new hinge
  const rl::LearnerState ka = exp::inherited_learner(c, parent, added->child, p, 11, 9, 0);
  const rl::LearnerState fresh = exp::make_learner(c, ka.obs_dim, ka.act_dim, 11, 9, std::nullopt)->state();
  for (int col = 0; col < ka.obs_dim; ++col) {
    const auto& w = ka.policy.actor.layers[0].weight;
    if (a.observation[col] < 0) {
      CHECK(w.col(col) == fresh.policy.actor.layers[0].weight.col(col));
      CHECK(ka.obs_stats.mean[col] == 0.0);
      CHECK(ka.adam.m.actor.layers[0].weight.col(col).isZero());
    } else {
      CHECK(w.col(col) == p.policy.actor.layers[0].weight.col(a.observation[col]));
    }
  }
  const auto& out = ka.policy.actor.layers.back();
  for (int row = 0; row < ka.act_dim; ++row) {
    if (a.action[row] < 0) {
      CHECK(out.weight.row(row) == fresh.policy.actor.layers.back().weight.row(row));
      CHECK(ka.policy.log_std(row) == fresh.policy.log_std(row));
    } else {
      CHECK(out.weight.row(row) == p.policy.actor.layers.back().weight.row(a.action[row]));
      CHECK(out.bias(row) == p.policy.actor.layers.back().bias(a.action[row]));
    }
  }
  // Another config's network does not fit: refused, not mixed.
  const exp::Config wide = smoke_config({"ppo.hidden=[32, 32]"});
  const rl::LearnerState other = exp::make_learner(wide, p.obs_dim, p.act_dim, 1, 1, std::nullopt)->state();
  CHECK_THROWS_AS(rl::inherit_learner(other, fresh, a.observation, a.action), std::invalid_argument);
}

TEST_CASE("a Lamarckian trial starts every mutant from its parent's controller", "[exp][inheritance][trial]") {
  for (const int controllers : {1, 2}) {
    INFO("controllers " << controllers);
    // 3 generations of 6 (smaller than the config's 6 of 8, for the sanitizer build's time): mutants in 1 and 2.
    const exp::Config c = smoke_config({"snapshots.keep=\"all\"", "experiment.generations=3", "experiment.population=6",
                                        "experiment.controllers_per_body=" + std::to_string(controllers)});
    const std::uint64_t seed = exp::read_seed_list(c.experiment.seeds_path()).at(0);
    const fs::path dir = fresh_dir("exp_inheritance_trial");
    exp::ThreadDispatcher pool(2);
    REQUIRE(exp::run_trial(c, 0, seed, dir.string(), pool, {}).complete);
    int children = 0;
    for (int g = 1; g < c.experiment.generations; ++g) {
      // The state at generation g's start: parents' trained controllers, mutants' inherited ones.
      const io::TrialSnapshot at = io::read_snapshot_file((dir / fmt::format("snapshots/gen_{:03}.bin", g)).string()).snapshot;
      auto learner = [](const io::TrialSnapshot& s, std::uint64_t id, int k) -> const rl::LearnerState* {
        for (const io::ControllerLearner& l : s.learners)
          if (l.individual == id && l.controller == k) return &l.learner;
        return nullptr;
      };
      for (const evo::Individual& ind : at.population) {
        if (ind.age != 0) continue;
        const auto parent = std::find_if(at.population.begin(), at.population.end(), [&](const evo::Individual& p) {
          return static_cast<std::int64_t>(p.id) == ind.parent_id;
        });
        REQUIRE(parent != at.population.end());
        // The parent's controller after generation g - 1: its only one, or its best (slot 0 now).
        const rl::LearnerState* p = learner(at, parent->id, 0);
        REQUIRE(p);
        CHECK(p->episodes > 0);
        for (int k = 0; k < controllers; ++k) {
          const rl::LearnerState* got = learner(at, ind.id, k);
          REQUIRE(got);
          CHECK(got->episodes == 0);
          CHECK(*got == exp::inherited_learner(c, parent->morphology, ind.morphology, *p, seed, ind.id, k));
        }
        if (controllers == 2) CHECK_FALSE(learner(at, ind.id, 0)->action_stream == learner(at, ind.id, 1)->action_stream);
        ++children;
      }
    }
    CHECK(children >= 4);
    fs::remove_all(dir);
  }
}

TEST_CASE("a Lamarckian trial gives the same files on 1 and 2 threads and across a stop", "[exp][inheritance][trial]") {
  const exp::Config c = smoke_config({"experiment.generations=3", "experiment.population=6"});
  const std::uint64_t seed = exp::read_seed_list(c.experiment.seeds_path()).at(1);
  const fs::path root = fresh_dir("exp_inheritance_threads");
  erl2d::test::require_same_trial_three_ways(c, 1, seed, root, 17,  // the stop: inside generation 1 (12 per generation)
                                             {"generations.csv", "episodes.csv", "snapshot.bin", "best/gen_002.xml"});
  // Inheritance changes the results: the Darwinian trial of the same config differs from generation 1 on.
  const exp::Config darwin =
      smoke_config({"experiment.generations=3", "experiment.population=6", "experiment.inheritance=\"darwinian\""});
  exp::ThreadDispatcher two(2);
  exp::run_trial(darwin, 1, seed, (root / "darwin").string(), two, {});
  CHECK(slurp(root / "darwin" / "generations.csv") != slurp(root / "one" / "generations.csv"));
  fs::remove_all(root);
}

TEST_CASE("experiment.inheritance: omitted while darwinian, validated naming the key", "[exp][inheritance][config]") {
  const exp::Config base = exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml");
  const exp::Config darwin = exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml", {"experiment.inheritance=\"darwinian\""});
  CHECK(exp::to_toml(darwin) == exp::to_toml(base));
  CHECK(exp::config_hash(darwin) == exp::config_hash(base));
  const exp::Config lam = exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml", {"experiment.inheritance=\"lamarckian\""});
  CHECK_THAT(exp::to_toml(lam), Contains("inheritance = \"lamarckian\""));
  CHECK(exp::config_hash(lam) != exp::config_hash(base));
  try {
    exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke-rl-only.toml", {"experiment.inheritance=\"lamarckian\""});
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("experiment.inheritance") && Contains("rl-only"));
  }
  CHECK_THROWS_WITH(exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml", {"experiment.inheritance=\"baldwinian\""}),
                    Contains("experiment.inheritance") && Contains("lamarckian"));
}
