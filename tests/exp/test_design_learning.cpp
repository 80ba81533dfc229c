// Design learning (experiment.design_learning = "reinforce"): scaling a body's segments (factor
// 1 changes nothing, a factor scales exactly what reshape scales and is clamped to its bounds, a
// sphere's length is unapplied), the REINFORCE step on crafted numbers, the distribution's parts
// round-tripping and refused when wrong, the fitness episode on the mean body and the others on
// samples, and a trial on 1 and 2 threads, across a stop inside a generation and replayed bit for
// bit, with its learned best body; [design] left out while default.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "core/det_math.h"
#include "core/error.h"
#include "evo/design_scale.h"
#include "exp/config.h"
#include "exp/design_learning.h"
#include "exp/episode_runner.h"
#include "exp/evaluation.h"
#include "exp/replay.h"
#include "exp/seed_list.h"
#include "exp/trial.h"
#include "io/snapshot_file.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/without_locations.h"
#include "support/files.h"
#include "support/trial_three_ways.h"

namespace fs = std::filesystem;
using namespace erl2d;
using erl2d::test::fresh_dir;
using erl2d::test::slurp;
using Catch::Matchers::Contains;

namespace {

exp::Config design_config(std::vector<std::string> sets = {}) {
  return exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke-design.toml", sets);
}
morph::Morphology design_antwalker() { return morph::read_morphology(ERL2D_SOURCE_DIR "/morphologies/antwalker.xml", {}); }

double design_capsule_length(const morph::Geom& g) { return std::hypot(g.to.x - g.from.x, g.to.z - g.from.z); }

}  // namespace

TEST_CASE("scale_segments: factor 1 keeps the body, a factor scales length or radius within bounds",
          "[exp][design]") {
  const exp::Config c = design_config();
  const morph::Morphology base = design_antwalker();
  const std::size_t n = 2 * static_cast<std::size_t>(morph::count_segments(base.root));
  REQUIRE(n == 26);
  std::vector<double> ones(n, 1.0);
  const evo::ScaledBody same = evo::scale_segments(base, ones, c.mutation, c.morph);
  CHECK(morph::write_morphology(same.body) == morph::write_morphology(base));
  CHECK(std::count(same.applied.begin(), same.applied.end(), true) == 0);
  // The torso (segment 0) is a sphere: no length; its radius scales.
  std::vector<double> f = ones;
  f[0] = 1.2;  // torso length: unapplied
  f[1] = 1.2;  // torso radius 0.25 -> 0.3 (radius_max 0.3)
  f[2 * 2] = 1.5;  // segment 2 (front_upper_thigh) length
  f[2 * 2 + 1] = 0.1;  // its radius 0.08 x 0.1 = 0.008: clamped to radius_min 0.02
  const evo::ScaledBody s = evo::scale_segments(base, f, c.mutation, c.morph);
  CHECK_FALSE(s.applied[0]);
  CHECK(s.applied[1]);
  CHECK(s.applied[4]);
  CHECK(s.applied[5]);
  CHECK(s.body.root.geoms[0].radius == Approx(0.3));
  const morph::Body& thigh = s.body.root.children[0].children[0];
  REQUIRE(thigh.name == "front_upper_thigh");
  CHECK(design_capsule_length(thigh.geoms[0]) == Approx(1.5 * design_capsule_length(base.root.children[0].children[0].geoms[0])));
  CHECK(thigh.geoms[0].radius == Approx(c.mutation.radius_min));
  CHECK(thigh.children[0].pos.x == Approx(thigh.geoms[0].to.x));  // the shin moved with the thigh's end
  CHECK_THROWS_AS(evo::scale_segments(base, std::vector<double>(n - 1, 1.0), c.mutation, c.morph), std::invalid_argument);
  std::vector<double> bad = ones;
  bad[3] = 0;
  CHECK_THROWS_AS(evo::scale_segments(base, bad, c.mutation, c.morph), std::invalid_argument);
}

