// Several controllers per body through the command line: a bad controllers_per_body is exit 2
// naming the key; K = 1 given explicitly writes the run a config without the key writes; a
// K = 2 run gives the same bytes on 1, 2 and 3 threads and when stopped (inside a generation
// and by SIGTERM-free --stop-after-episodes) and resumed; replay, report and inspect read it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "support/files.h"
#include "support/run_cli.h"
#include "support/same_trials.h"

using Catch::Matchers::Contains;
using erl2d::test::fresh_dir;
using erl2d::test::require_same_trials;
using erl2d::test::run_cli;
using erl2d::test::slurp;
namespace fs = std::filesystem;

TEST_CASE("a bad controllers_per_body is exit 2 naming the key", "[cli][controllers]") {
  const fs::path d = fresh_dir("controllers_bad");
  for (const char* v : {"0", "17", "2.5", "\"two\""}) {
    INFO(v);
    const auto r = run_cli("run configs/smoke.toml --trials 0 --out " + (d / "run").string() +
                           " --set experiment.controllers_per_body=" + v);
    INFO(r.output);
    CHECK(r.code == 2);
    CHECK_THAT(r.output, Contains("controllers_per_body"));
    CHECK_FALSE(fs::exists(d / "run" / "trial_00" / "generations.csv"));
  }
  const fs::path config = d / "bad.toml";
  std::ofstream(config) << "[experiment]\ncontrollers_per_body = 0\n";
  const auto r = run_cli("train morphologies/antwalker.xml --episodes 1 --seed 1 --config " + config.string());
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Contains("experiment.controllers_per_body") && Contains("bad.toml"));
  fs::remove_all(d);
}

TEST_CASE("controllers_per_body = 1 given explicitly is a run without the key, byte for byte", "[cli][controllers]") {
  const fs::path base = fresh_dir("controllers_base"), one = fresh_dir("controllers_one");
  const auto a = run_cli("run configs/smoke.toml --trials 0-1 --threads 2 --out " + base.string());
  const auto b = run_cli("run configs/smoke.toml --trials 0-1 --threads 2 --out " + one.string() +
                         " --set experiment.controllers_per_body=1");
  INFO(a.output << b.output);
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  CHECK(require_same_trials(base, one, 2) > 20);
  CHECK_FALSE(fs::exists(one / "trial_00" / "controllers.csv"));
  fs::remove_all(base);
  fs::remove_all(one);
}

