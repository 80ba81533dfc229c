#pragma once
// What `run` and `resume` share: a progress line and the report printed after each trial.
#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <mutex>
#include <string>

#include "exp/trial.h"

namespace erl2d::cli {

// One status line, redrawn in place on a terminal, or a plain line per generation otherwise.
class ProgressDisplay {
 public:
  ProgressDisplay();
  void start_trial();
  void update(const exp::TrialProgress& p);
  void end_line();

 private:
  bool tty_;
  std::size_t first_done_ = 0;  // episodes already done when this invocation started (resume)
  bool first_ = true;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
};

// Prints what a trial did, and how to resume it when it stopped early.
void print_trial_summary(int trial, const std::string& dir, const exp::TrialSummary& s, double seconds,
                         int threads);

// Runs one trial through `body` (a run_trial or resume_trial call given the progress callback)
// with a progress line, then prints its summary.
exp::TrialSummary run_displayed(int trial, const std::string& dir, int threads,
                                const std::function<exp::TrialSummary(const exp::TrialProgressFn&)>& body);

// resume_trial on `dir` through run_displayed, printing the snapshot warning if there is one.
exp::TrialSummary resume_displayed(int trial, const std::string& dir, exp::EvaluationDispatcher& dispatcher,
                                   const exp::StopRule& stop, int threads);

// The --stop-after and --stop-after-episodes options that run and resume share.
struct StopOptions {
  int generations = 0;  // --stop-after G: stop each trial after G generations of this invocation
  int episodes = 0;     // --stop-after-episodes E: stop inside a generation once E episodes are done
};
void add_stop_options(CLI::App& sub, StopOptions& stop);
// The StopRule for those options and the SIGINT/SIGTERM handlers (installed here).
exp::StopRule stop_rule(const StopOptions& stop);

}  // namespace erl2d::cli
