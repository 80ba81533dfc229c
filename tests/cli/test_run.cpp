#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "runfolder/csv_table.h"
#include "runfolder/episode_row.h"
#include "support/run_cli.h"
#include "support/skip.h"
#include "support/files.h"

using erl2d::test::spit;
using erl2d::test::slurp;
using erl2d::test::fresh_dir;
using erl2d::test::run_cli;
namespace fs = std::filesystem;

TEST_CASE("smoke trials give byte-identical generations.csv on 1 and 2 threads",
          "[cli][run][determinism][whole-run]") {
  const fs::path one = fresh_dir("run_t1"), two = fresh_dir("run_t2");
  const auto a = run_cli("run configs/smoke.toml --trials 0-1 --threads 1 --out " + one.string());
  INFO(a.output);
  REQUIRE(a.code == 0);
  const auto b = run_cli("run configs/smoke.toml --trials 0-1 --threads 2 --out " + two.string());
  INFO(b.output);
  REQUIRE(b.code == 0);
  for (const char* t : {"trial_00", "trial_01"}) {
    const std::string csv1 = slurp(one / t / "generations.csv"), csv2 = slurp(two / t / "generations.csv");
    CHECK(csv1.rfind("generation,individual,parent,age,segments,motors,fitness,last_return,", 0) == 0);
    CHECK(std::count(csv1.begin(), csv1.end(), '\n') == 1 + 3 * 4);
    CHECK(csv1 == csv2);
    CHECK(slurp(one / t / "config.toml") == slurp(two / t / "config.toml"));
    CHECK(fs::exists(one / t / "best" / "gen_002.xml"));
    CHECK(slurp(one / t / "manifest.json").find("\"complete\": true") != std::string::npos);
  }
  CHECK(slurp(one / "trial_00" / "generations.csv") != slurp(one / "trial_01" / "generations.csv"));
  // 3 threads do not divide the population of 4: both trials run at once, sharing the workers.
  const fs::path shared = fresh_dir("run_t3_parallel");
  const auto c = run_cli("run configs/smoke.toml --trials 0-1 --threads 3 --out " + shared.string());
  INFO(c.output);
  REQUIRE(c.code == 0);
  CHECK(c.output.find("2 trials at a time share the 3 worker threads") != std::string::npos);
  for (const char* t : {"trial_00", "trial_01"})
    for (const char* f : {"generations.csv", "episodes.csv", "manifest.json", "snapshot.bin"})
      CHECK(slurp(one / t / f) == slurp(shared / t / f));
  fs::remove_all(shared);
  // Refuses to overwrite results unless told to.
  const auto again = run_cli("run configs/smoke.toml --trials 0 --out " + one.string());
  CHECK(again.code == 2);
  CHECK(again.output.find("--force") != std::string::npos);
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST_CASE("run refuses bad trial sets and configs", "[cli][run]") {
  CHECK(run_cli("run configs/smoke.toml --trials 20 --out /tmp/erl2d_never").code == 2);
  CHECK(run_cli("run no/such.toml").code == 2);
  const auto r = run_cli("run tests/data/config/unknown_key.toml");
  CHECK(r.code == 2);
  CHECK(r.output.find("unknown_key.toml:3:") != std::string::npos);
}

TEST_CASE("a trial stopped after a snapshot and resumed on other threads equals one run straight through",
          "[cli][run][resume][determinism]") {
  const fs::path straight = fresh_dir("resume_straight"), stopped = fresh_dir("resume_stopped");
  REQUIRE(run_cli("run configs/smoke.toml --trials 0-1 --threads 1 --out " + straight.string()).code == 0);
  const auto first = run_cli("run configs/smoke.toml --trials 0-1 --threads 1 --stop-after 1 --out " + stopped.string());
  INFO(first.output);
  REQUIRE(first.code == 75);  // stopped before the end, resumable
  CHECK(first.output.find("erl2d resume " + stopped.string() + " --threads 1\n") != std::string::npos);
  // run refuses a folder holding a snapshot unless told --resume or --force.
  const auto refused = run_cli("run configs/smoke.toml --trials 0 --out " + stopped.string());
  CHECK(refused.code == 2);
  CHECK(refused.output.find("snapshot") != std::string::npos);
  const auto resumed = run_cli("resume " + stopped.string() + " --threads 2");
  INFO(resumed.output);
  REQUIRE(resumed.code == 0);
  for (const char* t : {"trial_00", "trial_01"}) {
    for (const auto& e : fs::recursive_directory_iterator(straight / t)) {
      if (!e.is_regular_file() || e.path().filename() == "timing.csv") continue;  // wall-clock: never equal
      const fs::path rel = fs::relative(e.path(), straight / t);
      INFO(t << "/" << rel.string());
      CHECK(slurp(e.path()) == slurp(stopped / t / rel));
    }
    // save -> load -> save: the inspect text of a snapshot is stable, and resuming a complete
    // trial changes nothing.
    CHECK(run_cli("inspect " + (stopped / t / "snapshot.bin").string()).code == 0);
  }
  const std::string before = slurp(stopped / "trial_00" / "snapshot.bin");
  CHECK(run_cli("resume " + (stopped / "trial_00").string()).code == 0);
  CHECK(slurp(stopped / "trial_00" / "snapshot.bin") == before);
  fs::remove_all(straight);
  fs::remove_all(stopped);
}

TEST_CASE("SIGINT finishes the current episodes, writes the snapshot, says how to resume and exits 75 at once",
          "[cli][run][signal]") {
  const fs::path dir = fresh_dir("sigint");
  // The time from the signal to the exit is measured in the shell: it must be a few seconds at
  // most (an episode of course.toml is 1500 steps, a tenth of a second).
  const std::string cmd = "sh -c '" ERL2D_CLI " run configs/course.toml --out " + dir.string() +
                          " 2>&1 & pid=$!; sleep 2; kill -INT $pid; t0=$(date +%s%N); wait $pid; rc=$?; "
                          "echo exit=$rc ms=$(( ($(date +%s%N) - t0) / 1000000 ))'";
  const auto r = run_cli("", cmd + " #");
  INFO(r.output);
  CHECK(r.output.find("exit=75") != std::string::npos);
  const auto ms_at = r.output.find("ms=");
  REQUIRE(ms_at != std::string::npos);
  CHECK(std::stol(r.output.substr(ms_at + 3)) < 5000);
  CHECK((r.output.find("stopped inside generation") != std::string::npos ||
         r.output.find("stopped after generation") != std::string::npos));
  CHECK(r.output.find("erl2d resume " + dir.string() + "\n") != std::string::npos);  // the run, not one trial
  CHECK(fs::exists(dir / "trial_00" / "snapshot.bin"));
  const auto more = run_cli("resume " + (dir / "trial_00").string() + " --stop-after 1");
  INFO(more.output);
  CHECK(more.code == 75);  // 19 generations are left
  CHECK(more.output.find("erl2d resume " + (dir / "trial_00").string() + "\n") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("trials stopped inside generations and resumed on other threads equal one run straight through",
          "[cli][run][resume][determinism]") {
  // The thesis' task, and one whose health rule ends episodes inside rollouts (the gait columns too).
  const std::string config = GENERATE(as<std::string>{}, "configs/smoke.toml", "configs/smoke-health.toml");
  INFO(config);
  const fs::path straight = fresh_dir("partial_straight"), stopped = fresh_dir("partial_stopped");
  REQUIRE(run_cli("run " + config + " --trials 0 --threads 1 --out " + straight.string()).code == 0);
  // Stops at episode counts that fall inside generations, on 1, 2 and 3 threads.
  const auto first =
      run_cli("run " + config + " --trials 0 --threads 2 --stop-after-episodes 3 --out " + stopped.string());
  INFO(first.output);
  REQUIRE(first.code == 75);
  CHECK(first.output.find("stopped inside generation 0 ") != std::string::npos);
  const fs::path trial = stopped / "trial_00";
  const auto inspect = run_cli("inspect " + (trial / "snapshot.bin").string());
  CHECK(inspect.output.find("\"generation_in_progress\": {\"generation\": 0") != std::string::npos);
  // Exit 75 while a stop leaves the trial unfinished, 0 once it completes.
  for (const auto& [args, code] : {std::pair{" --threads 3 --stop-after-episodes 7", 75},
                                   std::pair{" --threads 1 --stop-after-episodes 2", 75}, std::pair{" --threads 2", 0}}) {
    const auto more = run_cli("resume " + trial.string() + args);
    INFO(args << "\n" << more.output);
    REQUIRE(more.code == code);
  }
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(straight / "trial_00")) {
    if (!e.is_regular_file() || e.path().filename() == "timing.csv") continue;  // wall-clock: never equal
    const fs::path rel = fs::relative(e.path(), straight / "trial_00");
    INFO(rel.string());
    if (rel.filename() != "snapshot.prev.bin") CHECK(slurp(e.path()) == slurp(trial / rel));
    ++files;
  }
  CHECK(files > 10);
  CHECK(slurp(trial / "episodes.csv").rfind(erl2d::runfolder::header_line<erl2d::runfolder::EpisodeRow>() + "\n", 0) == 0);
  fs::remove_all(straight);
  fs::remove_all(stopped);
}

TEST_CASE("[snapshots] every_episodes snapshots inside generations without changing a result",
          "[cli][run][resume][determinism]") {
  const fs::path base = fresh_dir("every_k");
  fs::create_directories(base);
  {
    std::ofstream cfg(base / "every.toml");
    cfg << "[experiment]\nmethod = \"erl\"\ngenerations = 2\npopulation = 3\nepisodes_per_generation = 3\n"
           "morphology = \"" << ERL2D_SOURCE_DIR "/morphologies/antwalker.xml" << "\"\nseeds = \""
        << ERL2D_SOURCE_DIR "/seeds/thesis.txt" << "\"\n[env]\nepisode_steps = 200\n"
           "[snapshots]\nevery_episodes = 4\nkeep = \"all\"\n";
    std::ofstream plain(base / "plain.toml");
    plain << "[experiment]\nmethod = \"erl\"\ngenerations = 2\npopulation = 3\nepisodes_per_generation = 3\n"
             "morphology = \"" << ERL2D_SOURCE_DIR "/morphologies/antwalker.xml" << "\"\nseeds = \""
          << ERL2D_SOURCE_DIR "/seeds/thesis.txt" << "\"\n[env]\nepisode_steps = 200\n";
  }
  const auto every = run_cli("run " + (base / "every.toml").string() + " --threads 2 --out " + (base / "every").string());
  INFO(every.output);
  REQUIRE(every.code == 0);
  REQUIRE(run_cli("run " + (base / "plain.toml").string() + " --out " + (base / "plain").string()).code == 0);
  for (const char* f : {"generations.csv", "episodes.csv", "best/gen_001.xml"})
    CHECK(slurp(base / "every" / "trial_00" / f) == slurp(base / "plain" / "trial_00" / f));
  // The same config hash: [snapshots] never changes results.
  const std::string m1 = slurp(base / "every" / "trial_00" / "manifest.json"),
                    m2 = slurp(base / "plain" / "trial_00" / "manifest.json");
  CHECK(m1.substr(m1.find("config_hash")) .substr(0, 40) == m2.substr(m2.find("config_hash")).substr(0, 40));
  // keep = "all": the state at the start of every generation, and the end.
  for (const char* g : {"gen_000.bin", "gen_001.bin", "gen_002.bin"}) CHECK(fs::exists(base / "every" / "trial_00" / "snapshots" / g));
  const auto start1 = run_cli("inspect " + (base / "every" / "trial_00" / "snapshots" / "gen_001.bin").string());
  CHECK(start1.output.find("\"next_generation\": 1") != std::string::npos);
  CHECK(start1.output.find("\"generation_in_progress\": null") != std::string::npos);
  fs::remove_all(base);
}

TEST_CASE("a version-2 snapshot (results as CSV text, erl2d before the row schema) resumes to the golden",
          "[cli][run][snapshot]") {
  // tests/data/snapshot/v2_smoke_trial0_gen1: `erl2d run configs/smoke.toml --trials 0 --stop-after 1`
  // by the erl2d of commit 506c3dc (TrialSnapshot class version 2).
  const fs::path d = fresh_dir("resume_v2");
  const fs::path trial = d / "trial_00";
  fs::create_directories(trial);
  for (const char* f : {"snapshot.bin", "config.toml"})
    fs::copy_file(fs::path(ERL2D_SOURCE_DIR) / "tests/data/snapshot/v2_smoke_trial0_gen1" / f, trial / f);
  const auto resumed = run_cli("resume " + trial.string());
  INFO(resumed.output);
  REQUIRE(resumed.code == 0);
  const auto verified = run_cli("verify " + trial.string() + " --golden golden/trial-smoke-erl.csv");
  INFO(verified.output);
  CHECK(verified.code == 0);
  CHECK_THAT(verified.output, Catch::Contains("identical"));
  fs::remove_all(d);
}

TEST_CASE("run --set overrides enter config.toml, run.json and a resume of never-started trials",
          "[cli][run][set]") {
  const fs::path d = fresh_dir("run_set");
  const std::string set = " --set experiment.generations=2 --set experiment.selection=keep-best-half";
  const auto straight = run_cli("run configs/smoke.toml --trials 0-1" + set + " --out " + (d / "a").string());
  INFO(straight.output);
  REQUIRE(straight.code == 0);
  const std::string config = slurp(d / "a" / "trial_00" / "config.toml");
  CHECK(config.find("generations = 2") != std::string::npos);
  CHECK(config.find("selection = \"keep-best-half\"") != std::string::npos);
  CHECK(slurp(d / "a" / "run.json").find("\"overrides\": [\"experiment.generations=2\", "
                                         "\"experiment.selection=keep-best-half\"]") != std::string::npos);
  // Trial 1 never started: resume starts it from the config file with the same overrides.
  REQUIRE(run_cli("run configs/smoke.toml --trials 0-1" + set + " --out " + (d / "b").string()).code == 0);
  fs::remove_all(d / "b" / "trial_01");
  const auto resumed = run_cli("resume " + (d / "b").string());
  INFO(resumed.output);
  REQUIRE(resumed.code == 0);
  for (const char* f : {"generations.csv", "episodes.csv", "config.toml"})
    CHECK(slurp(d / "a" / "trial_01" / f) == slurp(d / "b" / "trial_01" / f));
  CHECK(run_cli("run configs/smoke.toml --set experiment.population=x --out " + (d / "c").string()).code == 2);
  fs::remove_all(d);
}

TEST_CASE("a run whose starting body cannot be read records no plan", "[cli][run]") {
  const fs::path d = fresh_dir("run_bad_body");
  std::ofstream(d / "c.toml") << "[experiment]\nmorphology = \"missing.xml\"\nseeds = \"" ERL2D_SOURCE_DIR
                                 "/seeds/thesis.txt\"\n";
  const auto r = run_cli("run " + (d / "c.toml").string() + " --out " + (d / "run").string());
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Catch::Contains("missing.xml"));
  CHECK_FALSE(fs::exists(d / "run" / "run.json"));
  fs::remove_all(d);
}

TEST_CASE("timing.csv records each generation's wall-clock seconds, resumed generations marked", "[cli][run][timing]") {
  const fs::path out = fresh_dir("timing");
  const auto stopped = run_cli("run configs/smoke.toml --stop-after-episodes 11 --out " + out.string());
  REQUIRE(stopped.code == 75);
  REQUIRE(run_cli("resume " + out.string()).code == 0);
  const std::string timing = slurp(out / "trial_00" / "timing.csv");
  INFO(timing);
  const std::regex rows(
      "generation,seconds,resumed,finished_utc\n"
      "0,[0-9]+([.][0-9]{1,3})?,0,20[0-9]{2}-[01][0-9]-[0-3][0-9]T[0-2][0-9]:[0-5][0-9]:[0-6][0-9]Z\n"
      "1,[0-9]+([.][0-9]{1,3})?,1,[-0-9T:Z]{20}\n"
      "2,[0-9]+([.][0-9]{1,3})?,0,[-0-9T:Z]{20}\n");
  CHECK(std::regex_match(timing, rows));
  // A timing.csv that does not read (edited by hand) never stops a trial: it is kept aside.
  const fs::path again = fresh_dir("timing_bad");
  REQUIRE(run_cli("run configs/smoke.toml --stop-after 1 --out " + again.string()).code == 75);
  spit(again / "trial_00" / "timing.csv", "generation,seconds\nnot a row\n");
  REQUIRE(run_cli("resume " + again.string()).code == 0);
  CHECK(slurp(again / "trial_00" / "timing.csv.unreadable") == "generation,seconds\nnot a row\n");
  CHECK(std::regex_search(slurp(again / "trial_00" / "timing.csv"), std::regex("^generation,seconds,resumed,finished_utc\n1,")));
  fs::remove_all(out);
  fs::remove_all(again);
}

TEST_CASE("a multi-trial run's progress lines give the whole run's ETA", "[cli][run][progress][whole-run]") {
  const fs::path out = fresh_dir("run_eta");
  const auto r = run_cli("run configs/smoke.toml --trials 0-2 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(std::regex_search(r.output, std::regex(R"(trial 0 generation 0 done \(1 of 3, [0-9.]+ s elapsed, ETA [0-9]+ s; run: 0 of 3 trials done, ETA [0-9]+ s\))")));
  CHECK(r.output.find("; run: 1 of 3 trials done, ETA ") != std::string::npos);
  CHECK(r.output.find("trial 2 generation 2 done (3 of 3, ") != std::string::npos);
  CHECK(r.output.find("; run: 3 of 3 trials done, ETA 0 s)") != std::string::npos);
  // One trial: its own ETA is the run's, no second one.
  const auto one = run_cli("run configs/smoke.toml --trials 0 --force --out " + out.string());
  CHECK(one.output.find("; run: ") == std::string::npos);
  fs::remove_all(out);
}

TEST_CASE("the run's first line shows its --set overrides", "[cli][run][set]") {
  const fs::path out = fresh_dir("run_header");
  const auto r = run_cli("run configs/smoke.toml --set experiment.population=6 --set experiment.generations=2 --out " +
                         out.string());
  REQUIRE(r.code == 0);
  CHECK(r.output.rfind("erl2d run configs/smoke.toml --set experiment.population=6 --set experiment.generations=2: "
                       "erl x 2 generations x 6 individuals x 2 episodes of 200 steps, ",
                       0) == 0);
  fs::remove_all(out);
}

TEST_CASE("resume's run progress counts the trials that were complete before it", "[cli][run][progress]") {
  const fs::path out = fresh_dir("resume_eta");
  REQUIRE(run_cli("run configs/smoke.toml --trials 0 --out " + out.string()).code == 0);
  REQUIRE(run_cli("run configs/smoke.toml --trials 1 --stop-after 1 --out " + out.string()).code == 75);
  const auto r = run_cli("resume " + out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(r.output.find("trial  0: complete (generations 0-2)") != std::string::npos);
  CHECK(std::regex_search(r.output, std::regex(R"(trial 1 generation 1 done \(2 of 3, [0-9.]+ s elapsed, ETA [0-9]+ s; run: 1 of 2 trials done, ETA [0-9]+ s\))")));
  CHECK(r.output.find("run: 0 of 2 trials done") == std::string::npos);
  fs::remove_all(out);
}

TEST_CASE("progress on a terminal is one line redrawn, under mpirun or srun a line per generation",
          "[cli][run][progress]") {
  // script(1) needs a pseudo-terminal to give (a chroot or container may have no /dev/pts).
  if (run_shell("script -qec 'test -t 1' /dev/null").code != 0)
    ERL2D_SKIP("no pseudo-terminal here (script(1) of util-linux could not give one)");
  const fs::path out = fresh_dir("run_tty");
  // script(1) gives erl2d a pseudo-terminal, as a desk or OpenMPI's mpirun does.
  auto on_a_terminal = [&](const std::string& env) {
    return run_shell("cd '" ERL2D_SOURCE_DIR "' && script -qec \"" + env + " '" ERL2D_CLI
                     "' run configs/smoke.toml --force --out " + out.string() + "\" /dev/null");
  };
  const auto desk = on_a_terminal("");
  REQUIRE(desk.code == 0);
  CHECK(desk.output.find('\r') != std::string::npos);
  for (const char* launcher : {"OMPI_COMM_WORLD_SIZE=1", "SLURM_STEP_ID=0"}) {
    const auto logged = on_a_terminal(std::string("env ") + launcher);
    INFO(launcher << ": " << logged.output);
    REQUIRE(logged.code == 0);
    // script(1) turns each line break into \r\n; no \r stands alone.
    CHECK(std::regex_search(logged.output, std::regex("\r[^\n]")) == false);
    CHECK(logged.output.find("  trial 0 generation 1 done (2 of 3, ") != std::string::npos);
  }
  fs::remove_all(out);
}