TEST_CASE("a two-controller run: threads, stops and resumes never change a byte, and replay, report, inspect read it",
          "[cli][controllers][determinism][whole-run]") {
  const fs::path one = fresh_dir("controllers_t1"), two = fresh_dir("controllers_t2"), three = fresh_dir("controllers_t3"),
                 stopped = fresh_dir("controllers_stopped");
  const std::string run = "run configs/smoke-controllers.toml --trials 0-1 --out ";
  for (const auto& [dir, threads] : {std::pair{one, 1}, std::pair{two, 2}, std::pair{three, 3}}) {
    const auto r = run_cli(run + dir.string() + " --threads " + std::to_string(threads));
    INFO(r.output);
    REQUIRE(r.code == 0);
  }
  CHECK(fs::exists(one / "trial_00" / "controllers.csv"));
  CHECK(require_same_trials(one, two, 2) > 20);
  CHECK(require_same_trials(one, three, 2) > 20);

  // Stopped inside a generation (5 episodes: controllers of generation 0 part-way), resumed on
  // another thread count, stopped again, resumed to the end.
  const auto s = run_cli(run + stopped.string() + " --threads 2 --stop-after-episodes 5");
  INFO(s.output);
  REQUIRE(s.code == 75);
  const auto mid = run_cli("resume " + stopped.string() + " --threads 3 --stop-after-episodes 21");
  INFO(mid.output);
  REQUIRE(mid.code == 75);
  const auto rest = run_cli("resume " + stopped.string() + " --threads 1");
  INFO(rest.output);
  REQUIRE(rest.code == 0);
  CHECK(require_same_trials(one, stopped, 2) > 20);

  // replay: the best controller by default (checked against controllers.csv), or another one.
  const fs::path trial = one / "trial_00";
  const auto best = run_cli("replay " + trial.string() + " --generation 2 -o " + (one / "best.svg").string());
  INFO(best.output);
  CHECK(best.code == 0);
  CHECK_THAT(best.output, Contains("bit-identical") && Contains("(its best)"));
  const auto other = run_cli("replay " + trial.string() + " --generation 2 --controller 1 -o " +
                             (one / "c1.svg").string());
  INFO(other.output);
  CHECK(other.code == 0);
  CHECK_THAT(other.output, Contains("controller 1 (as asked)") && Contains("bit-identical"));
  const auto beyond = run_cli("replay " + trial.string() + " --generation 2 --controller 2 -o " +
                              (one / "c2.svg").string());
  CHECK(beyond.code == 2);
  CHECK_THAT(beyond.output, Contains("2 controllers per body"));
  const auto report = run_cli("report " + one.string() + " -o " + (one / "report").string());
  INFO(report.output);
  CHECK(report.code == 0);
  const auto inspect = run_cli("inspect " + (trial / "snapshot.bin").string());
  INFO(inspect.output);
  CHECK(inspect.code == 0);
  CHECK_THAT(inspect.output, Contains("\"controllers_per_body\": 2") && Contains("\"format_version\""));
  for (const fs::path& d : {one, two, three, stopped}) fs::remove_all(d);
}

TEST_CASE("two controllers on bodies that explode: one failure row per controller, fitness nan, fresh learners after",
          "[cli][controllers][numerical]") {
  const fs::path d = fresh_dir("controllers_explode");
  const fs::path config = d / "explode.toml";
  std::ofstream(config) << "[experiment]\ngenerations = 2\npopulation = 3\nepisodes_per_generation = 2\n"
                           "controllers_per_body = 2\nmorphology = \"" ERL2D_SOURCE_DIR
                           "/tests/data/numerical/exploding_antwalker.xml\"\nseeds = \"" ERL2D_SOURCE_DIR
                           "/seeds/thesis.txt\"\n[env]\nepisode_steps = 300\n";
  const auto a = run_cli("run " + config.string() + " --threads 1 --out " + (d / "one").string());
  const auto b = run_cli("run " + config.string() + " --threads 3 --out " + (d / "three").string());
  INFO(a.output << b.output);
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  CHECK(require_same_trials(d / "one", d / "three", 1) > 5);
  const fs::path trial = d / "one" / "trial_00";
  const std::string failures = slurp(trial / "failures.csv"), generations = slurp(trial / "generations.csv");
  CHECK(std::count(failures.begin(), failures.end(), '\n') == 1 + 2 * 3 * 2);  // every controller of every evaluation
  CHECK_THAT(failures, Contains("\n0,0,0,\"controller 0: physics: the ") && Contains("\n0,0,0,\"controller 1: physics: "));
  CHECK(std::count(generations.begin(), generations.end(), '\n') == 1 + 2 * 3);
  CHECK_THAT(generations, Contains(",nan,nan,"));
  // Each evaluation fails in its first episode; the survivors of generation 0 (age 1) start on
  // fresh learners, so their generation-1 episodes are episode 0 again; controller 0 is "best"
  // by the tie rule (all NaN).
  const std::string controllers = slurp(trial / "controllers.csv");
  CHECK(std::count(controllers.begin(), controllers.end(), '\n') == 1 + 2 * 3 * 2);
  CHECK_THAT(controllers, Contains("\n1,0,0,0,nan,nan,0000000000000000,1\n1,0,1,0,nan,nan,0000000000000000,0\n"));
  CHECK_THAT(generations, Contains("\n1,0,-1,1,"));
  fs::remove_all(d);
}
