// erl2d serve's catalogue: every state a trial can be in, told from its files alone, and a
// trial whose files do not read shown as such while the others read on.
#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "core/utc_time.h"
#include "runfolder/liveness.h"
#include "runfolder/run_plan.h"
#include "runfolder/trial_files.h"
#include "serve/catalog.h"
#include "serve/pages.h"
#include "support/files.h"
#include "support/run_cli.h"

namespace fs = std::filesystem;
using erl2d::serve::TrialState;

namespace {

// A run folder whose trials 0-6 are copies of one smoke trial edited into each state, and whose
// run.json plans a trial 7 that never started.
fs::path states_folder() {
  static const fs::path run = [] {
    const fs::path base = erl2d::test::fresh_dir("serve_catalog_" + std::to_string(::getpid()));
    const auto r = erl2d::test::run_cli("run configs/smoke.toml --trials 0 --out '" + (base / "made").string() + "'");
    REQUIRE(r.code == 0);
    const fs::path states = base / "states";
    fs::create_directories(states);
    for (int k = 0; k <= 6; ++k)
      fs::copy(base / "made" / "trial_00", states / erl2d::runfolder::trial_folder_name(k), fs::copy_options::recursive);
    erl2d::runfolder::RunPlan plan = erl2d::runfolder::read_run_plan((base / "made").string());
    for (int k = 1; k <= 7; ++k) plan.trials.push_back({k, plan.trials.front().seed});
    erl2d::test::spit(states / "run.json", erl2d::runfolder::run_plan_text(plan));
    auto unfinish = [&](int k) {
      const fs::path m = states / erl2d::runfolder::trial_folder_name(k) / "manifest.json";
      std::string text = erl2d::test::slurp(m);
      text.replace(text.find("\"complete\": true"), 16, "\"complete\": false");
      erl2d::test::spit(m, text);
    };
    auto live = [&](int k, long pid, std::int64_t age_ms, const std::string& failed) {
      erl2d::runfolder::Liveness l;
      l.host = erl2d::runfolder::this_host();
      l.pid = pid;
      l.started_utc = "2026-12-25T10:00:00Z";
      l.heartbeat_unix_ms = erl2d::unix_ms_now() - age_ms;
      l.heartbeat_utc = "2026-12-25T10:00:02Z";
      l.failed = failed;
      erl2d::test::spit(states / erl2d::runfolder::trial_folder_name(k) / "liveness.json", erl2d::runfolder::liveness_json(l));
    };
    const pid_t gone = ::fork();
    if (gone == 0) ::_exit(0);
    ::waitpid(gone, nullptr, 0);
    for (int k = 1; k <= 5; ++k) unfinish(k);
    live(1, ::getpid(), 0, "");                    // running: this process
    live(2, ::getpid(), 60'000, "");               // killed: a minute without a heartbeat
    live(3, gone, 0, "");                          // killed: the process is gone
    live(4, ::getpid(), 0, "<b>disk full</b>");    // failed
    erl2d::test::spit(states / "trial_06" / "generations.csv", "not,a,table\n");  // unreadable
    return states;
  }();
  return run;
}

}  // namespace

TEST_CASE("serve tells every state of a trial from its files", "[serve]") {
  erl2d::serve::Catalog catalog({{states_folder().string(), ""}});
  catalog.refresh();
  const auto s = catalog.state();
  REQUIRE(s->runs.size() == 1);
  const erl2d::serve::RunView& run = s->runs[0];
  CHECK(run.error.empty());
  REQUIRE(run.trials.size() == 8);
  const TrialState want[] = {TrialState::kComplete, TrialState::kRunning, TrialState::kKilled, TrialState::kKilled,
                             TrialState::kFailed,   TrialState::kStopped, TrialState::kUnreadable,
                             TrialState::kNotStarted};
  for (int k = 0; k < 8; ++k) {
    INFO("trial " << k << ": " << run.trials[k].detail);
    CHECK(run.trials[k].trial == k);
    CHECK(run.trials[k].state == want[k]);
  }
  CHECK(run.trials[2].detail.find("no heartbeat") != std::string::npos);
  CHECK(run.trials[3].detail.find("ended without a clean stop") != std::string::npos);
  CHECK(run.trials[4].detail.find("<b>disk full</b>") != std::string::npos);
  CHECK(run.trials[6].detail.find("generations.csv") != std::string::npos);
  CHECK(run.trials[5].resume == "erl2d resume " + (states_folder() / "trial_05").string());
  CHECK(run.trials[2].resume == "erl2d resume " + (states_folder() / "trial_02").string());
  CHECK(run.trials[1].resume.empty());  // running: nothing to continue
  CHECK(run.resume.empty());            // trial 1 still runs: resuming the run would collide with it
  CHECK(run.trials[0].generations_done() == 3);

  // The page shows the error as text, not markup.
  const std::string page = erl2d::serve::overview_live(*s);
  CHECK(page.find("&lt;b&gt;disk full&lt;/b&gt;") != std::string::npos);
  CHECK(page.find("<b>disk full") == std::string::npos);
}

TEST_CASE("serve's catalogue version grows only when a trial's files change", "[serve]") {
  const fs::path base = erl2d::test::fresh_dir("serve_catalog_version_" + std::to_string(::getpid()));
  fs::copy(states_folder() / "trial_00", base / "trial_00", fs::copy_options::recursive);
  erl2d::serve::Catalog catalog({{base.string(), "mine"}});
  catalog.refresh();
  const std::uint64_t v = catalog.state()->version;
  catalog.refresh();
  CHECK(catalog.state()->version == v);
  const fs::path m = base / "trial_00" / "manifest.json";
  std::string text = erl2d::test::slurp(m);
  text.replace(text.find("\"complete\": true"), 16, "\"complete\": false");
  erl2d::test::spit(m, text + " ");
  catalog.refresh();
  CHECK(catalog.state()->version == v + 1);
  CHECK(catalog.state()->runs[0].trials[0].state == TrialState::kStopped);
  CHECK(catalog.state()->runs[0].label == "mine");
}

TEST_CASE("serve shows a folder that is no run folder as an error, and the others", "[serve]") {
  const fs::path base = erl2d::test::fresh_dir("serve_catalog_bad_" + std::to_string(::getpid()));
  fs::create_directories(base / "empty");
  erl2d::serve::Catalog catalog({{(base / "missing").string(), ""}, {(base / "empty").string(), ""},
                                 {(states_folder() / "trial_00").string(), ""}});
  catalog.refresh();
  const auto s = catalog.state();
  CHECK(s->runs[0].error.find("no such folder") != std::string::npos);
  CHECK(s->runs[1].error.find("neither a trial folder") != std::string::npos);
  REQUIRE(s->runs[2].trials.size() == 1);
  CHECK(s->runs[2].trials[0].state == TrialState::kComplete);
}
