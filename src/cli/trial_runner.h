#pragma once
// What `run` and `resume` share: a progress line and the report printed after each trial.
#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <string>

#include "exp/trial.h"

namespace erl2d::cli {

// The progress of a whole command over its trials (run and resume with several): the ETA of
// the run from the episodes its trials still have to run and the rate of this invocation.
class RunProgress {
 public:
  explicit RunProgress(int trials);
  // Records a trial's latest progress (thread-safe); returns "; run: 3 of 20 trials done, ETA 5400 s".
  std::string update(const exp::TrialProgress& p);

 private:
  struct Seen {
    std::size_t first = 0;  // episodes done when this invocation first heard of the trial
    std::size_t done = 0;   // episodes done now
    std::size_t total = 0;  // episodes the trial runs
  };
  std::mutex mutex_;
  int trials_;
  std::map<int, Seen> seen_;  // by trial index
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// One status line, redrawn in place on a terminal, or a plain line per generation otherwise.
class ProgressDisplay {
 public:
  // in_place: redraw one line on a terminal; false (or not a terminal) prints a line per generation.
  // run: the whole command's progress, shown after the trial's (may be null).
  explicit ProgressDisplay(bool in_place = true, RunProgress* run = nullptr);
  void start_trial();
  void update(const exp::TrialProgress& p);
  void end_line();

 private:
  bool tty_;
  RunProgress* run_;
  std::size_t first_done_ = 0;  // episodes already done when this invocation started (resume)
  bool first_ = true;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
};

// Prints what a trial did, and where it stopped when it stopped early (the command that
// resumes is the caller's: it resumes the whole run, not one trial).
void print_trial_summary(int trial, const std::string& dir, const exp::TrialSummary& s, double seconds);

// Runs one trial through `body` (a run_trial or resume_trial call given the progress callback)
// with a progress line, then prints its summary.
exp::TrialSummary run_displayed(int trial, const std::string& dir,
                                const std::function<exp::TrialSummary(const exp::TrialProgressFn&)>& body,
                                bool in_place = true, RunProgress* run = nullptr);

// resume_trial on `dir` through run_displayed, printing the snapshot warning if there is one.
exp::TrialSummary resume_displayed(int trial, const std::string& dir, exp::EvaluationDispatcher& dispatcher,
                                   const exp::StopRule& stop, bool in_place = true, RunProgress* run = nullptr);

// `erl2d resume DIR`, with `--threads N` when the user gave --threads: the command a stopped
// run or resume prints (DIR quoted for the shell when it needs to be). mpi_ranks > 0: as an MPI
// job of that many ranks (`mpirun -n 3 erl2d resume DIR --mpi`).
std::string resume_command(const std::string& dir, int threads, bool threads_given, int mpi_ranks = 0);

// The cli::Stopped that run and resume throw when `complete` of their `total` trials are
// complete and the others stopped or were never reached.
[[noreturn]] void throw_stopped(int complete, int total, const std::string& command);

// How many trials `run` runs at once by default: 1 when `threads` divides the population (every
// worker is busy to the end of each generation), else enough that the waiting tasks of other
// trials fill the workers left idle at a generation's end: 1 + ceil(threads / population).
int default_parallel_trials(int threads, int population, int trials);

// Runs job(k) for k in [0, count) on `parallel` threads (each takes the next k), so several
// trials share one dispatcher's workers; the first exception (by k) is rethrown after all end.
void run_concurrently(int count, int parallel, const std::function<void(int)>& job);

// The --stop-after, --stop-after-episodes and --stop-after-seconds options that run and resume share.
struct StopOptions {
  int generations = 0;  // --stop-after G: stop each trial after G generations of this invocation
  int episodes = 0;     // --stop-after-episodes E: stop inside a generation once E episodes are done
  int seconds = 0;      // --stop-after-seconds S: stop every trial at the first episode boundary after S s
};
void add_stop_options(CLI::App& sub, StopOptions& stop);
// The StopRule for those options (the deadline counts from this call) and the SIGINT/SIGTERM
// handlers (installed here).
exp::StopRule stop_rule(const StopOptions& stop);

}  // namespace erl2d::cli
