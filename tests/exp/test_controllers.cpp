// Several controllers per body (experiment.controllers_per_body) at the exp level: the best-of
// rule and its tie rule on crafted fitnesses, the key's default leaving configs and their hash
// as they were, controller 0's streams being the one-controller trial's, K = 1 written out as a
// trial without the key (every file, the snapshot included), and a K = 2 trial giving the same
// files on 1 and 3 threads and across stops between and inside generations.
#include <catch2/catch.hpp>

#include <algorithm>

#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "core/error.h"
#include "exp/config.h"
#include "exp/controller_choice.h"
#include "exp/controller_streams.h"
#include "exp/evaluation.h"
#include "exp/seed_list.h"
#include "exp/train_episode.h"
#include "exp/trial.h"
#include "io/snapshot_file.h"
#include "io/snapshot_format.h"
#include "io/snapshot_payload.h"
#include "runfolder/controller_row.h"
#include "runfolder/csv_table.h"
#include "runfolder/generation_row.h"
#include "support/files.h"

namespace fs = std::filesystem;
using namespace erl2d;
using erl2d::test::fresh_dir;
using erl2d::test::slurp;
using Catch::Matchers::Contains;

namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();

const char* const kFiles[] = {"generations.csv", "episodes.csv",    "failures.csv",     "manifest.json",
                              "config.toml",     "best/gen_002.xml", "snapshot.bin"};

exp::Config smoke(int controllers) {
  return exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml",
                          {"experiment.controllers_per_body=" + std::to_string(controllers)});
}
std::uint64_t seed_of(const exp::Config& c) { return exp::read_seed_list(c.experiment.seeds_path()).at(0); }

void require_same_files(const fs::path& a, const fs::path& b, bool controllers) {
  for (const char* f : kFiles) {
    INFO(f);
    const std::string ref = slurp(a / f);
    REQUIRE(!ref.empty());
    CHECK(slurp(b / f) == ref);
  }
  if (controllers) {
    const std::string ref = slurp(a / "controllers.csv");
    REQUIRE(!ref.empty());
    CHECK(slurp(b / "controllers.csv") == ref);
  }
}

}  // namespace

TEST_CASE("best_controller: the highest fitness, NaN lowest, ties to the lower index", "[exp][controllers]") {
  using exp::best_controller;
  CHECK(best_controller(std::vector<double>{1.5}) == 0);
  CHECK(best_controller(std::vector<double>{1.0, 2.0, 0.5}) == 1);
  CHECK(best_controller(std::vector<double>{1.0, 2.0, 2.0}) == 1);       // a tie: the lower index
  CHECK(best_controller(std::vector<double>{3.0, -1.0, 3.0}) == 0);
  CHECK(best_controller(std::vector<double>{-0.0, 0.0}) == 0);           // +0 == -0: a tie
  CHECK(best_controller(std::vector<double>{0.0, -0.0}) == 0);
  CHECK(best_controller(std::vector<double>{kNan, -5.0}) == 1);          // a failed controller never wins
  CHECK(best_controller(std::vector<double>{-5.0, kNan, -4.0}) == 2);
  CHECK(best_controller(std::vector<double>{kNan, kNan, kNan}) == 0);    // all failed: the first (fitness NaN)
  CHECK(best_controller(std::vector<double>{-std::numeric_limits<double>::infinity(), kNan}) == 0);
  CHECK_THROWS(best_controller(std::vector<double>{}));
}

TEST_CASE("controllers_per_body: omitted while 1, in the hash otherwise, validated naming the key",
          "[exp][controllers][config]") {
  const exp::Config base = exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml");
  CHECK(base.experiment.controllers_per_body == 1);
  const exp::Config one = smoke(1), two = smoke(2);
  CHECK(exp::to_toml(one) == exp::to_toml(base));
  CHECK(exp::config_hash(one) == exp::config_hash(base));
  CHECK(exp::to_toml(base).find("controllers_per_body") == std::string::npos);
  CHECK_THAT(exp::to_toml(two), Contains("controllers_per_body = 2"));
  CHECK(exp::config_hash(two) != exp::config_hash(base));
  for (const char* bad : {"0", "17", "-1"}) {
    INFO(bad);
    try {
      smoke(std::stoi(bad));
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Contains("experiment.controllers_per_body"));
    }
  }
}

TEST_CASE("controller 0 uses the one-controller streams, the others streams of their own", "[exp][controllers]") {
  const std::uint64_t seed = 0xfeed, id = 7;
  const rl::LearnerSeeds today = exp::learner_seeds(seed, {id}), zero = exp::controller_seeds(seed, id, 0),
                         one = exp::controller_seeds(seed, id, 1), two = exp::controller_seeds(seed, id, 2);
  CHECK(zero.init.state() == today.init.state());
  CHECK(zero.actions.state() == today.actions.state());
  CHECK(zero.minibatch.state() == today.minibatch.state());
  CHECK(exp::controller_reset_stream(seed, id, 0, 3).state() == Stream(seed, Purpose::kEnvReset, {id, 3}).state());
  for (const rl::LearnerSeeds* s : {&one, &two}) {
    CHECK(!(s->init.state() == today.init.state()));
    CHECK(!(s->actions.state() == today.actions.state()));
    CHECK(!(s->minibatch.state() == today.minibatch.state()));
  }
  CHECK(!(one.init.state() == two.init.state()));
  CHECK(!(exp::controller_reset_stream(seed, id, 1, 3).state() == exp::controller_reset_stream(seed, id, 2, 3).state()));
  CHECK(!(exp::controller_reset_stream(seed, id, 1, 3).state() == exp::controller_reset_stream(seed, id, 1, 4).state()));
}

