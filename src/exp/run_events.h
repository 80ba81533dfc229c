#pragma once
// What a run tells the one who started it, as events (exp/run.h sends them): the command line
// prints them (cli/run_display.h), Python passes them to a callback, a page can show them.
//
// Contract: execute_run calls an observer from its trials' threads, one call at a time (it
// serialises them), so an observer needs no lock of its own. For each trial: trial_started once,
// then progress after every finished episode (episodes_done strictly increasing), then
// trial_finished once, also when the trial stopped early; a trial that throws sends no
// trial_finished (execute_run rethrows its error after the others end). Nothing an observer does
// changes a bit of the run's results.
#include <cstddef>
#include <string>

#include "exp/trial.h"

namespace erl2d::exp {

// How a trial of the run begins.
enum class TrialStartKind {
  kFresh,    // from generation 0 (run, or resume of a trial the run plan records but never started)
  kResume,   // from its newest good snapshot
};

struct TrialStarted {
  int trial = 0;            // trial index (its seed is the seed list's trial-th)
  std::string dir;          // its folder
  TrialStartKind kind = TrialStartKind::kFresh;
  bool planned_only = false;  // kFresh in a resume: the run plan records it, no snapshot exists yet
};

// After each finished episode of a trial.
struct RunProgress {
  TrialProgress trial;         // where the trial is
  double trial_elapsed_s = 0;  // wall-clock seconds since this invocation started the trial
  double trial_eta_s = 0;      // the trial's remaining episodes at this invocation's rate, s
  int trials_complete = 0;     // trials of this run known complete (those heard of)
  int trials_total = 0;        // trials this invocation runs
  double run_eta_s = 0;        // every trial's remaining episodes at this invocation's rate, s
};

struct TrialFinished {
  int trial = 0;
  std::string dir;
  TrialSummary summary;  // complete, stopped, ran, failed, the last generation's best
  double seconds = 0;    // wall-clock seconds of this invocation's part
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void trial_started(const TrialStarted&) {}
  virtual void progress(const RunProgress&) {}
  virtual void trial_finished(const TrialFinished&) {}
  // Something the user should know that is not an error (a newest snapshot was bad and the
  // previous one used; a folder with a snapshot the run plan does not name was left alone).
  virtual void warning(const std::string&) {}
  virtual void note(const std::string&) {}
};

}  // namespace erl2d::exp
