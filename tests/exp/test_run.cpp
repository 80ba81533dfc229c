// A run through the library (exp/run.h), as every front end drives it: the events an observer
// receives (this recorder is the event stream's consumer under test), the start / continue /
// refuse decision with the caller's spelling, and that neither the observer nor the parallel
// count changes a byte of a trial's files.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "exp/evaluation.h"
#include "exp/run.h"
#include "support/files.h"
#include "support/configs.h"

namespace fs = std::filesystem;
using namespace erl2d;
using Catch::Matchers::Contains;
using erl2d::test::fresh_dir;
using erl2d::test::slurp;

namespace {

using erl2d::test::kSmokeConfig;

// Every event as one line, in the order received; checks that calls never overlap.
struct Recorder : exp::RunObserver {
  std::vector<std::string> lines;
  std::map<int, std::size_t> last_done;  // per trial: episodes_done of its latest progress
  std::map<int, std::size_t> total;
  int inside = 0;
  bool overlapped = false;
  struct Enter {
    Recorder& r;
    explicit Enter(Recorder& rec) : r(rec) {
      if (r.inside++ != 0) r.overlapped = true;
    }
    ~Enter() { --r.inside; }
  };

  void trial_started(const exp::TrialStarted& e) override {
    Enter in(*this);
    lines.push_back("started " + std::to_string(e.trial) + (e.kind == exp::TrialStartKind::kResume ? " resume" : " fresh"));
  }
  void progress(const exp::RunProgress& p) override {
    Enter in(*this);
    std::size_t& last = last_done[p.trial.trial];
    if (p.trial.episodes_done != last + 1 && last != 0) lines.push_back("gap");
    if (last == 0) lines.push_back("progress " + std::to_string(p.trial.trial));
    last = p.trial.episodes_done;
    total[p.trial.trial] = p.trial.episodes_total;
    if (p.trial_eta_s < 0 || p.run_eta_s < 0 || p.trials_total < 1) lines.push_back("bad eta");
  }
  void trial_finished(const exp::TrialFinished& e) override {
    Enter in(*this);
    lines.push_back("finished " + std::to_string(e.trial) + (e.summary.complete ? " complete" : " stopped"));
  }
  void note(const std::string& n) override { lines.push_back("note " + n); }
};

// The events of one trial, in order: the lines whose second word is its index.
std::vector<std::string> of_trial(const Recorder& r, int k) {
  std::vector<std::string> out;
  for (const std::string& l : r.lines) {
    std::istringstream words(l);
    std::string kind, trial;
    words >> kind >> trial;
    if (trial == std::to_string(k)) out.push_back(l);
  }
  return out;
}

}  // namespace

TEST_CASE("a run's events: each trial started, its every episode, finished, serialised, no byte changed", "[exp][run]") {
  const std::string base = fresh_dir("exp_run_events").string();
  exp::ThreadDispatcher dispatcher(3);
  std::map<int, std::string> generations;
  for (int parallel : {1, 2}) {
    exp::RunRequest request;
    request.config = kSmokeConfig;
    request.trials = "0-1";
    request.out = base + "/p" + std::to_string(parallel);
    request.parallel_trials = parallel;
    const exp::RunSchedule schedule = exp::prepare_run(request, dispatcher.threads());
    REQUIRE(schedule.trials.size() == 2);
    CHECK(schedule.parallel == parallel);
    Recorder rec;
    const exp::RunOutcome o = exp::execute_run(schedule, dispatcher, {}, rec);
    CHECK(o.complete == 2);
    CHECK(o.total == 2);
    CHECK_FALSE(rec.overlapped);
    for (int k : {0, 1}) {
      INFO("parallel " << parallel << ", trial " << k);
      CHECK(of_trial(rec, k) == std::vector<std::string>{"started " + std::to_string(k) + " fresh",
                                                         "progress " + std::to_string(k),
                                                         "finished " + std::to_string(k) + " complete"});
      CHECK(rec.last_done[k] == rec.total[k]);
      const std::string g = slurp(request.out + "/trial_0" + std::to_string(k) + "/generations.csv");
      if (generations.count(k)) CHECK(g == generations[k]);
      generations[k] = g;
    }
    for (const std::string& l : rec.lines) CHECK(l != "gap");
    for (const std::string& l : rec.lines) CHECK(l != "bad eta");
  }
}

TEST_CASE("a stopped run resumes through prepare_resume, and run's refusals use the caller's names", "[exp][run]") {
  const std::string out = (fresh_dir("exp_run_resume") / "run").string();
  exp::ThreadDispatcher dispatcher(2);
  exp::RunRequest request;
  request.config = kSmokeConfig;
  request.trials = "0";
  request.out = out;
  exp::StopRule stop;
  stop.after_generations = 1;
  Recorder first;
  const exp::RunOutcome o = exp::execute_run(exp::prepare_run(request, 2), dispatcher, stop, first);
  CHECK(o.complete == 0);
  CHECK(first.lines.back() == "finished 0 stopped");

  exp::OptionNames names;
  names.force = "force=True";
  names.resume = "resume=True";
  names.out = "out=";
  names.resume_call = [](const std::string& d) { return "erl2d.resume('" + d + "')"; };
  try {
    exp::prepare_run(request, 2, names);
    FAIL("a folder with a snapshot was run over");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("continue it with `erl2d.resume('" + out + "/trial_00')` (or run with resume=True), "
                                  "or pass force=True to delete it"));
  }
  request.force = request.resume = true;
  CHECK_THROWS_WITH(exp::prepare_run(request, 2, names), "force=True and resume=True exclude each other: choose one");

  const exp::RunSchedule again = exp::prepare_resume({out, 0}, 2);
  REQUIRE(again.trials.size() == 1);
  CHECK(again.trials[0].kind == exp::TrialStartKind::kResume);
  Recorder second;
  CHECK(exp::execute_run(again, dispatcher, {}, second).complete == 1);
  CHECK(second.lines.front() == "started 0 resume");

  exp::RunRequest whole = request;
  whole.force = whole.resume = false;
  whole.out = out + "-whole";
  Recorder third;
  exp::execute_run(exp::prepare_run(whole, 2), dispatcher, {}, third);
  CHECK(slurp(out + "/trial_00/generations.csv") == slurp(out + "-whole/trial_00/generations.csv"));
}

TEST_CASE("default_parallel_trials fills the workers a generation leaves idle", "[exp][run]") {
  CHECK(exp::default_parallel_trials(4, 8, 20) == 1);   // 4 threads divide 8 tasks
  CHECK(exp::default_parallel_trials(3, 8, 20) == 2);   // 1 + ceil(3 / 8)
  CHECK(exp::default_parallel_trials(16, 8, 20) == 3);  // 1 + ceil(16 / 8)
  CHECK(exp::default_parallel_trials(16, 5, 2) == 2);   // at most the trials
  CHECK(exp::default_parallel_trials(3, 8, 0) == 1);
}
