#pragma once
// A run: the trials of one experiment config into one run folder, as `erl2d run` / `erl2d
// resume`, Python's erl2d.run / erl2d.resume and a page over the folder know it.
//
//   const RunSchedule s = prepare_run(request, dispatcher.threads(), names);   // decide, record run.json
//   const RunOutcome o = execute_run(s, dispatcher, stop, observer);           // run the trials
//   if (o.complete < o.total) ... stopped: every unfinished trial resumable
//
// Contract:
// - prepare_run and prepare_resume decide, before any trial starts, what each trial does: start
//   from generation 0, continue from its snapshot, or refuse (InputError naming the folder and
//   what the user can do, in the caller's spelling: OptionNames). prepare_run records the plan
//   (runfolder/run_plan.h) before force deletes anything, so a folder planned with another config
//   is refused with nothing removed.
// - execute_run runs the schedule's trials `parallel` at a time on one dispatcher (the parallel
//   count and the thread count never change a bit); a signal or the deadline leaves the trials not
//   started as they are. It returns when every trial ended; the first error (by trial order) is
//   rethrown after all end.
// - A trial's results depend on the config, the seed and nothing else this file decides.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "exp/config.h"
#include "exp/evaluation.h"
#include "exp/run_events.h"
#include "exp/trial.h"

namespace erl2d::exp {

// How the caller's user spells what a refusal advises: "--force" on the command line,
// "force=True" in Python.
struct OptionNames {
  std::string force = "--force";    // delete the trials' folders and start again
  std::string resume = "--resume";  // run: continue the trials with a snapshot, start the others
  std::string out = "--out";        // the run folder
  std::string trials = "--trials";  // which trials ("trials=" in Python)
  // The call that continues the run or trial folder DIR.
  std::function<std::string(const std::string& dir)> resume_call = [](const std::string& dir) {
    return "erl2d resume " + dir;
  };
};

struct RunRequest {
  std::string config;                  // experiment config (TOML)
  std::vector<std::string> overrides;  // SECTION.KEY=VALUE, in order (they enter the config hash)
  std::string trials = "0";            // "3", "0-19", "0,2,5-7": trial k uses the seed list's k-th seed
  std::string out;                     // run folder; "" = runs/<config file's stem>
  bool force = false;                  // delete the trials' folders when they hold results
  bool resume = false;                 // continue trials whose folders hold a snapshot
  int parallel_trials = 0;             // trials at once; 0 = default_parallel_trials
};

struct ResumeRequest {
  std::string dir;           // a trial folder with a snapshot, or a run folder
  int parallel_trials = 0;   // 0 = as run would choose for the first trial's population
};

// One trial the schedule runs.
struct ScheduledTrial {
  int trial = 0;
  std::string dir;
  TrialStartKind kind = TrialStartKind::kFresh;
  std::uint64_t seed = 0;     // kFresh: the seed it starts from
  bool planned_only = false;  // kFresh in a resume: planned by run.json, never started
};

struct RunSchedule {
  std::string out;                     // the run folder (or, resuming one trial folder, that folder)
  Config config;                       // what kFresh trials run (read only when there are some)
  bool has_config = false;             // config holds the run's config (always for prepare_run)
  std::vector<ScheduledTrial> trials;  // in trial order
  int parallel = 1;                    // trials at once
  std::vector<std::string> notes;      // what prepare_resume noticed (sent as observer notes)
};

struct RunOutcome {
  int complete = 0;  // trials complete at the end
  int total = 0;     // trials scheduled
  int failed_evaluations = 0;  // evaluations of this invocation that failed (NaN or infinity)
};

// The run folder `erl2d run CONFIG` writes without --out: runs/<CONFIG's stem>.
std::string default_run_folder(const std::string& config);

// Decides `request` for a dispatcher of `threads` evaluations at once, records the run plan and,
// with force, deletes the trials' old folders. InputError for a refusal or bad input.
RunSchedule prepare_run(const RunRequest& request, int threads, const OptionNames& names = {});

// What `erl2d resume DIR` continues: a trial folder with a snapshot; every trial a run folder's
// run.json plans (those never started from generation 0 with the planned config, which must
// still have its planned hash); or, without run.json, its trial folders with a snapshot.
RunSchedule prepare_resume(const ResumeRequest& request, int threads);

// Runs the schedule (see the contract above); observer calls are serialised.
RunOutcome execute_run(const RunSchedule& schedule, EvaluationDispatcher& dispatcher, const StopRule& stop,
                       RunObserver& observer);

// How many trials run at once by default: 1 when `threads` divides the tasks of a generation
// (every worker is busy to its end), else enough that the waiting tasks of other trials fill the
// workers left idle at a generation's end: 1 + ceil(threads / tasks), at most `trials`.
int default_parallel_trials(int threads, int tasks_per_generation, int trials);

}  // namespace erl2d::exp