TEST_CASE("the design's REINFORCE step on crafted numbers", "[exp][design]") {
  const exp::DesignParams p;
  exp::DesignDistribution d(2, p);
  CHECK(d.mean() == std::vector<double>{0, 0});
  CHECK(d.log_std()[0] == det::log(0.1));
  const std::vector<bool> both{true, true}, first{true, false};
  d.update(std::vector<double>{0.1, -0.1}, both, 100.0, p);  // the first return only sets the baseline
  CHECK(d.mean() == std::vector<double>{0, 0});
  // R = 102, b = 100, v = 0: A = 2 / sqrt(1) = 2; mu_0 += 0.2 * 2 * 0.1; sigma: (0.01/0.01 - 1) = 0.
  d.update(std::vector<double>{0.1, 0.2}, first, 102.0, p);
  CHECK(d.mean()[0] == Approx(0.04));
  CHECK(d.mean()[1] == 0.0);  // unapplied: unchanged
  CHECK(d.log_std()[0] == Approx(det::log(0.1)));
  // A larger deviation widens sigma, a smaller one narrows it; the clamps hold.
  exp::DesignDistribution w(1, p);
  w.update(std::vector<double>{0.0}, first, 0.0, p);
  w.update(std::vector<double>{0.3}, first, 10.0, p);  // A = 3 (clamped), (z - mu)^2 / sigma^2 = 9
  CHECK(w.log_std()[0] == Approx(std::min(det::log(0.3), det::log(0.1) + 0.1 * 3 * 8 / 2)));
  CHECK(w.mean()[0] == Approx(0.18));
  for (int i = 0; i < 50; ++i) w.update(std::vector<double>{0.7}, first, 1000.0 * (i + 2), p);
  CHECK(w.mean()[0] <= p.max_log_factor);
  CHECK(std::exp(w.log_std()[0]) <= p.max_std + 1e-12);
}

TEST_CASE("the design's parts round-trip, and wrong ones are refused", "[exp][design]") {
  const exp::DesignParams p;
  exp::DesignDistribution d(4, p);
  d.update(std::vector<double>{0.1, 0.1, 0.1, 0.1}, std::vector<bool>(4, true), 5, p);
  d.update(std::vector<double>{0.2, 0.0, -0.1, 0.1}, std::vector<bool>(4, true), 9, p);
  rl::LearnerState s;
  s.parts.push_back({"iteration_returns", {1.0}});  // an algorithm's own part stays
  d.store(s);
  d.store(s);  // replaced, not doubled
  CHECK(s.parts.size() == 4);
  const exp::DesignDistribution back = exp::DesignDistribution::from_state(s, 4, p);
  CHECK(back.mean() == d.mean());
  CHECK(back.log_std() == d.log_std());
  CHECK_THROWS_WITH(exp::DesignDistribution::from_state(s, 6, p), Contains("4 factors") && Contains("6"));
  rl::LearnerState partial = s;
  partial.parts.pop_back();
  CHECK_THROWS_AS(exp::DesignDistribution::from_state(partial, 4, p), InputError);
  rl::LearnerState none;
  CHECK(exp::DesignDistribution::from_state(none, 4, p).mean() == std::vector<double>(4, 0.0));
}

TEST_CASE("sampled bodies for training, the mean body for the fitness episode", "[exp][design]") {
  const exp::Config c = design_config();
  const morph::Morphology base = design_antwalker();
  exp::EpisodeRunner run(base, c, 7, 3, std::nullopt);
  const sim::Model genome = sim::compile(base, c.sim, 7);
  std::vector<float> first_masses;
  for (int e = 0; e < 3; ++e) {
    const exp::EpisodeRecord r = run.run_episode();
    REQUIRE(r.failure.empty());
    const sim::Model& m = run.model();
    if (e < 2) {
      CHECK(m.total_mass != genome.total_mass);  // a sample
    } else {
      // Episode 2 is the evaluation's last (3 per generation): the mean body, from the learned mean.
      const rl::LearnerState s = run.learner_state();
      const morph::Morphology mean = exp::learned_body(base, s, c.design, c.mutation, c.morph);
      CHECK(m.total_mass == sim::compile(mean, c.sim, 7).total_mass);
      CHECK(rl::find_part(s, "design_mean"));
      CHECK(r.learner_hash == rl::hash_learner_state(s));  // the hash covers the design
    }
  }
  // Without design learning the runner's body is the genome in every episode.
  const exp::Config plain = design_config({"experiment.design_learning=\"none\""});
  exp::EpisodeRunner fixed(base, plain, 7, 3, std::nullopt);
  fixed.run_episode();
  CHECK(fixed.model().total_mass == genome.total_mass);
  CHECK(fixed.learner_state().parts.empty());
}

