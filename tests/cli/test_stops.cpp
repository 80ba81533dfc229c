// Stops a scheduler can drive: a SIGTERM or a deadline ends `erl2d run` with exit 75 and the
// command that resumes the whole run; `erl2d resume RUN_DIR` continues every trial run.json
// plans, those never started included, to the bytes of a run never stopped; `erl2d report`
// says how many planned trials are present; a bad run.json is refused with exit 2.
#include <catch2/catch.hpp>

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

TEST_CASE("SIGTERM stops a three-trial run with exit 75 and resume RUN_DIR completes all three byte-identical",
          "[cli][stops][signal][determinism][whole-run]") {
  const fs::path straight = fresh_dir("stops_straight"), stopped = fresh_dir("stops_sigterm");
  const auto s = run_cli("run configs/smoke.toml --trials 0-2 --out " + straight.string());
  INFO(s.output);
  REQUIRE(s.code == 0);
  // The signal goes 50 ms after trial 0 wrote its first snapshot (a smoke trial
  // lasts about half a second), inside its generation 0 normally, so trials 1 and 2 have not
  // started: resume must continue trial 0 inside a generation and start the others.
  const fs::path first = stopped / "trial_00" / "snapshot.bin";
  const std::string cmd = "sh -c '" ERL2D_CLI " run configs/smoke.toml --trials 0-2 --threads 1 --out " +
                          stopped.string() + " 2>&1 & pid=$!; i=0; while [ ! -f " + first.string() +
                          " ] && [ $i -lt 2000 ]; do sleep 0.005; i=$((i+1)); done; sleep 0.05; kill -TERM $pid; wait $pid; "
                          "echo exit=$?'";
  const auto r = run_cli("", cmd + " #");
  INFO(r.output);
  REQUIRE(r.output.find("exit=75") != std::string::npos);
  CHECK_THAT(r.output, Contains("erl2d: stop requested"));
  CHECK_THAT(r.output, Contains("erl2d: stopped: "));
  // The command resumes the whole run (with the --threads given), not one trial.
  CHECK_THAT(r.output, Contains("\n  erl2d resume " + stopped.string() + " --threads 1\n"));
  CHECK(r.output.find("erl2d resume " + (stopped / "trial_00").string()) == std::string::npos);
  const std::string plan = slurp(stopped / "run.json");
  CHECK_THAT(plan, Contains("{\"trial\": 0, \"seed\": ") && Contains("{\"trial\": 2, \"seed\": "));
  if (fs::exists(stopped / "trial_02")) WARN("the signal came late: trial 2 had started (the machine is slow?)");

  const auto resumed = run_cli("resume " + stopped.string() + " --threads 2");
  INFO(resumed.output);
  REQUIRE(resumed.code == 0);
  CHECK(require_same_trials(straight, stopped, 3) > 30);
  fs::remove_all(straight);
  fs::remove_all(stopped);
}

TEST_CASE("resume RUN_DIR starts planned trials that never started as run would and stops exit 75",
          "[cli][stops][resume][determinism]") {
  const fs::path straight = fresh_dir("stops_never_straight"), run = fresh_dir("stops_never");
  REQUIRE(run_cli("run configs/smoke.toml --trials 0-2 --out " + straight.string()).code == 0);
  // --stop-after leaves every trial unfinished: exit 75, no --threads in the command (none given).
  const auto first = run_cli("run configs/smoke.toml --trials 0-2 --stop-after 1 --out " + run.string());
  INFO(first.output);
  REQUIRE(first.code == 75);
  CHECK_THAT(first.output, Contains("0 of 3 trial(s) complete") && Contains("\n  erl2d resume " + run.string() + "\n"));
  // As a job stopped before it reached them leaves them: no folder for trials 1 and 2.
  fs::remove_all(run / "trial_01");
  fs::remove_all(run / "trial_02");
  const auto report = run_cli("report " + run.string() + " -o " + (run / "report").string());
  INFO(report.output);
  CHECK(report.code == 0);
  CHECK_THAT(report.output, Contains(run.string() + ": 1 of 3 planned trials present (0 complete); not started: 1-2"));
  // A stop of the resume (each trial after one generation more): 75 again. Trial 2's folder is
  // empty, as a kill between its creation and the first snapshot leaves it: it starts too.
  fs::create_directories(run / "trial_02");
  const auto part = run_cli("resume " + run.string() + " --stop-after 1");
  INFO(part.output);
  CHECK(part.code == 75);
  CHECK_THAT(part.output, Contains("trial  1: planned, not started yet: starting it from generation 0"));
  CHECK_THAT(part.output, Contains("trial  2: planned, not started yet"));
  const auto rest = run_cli("resume " + run.string());
  INFO(rest.output);
  REQUIRE(rest.code == 0);
  CHECK(require_same_trials(straight, run, 3) > 30);
  const auto done = run_cli("report " + run.string() + " -o " + (run / "report").string());
  CHECK_THAT(done.output, Contains(run.string() + ": 3 of 3 planned trials present (3 complete)"));
  // --stop-after that a trial does not reach before its end is no stop: exit 0.
  const fs::path through = fresh_dir("stops_through");
  CHECK(run_cli("run configs/smoke.toml --trials 0 --stop-after 3 --out " + through.string()).code == 0);
  fs::remove_all(through);
  fs::remove_all(straight);
  fs::remove_all(run);
}