TEST_CASE("controllers_per_body = 1 writes what a trial without the key writes", "[exp][controllers][trial]") {
  const exp::Config base = exp::load_config(ERL2D_SOURCE_DIR "/configs/smoke.toml"), one = smoke(1);
  const fs::path root = fresh_dir("exp_controllers_one");
  exp::ThreadDispatcher pool(2);
  exp::run_trial(base, 0, seed_of(base), (root / "base").string(), pool, {});
  exp::run_trial(one, 0, seed_of(one), (root / "one").string(), pool, {});
  require_same_files(root / "base", root / "one", false);
  CHECK_FALSE(fs::exists(root / "one" / "controllers.csv"));
  // A one-controller snapshot is format version 3, as before version 4 existed.
  const std::string snap = slurp(root / "one" / "snapshot.bin");
  const io::LoadedSnapshot loaded = io::read_snapshot_file((root / "one" / "snapshot.bin").string());
  CHECK(loaded.snapshot.controllers == 1);
  CHECK(std::all_of(loaded.snapshot.learners.begin(), loaded.snapshot.learners.end(),
                    [](const io::ControllerLearner& c) { return c.controller == 0; }));
  CHECK(io::encode_snapshot(loaded.snapshot) == snap);
  CHECK(io::encode_payload(loaded.snapshot).substr(1, 4) == std::string("\x03\0\0\0", 4));
  fs::remove_all(root);
}

TEST_CASE("controllers_per_body = 2: the same files on 1 and 3 threads and across stops", "[exp][controllers][trial]") {
  const exp::Config config = smoke(2);
  const std::uint64_t seed = seed_of(config);
  const fs::path root = fresh_dir("exp_controllers_two");
  exp::ThreadDispatcher one(1), three(3);
  const exp::TrialSummary a = exp::run_trial(config, 0, seed, (root / "one").string(), one, {});
  CHECK(a.complete);
  exp::run_trial(config, 0, seed, (root / "three").string(), three, {});
  require_same_files(root / "one", root / "three", true);

  // Stopped after a generation, then inside one (after 3 more episodes: in generation 1), resumed.
  exp::StopRule after_one;
  after_one.after_generations = 1;
  CHECK(exp::run_trial(config, 0, seed, (root / "resumed").string(), three, {}, after_one).stopped);
  exp::StopRule inside;
  inside.after_episodes = 3;
  std::string warning;
  const exp::TrialSummary mid = exp::resume_trial((root / "resumed").string(), one, {}, inside, warning);
  CHECK(mid.stopped);
  CHECK(mid.episodes_in_generation > 0);
  const io::LoadedSnapshot part = io::load_latest_snapshot((root / "resumed").string());
  CHECK(part.snapshot.controllers == 2);
  CHECK(part.snapshot.generation_episodes.size() == 2u * config.experiment.population);
  // It round-trips through the format (version 4) bit for bit.
  CHECK(io::decode_snapshot(io::encode_snapshot(part.snapshot), "test") == part.snapshot);
  const std::string payload = io::encode_payload(part.snapshot);
  CHECK(payload.substr(1, 4) == std::string("\x04\0\0\0", 4));  // TrialSnapshot version 4, after cereal's flag
  // A controller index outside [0, K) is refused: by the writer, and by the reader naming what is wrong.
  io::TrialSnapshot bad = part.snapshot;
  REQUIRE(bad.learners.back().controller == 1);
  bad.learners.back().controller = 2;
  CHECK_THROWS_AS(io::encode_payload(bad), std::invalid_argument);
  bad.controllers = 3;  // written as 3 controllers per body, then that count patched back to 2
  std::string bytes = io::encode_payload(bad);
  const std::string good = io::encode_payload(part.snapshot);
  const auto at = static_cast<std::size_t>(std::mismatch(bytes.begin(), bytes.end(), good.begin()).first - bytes.begin());
  REQUIRE(bytes[at] == 3);
  bytes[at] = 2;
  try {
    io::decode_payload(bytes, "bad.bin");
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("bad.bin: corrupt snapshot") && Contains("controller 2 is not in [1, 1]"));
  }
  const exp::TrialSummary rest = exp::resume_trial((root / "resumed").string(), three, {}, {}, warning);
  CHECK(rest.complete);
  require_same_files(root / "one", root / "resumed", true);

  // The records agree: generations.csv reports each individual's best controller of controllers.csv.
  const auto gens = runfolder::parse_table<runfolder::GenerationRow>(slurp(root / "one" / "generations.csv"), "g").rows;
  const auto ctl = runfolder::parse_table<runfolder::ControllerRow>(slurp(root / "one" / "controllers.csv"), "c").rows;
  CHECK(ctl.size() == gens.size() * 2 * config.experiment.episodes_per_generation);
  for (const runfolder::GenerationRow& g : gens) {
    std::vector<double> fitness(2, kNan);
    const runfolder::ControllerRow* best = nullptr;  // the best controller's last episode
    for (const runfolder::ControllerRow& c : ctl) {
      if (c.generation != g.generation || c.individual != g.individual) continue;
      fitness[static_cast<std::size_t>(c.controller)] = c.final_x;  // the last episode's stays
      if (c.best == 1) best = &c;
    }
    REQUIRE(best);
    CHECK(best->controller == exp::best_controller(fitness));
    CHECK(best->final_x == g.fitness);
    CHECK(best->episode_return == g.last_return);
    CHECK(best->learner_hash == g.learner_hash);
  }
  // The two controllers differ (their own streams), and the final snapshot holds both.
  CHECK(ctl[0].learner_hash != ctl[config.experiment.episodes_per_generation].learner_hash);
  const io::LoadedSnapshot end = io::load_latest_snapshot((root / "one").string());
  CHECK(end.snapshot.learners.size() == 2u * static_cast<std::size_t>(config.experiment.population));
  fs::remove_all(root);
}
