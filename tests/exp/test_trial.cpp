// The trial loop and the thread dispatcher at the exp level (the CLI tests drive them through
// `erl2d run`): a smoke trial gives byte-identical result files on 1 and 3 threads and when
// stopped after a generation and resumed; the dispatcher returns results by task index whatever
// the thread count, serves concurrent calls, reports every episode once, and honours a pause.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "exp/config.h"
#include "exp/evaluation.h"
#include "exp/seed_list.h"
#include "exp/trial.h"
#include "morph/mjcf_reader.h"
#include "morph/without_locations.h"
#include "support/files.h"
#include "support/configs.h"

namespace fs = std::filesystem;
using namespace erl2d;
using erl2d::test::fresh_dir;
using erl2d::test::slurp;

namespace {

const char* const kResultFiles[] = {"generations.csv", "episodes.csv", "failures.csv", "manifest.json", "config.toml",
                                     "best/gen_002.xml"};

using erl2d::test::smoke_config;
std::uint64_t smoke_seed(const exp::Config& c) { return exp::read_seed_list(c.experiment.seeds_path()).at(0); }

std::vector<exp::EvaluationTask> baseline_tasks(const exp::Config& c, int count, int episodes) {
  const morph::Morphology body =
      morph::without_locations(morph::read_morphology(c.experiment.morphology_path(), c.morph));
  std::vector<exp::EvaluationTask> tasks(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    tasks[static_cast<std::size_t>(i)].trial_seed = 0x1234;
    tasks[static_cast<std::size_t>(i)].individual = static_cast<std::uint64_t>(i);
    tasks[static_cast<std::size_t>(i)].morphology = body;
    tasks[static_cast<std::size_t>(i)].episodes = episodes;
  }
  return tasks;
}

void require_same_results(const std::vector<exp::EvaluationResult>& a, const std::vector<exp::EvaluationResult>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t t = 0; t < a.size(); ++t) {
    REQUIRE(a[t].episodes.size() == b[t].episodes.size());
    for (std::size_t e = 0; e < a[t].episodes.size(); ++e) {
      CHECK(a[t].episodes[e].learner_hash == b[t].episodes[e].learner_hash);
      CHECK(a[t].episodes[e].episode_return == b[t].episodes[e].episode_return);
      CHECK(a[t].episodes[e].final_x == b[t].episodes[e].final_x);
    }
  }
}

}  // namespace

TEST_CASE("run_trial: 1 and 3 threads, and a stop and resume, write the same files", "[exp][trial]") {
  const exp::Config config = smoke_config();
  const std::uint64_t seed = smoke_seed(config);
  const fs::path root = fresh_dir("exp_trial");
  exp::ThreadDispatcher one(1), three(3);
  const exp::TrialSummary a = exp::run_trial(config, 0, seed, (root / "one").string(), one, {});
  CHECK(a.complete);
  CHECK(a.generations == config.experiment.generations);
  CHECK(a.ran == config.experiment.generations);
  const exp::TrialSummary b = exp::run_trial(config, 0, seed, (root / "three").string(), three, {});
  CHECK(b.best_fitness == a.best_fitness);

  exp::StopRule after_one;
  after_one.after_generations = 1;
  const exp::TrialSummary stopped = exp::run_trial(config, 0, seed, (root / "resumed").string(), three, {}, after_one);
  CHECK(stopped.stopped);
  CHECK_FALSE(stopped.complete);
  CHECK(stopped.generations == 1);
  std::string warning;
  const exp::TrialSummary resumed = exp::resume_trial((root / "resumed").string(), one, {}, {}, warning);
  CHECK(warning.empty());
  CHECK(resumed.complete);
  CHECK(resumed.ran == config.experiment.generations - 1);

  for (const char* f : kResultFiles) {
    INFO(f);
    const std::string ref = slurp(root / "one" / f);
    REQUIRE(!ref.empty());
    CHECK(slurp(root / "three" / f) == ref);
    CHECK(slurp(root / "resumed" / f) == ref);
  }
  fs::remove_all(root);
}

TEST_CASE("ThreadDispatcher: results by task index on any thread count, concurrent calls, progress, pause",
          "[exp][dispatch]") {
  exp::Config config = smoke_config();
  config.env.episode_steps = 60;
  const auto tasks = baseline_tasks(config, 5, 2);
  exp::ThreadDispatcher one(1), four(4);
  std::atomic<int> reported{0};
  const auto ref = one.evaluate_all(tasks, config, [&](std::size_t, int, bool) { ++reported; }, nullptr);
  CHECK(reported.load() == 10);  // every episode of every task, once
  for (std::size_t t = 0; t < ref.size(); ++t) {
    REQUIRE(ref[t].episodes.size() == 2);
    CHECK_FALSE(ref[t].failed);
  }
  // Different individuals use different streams, so their results differ: index order matters.
  CHECK(ref[0].episodes[0].learner_hash != ref[1].episodes[0].learner_hash);
  require_same_results(ref, four.evaluate_all(tasks, config, {}, nullptr));

  // Two calls at once share the workers and each gets its own results.
  std::vector<exp::EvaluationResult> x, y;
  std::thread tx([&] { x = four.evaluate_all(tasks, config, {}, nullptr); });
  std::thread ty([&] { y = four.evaluate_all(tasks, config, {}, nullptr); });
  tx.join();
  ty.join();
  require_same_results(ref, x);
  require_same_results(ref, y);

  // A pause set before the call: every task stops at its first episode boundary, so none runs.
  exp::PauseFlag pause{true};
  const auto paused = four.evaluate_all(tasks, config, {}, &pause);
  REQUIRE(paused.size() == tasks.size());
  for (const auto& r : paused) CHECK(r.episodes.empty());
}

TEST_CASE("StopRule::interrupted: a request or a deadline passed", "[exp][trial]") {
  std::atomic<bool> flag{false};
  exp::StopRule r;
  CHECK_FALSE(r.interrupted());
  r.requested = &flag;
  CHECK_FALSE(r.interrupted());
  r.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);
  CHECK_FALSE(r.interrupted());
  flag = true;
  CHECK(r.interrupted());
  flag = false;
  r.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  CHECK(r.interrupted());
}
