#pragma once
// How `erl2d run` and `erl2d resume` print a run's events (exp/run_events.h): one status line
// redrawn in place on a terminal, or a plain line per generation otherwise; each trial's summary
// when it ends; warnings on stderr. Python's erl2d.run prints through the same display.
#include <string>

#include "exp/run_events.h"

namespace erl2d::cli {

class RunDisplay : public exp::RunObserver {
 public:
  // in_place: redraw one line when stdout is a terminal (one trial at a time) and no launcher
  // (mpirun, srun) started the process; otherwise, or false, a line per generation, as into a file
  // or a pipe. with_run: append the whole run's progress (several trials).
  RunDisplay(bool in_place, bool with_run);
  void trial_started(const exp::TrialStarted& e) override;
  void progress(const exp::RunProgress& p) override;
  void trial_finished(const exp::TrialFinished& e) override;
  void warning(const std::string& w) override;
  void note(const std::string& n) override;

 private:
  bool tty_;
  bool with_run_;
};

}  // namespace erl2d::cli
