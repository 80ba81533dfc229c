#pragma once
// What `run` and `resume` share: a progress line and the report printed after each trial.
#include <chrono>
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

}  // namespace erl2d::cli