TEST_CASE("a design-learning trial: 1 and 2 threads, a stop inside a generation, replays and the learned body",
          "[exp][design][trial]") {
  const exp::Config c = design_config({"snapshots.keep=\"all\""});
  const std::uint64_t seed = exp::read_seed_list(c.experiment.seeds_path()).at(0);
  const fs::path root = fresh_dir("exp_design_trial");
  erl2d::test::require_same_trial_three_ways(c, 0, seed, root, 17,
                                             {"generations.csv", "episodes.csv", "snapshot.bin", "best/gen_002.xml"});
  // The best body of generation 1 is its learned mean body, not its genome, and it is valid.
  const io::TrialSnapshot at2 = io::read_snapshot_file((root / "one" / "snapshots" / "gen_002.bin").string()).snapshot;
  const morph::Morphology best = morph::read_morphology((root / "one" / "best" / "gen_001.xml").string(), c.morph);
  bool found = false;
  for (const evo::Individual& ind : at2.population) {
    const rl::LearnerState* l = io::find_learner(at2, ind.id);
    if (!l) continue;
    if (morph::write_morphology(morph::without_locations(exp::learned_body(ind.morphology, *l, c.design, c.mutation, c.morph))) ==
        morph::write_morphology(morph::without_locations(best)))
      found = true;
  }
  CHECK(found);
  // Generation 1's evaluation replays bit for bit from its snapshot (sampled bodies, then the mean's).
  const io::TrialSnapshot at1 = io::read_snapshot_file((root / "one" / "snapshots" / "gen_001.bin").string()).snapshot;
  exp::EvaluationTask task;
  task.trial_seed = seed;
  task.individual = at1.population[0].id;
  task.morphology = at1.population[0].morphology;
  if (const rl::LearnerState* l = io::find_learner(at1, task.individual)) task.learner = *l;
  task.episodes = c.experiment.episodes_per_generation;
  const exp::Replay replay = exp::replay_evaluation(task, c, 8);
  const exp::EvaluationResult direct = exp::evaluate(task, c, 0, {});
  REQUIRE(replay.episodes.size() == direct.episodes.size());
  for (std::size_t e = 0; e < direct.episodes.size(); ++e) {
    CHECK(replay.episodes[e].learner_hash == direct.episodes[e].learner_hash);
    CHECK(replay.episodes[e].final_x == direct.episodes[e].final_x);
  }
  fs::remove_all(root);
}

TEST_CASE("experiment.design_learning and [design]: omitted while default, validated naming the key",
          "[exp][design][config]") {
  const exp::Config base = exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml");
  const exp::Config none = exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml", {"experiment.design_learning=\"none\"",
                                                                                  "design.init_std=0.1"});
  CHECK(exp::to_toml(none) == exp::to_toml(base));
  CHECK(exp::config_hash(none) == exp::config_hash(base));
  const exp::Config on = design_config({"design.learning_rate=0.5"});
  CHECK_THAT(exp::to_toml(on), Contains("design_learning = \"reinforce\"") && Contains("[design]\nlearning_rate = 0.5\n"));
  CHECK_THROWS_WITH(exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml",
                                     {"experiment.design_learning=\"reinforce\"", "experiment.episodes_per_generation=1"}),
                    Contains("experiment.design_learning") && Contains("episodes_per_generation"));
  CHECK_THROWS_WITH(design_config({"design.init_std=0.5"}), Contains("design.init_std"));
  CHECK_THROWS_WITH(design_config({"design.baseline_decay=1"}), Contains("design.baseline_decay"));
  CHECK_THROWS_WITH(design_config({"experiment.design_learning=\"ha\""}), Contains("experiment.design_learning"));
}