TEST_CASE("a deadline from --stop-after-seconds stops every trial at an episode boundary with exit 75", "[cli][stops]") {
  const fs::path dir = fresh_dir("stops_deadline");
  // course.toml: 20 generations of 50 episodes of 1500 steps, far more than a second.
  const auto r = run_cli("run configs/course.toml --trials 0-1 --stop-after-seconds 1 --threads 2 --out " + dir.string());
  INFO(r.output);
  CHECK(r.code == 75);
  CHECK_THAT(r.output, Contains("trial  0: stopped ") && Contains("with its snapshot written"));
  CHECK_THAT(r.output, Contains("\n  erl2d resume " + dir.string() + " --threads 2\n"));
  CHECK(fs::exists(dir / "trial_00" / "snapshot.bin"));
  // With one trial at a time, trial 1 is never reached.
  CHECK_FALSE(fs::exists(dir / "trial_01"));
  const auto more = run_cli("resume " + dir.string() + " --stop-after-seconds 1");
  INFO(more.output);
  CHECK(more.code == 75);
  CHECK_FALSE(fs::exists(dir / "trial_01"));
  fs::remove_all(dir);
}

TEST_CASE("report says how many planned trials are present and bad run.json files are refused naming them",
          "[cli][stops][report]") {
  const fs::path tmp = fresh_dir("stops_report");
  fs::copy(fs::path(ERL2D_SOURCE_DIR) / "tests/data/report/run_erl", tmp / "run", fs::copy_options::recursive);
  auto plan = [&](const std::string& trials) {
    std::ofstream(tmp / "run" / "run.json")
        << "{\"format\": \"erl2d run plan\", \"version\": 1, \"config\": \"/nowhere/c.toml\",\n"
           "\"config_hash\": \"00112233aabbccdd\", \"trials\": [" << trials << "]}\n";
  };
  auto trial = [](int k) { return "{\"trial\": " + std::to_string(k) + ", \"seed\": \"00000000000000a1\"}"; };
  plan(trial(0) + ", " + trial(1) + ", " + trial(2) + ", " + trial(3) + ", " + trial(5));
  const auto r = run_cli("report " + (tmp / "run").string() + " -o " + (tmp / "out").string());
  INFO(r.output);
  CHECK(r.code == 0);
  const std::string line = (tmp / "run").string() + ": 2 of 5 planned trials present (2 complete); not started: 2-3, 5";
  CHECK_THAT(r.output, Contains(line));
  // report.md stays what the same trials give from a golden set.
  CHECK(slurp(tmp / "out" / "report.md").find("planned") == std::string::npos);
  // Without run.json the report says nothing of plans.
  fs::remove(tmp / "run" / "run.json");
  const auto plain = run_cli("report " + (tmp / "run").string() + " -o " + (tmp / "out").string());
  CHECK(plain.code == 0);
  CHECK(plain.output.find("planned trials") == std::string::npos);

  // Bad plans: report and resume refuse them with exit 2, naming the file and what is wrong.
  plan(trial(1) + ", " + trial(1));
  for (const std::string& cmd : {"report " + (tmp / "run").string() + " -o " + (tmp / "out").string(),
                                 "resume " + (tmp / "run").string()}) {
    const auto bad = run_cli(cmd);
    INFO(cmd << "\n" << bad.output);
    CHECK(bad.code == 2);
    CHECK_THAT(bad.output, Contains("erl2d: error: " + (tmp / "run" / "run.json").string() + ":2: trial 1 is listed twice"));
  }
  // A plan whose trials never started and whose config is gone: resume names run.json and the config.
  fs::remove_all(tmp / "run" / "trial_00");
  fs::remove_all(tmp / "run" / "trial_01");
  plan(trial(0));
  const auto gone = run_cli("resume " + (tmp / "run").string());
  INFO(gone.output);
  CHECK(gone.code == 2);
  CHECK_THAT(gone.output, Contains("run.json: trial(s) 0 never started") && Contains("/nowhere/c.toml"));
  const auto none = run_cli("report " + (tmp / "run").string() + " -o " + (tmp / "out").string());
  CHECK(none.code == 2);
  CHECK_THAT(none.output, Contains("0 of 1 planned trials present"));
  // run into a folder planned with another config: refused, exit 2, nothing written.
  const auto other = run_cli("run configs/smoke.toml --trials 0 --out " + (tmp / "run").string());
  INFO(other.output);
  CHECK(other.code == 2);
  CHECK_THAT(other.output, Contains("run.json: the run was planned with /nowhere/c.toml"));
  CHECK_FALSE(fs::exists(tmp / "run" / "trial_00"));
  fs::remove_all(tmp);
}
