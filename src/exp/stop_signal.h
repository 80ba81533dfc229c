#pragma once
// SIGINT, SIGTERM and SIGUSR1 ask a run to stop (SIGUSR1: what mpirun passes on to every rank,
// where it kills the job on SIGTERM): every individual being evaluated finishes its current
// episode, the snapshots are written, trials not started yet stay so, the command prints how to
// resume the whole run and exits 75 (cli/stopped.h); Python's erl2d.run raises erl2d.Stopped.
// A second signal ends the process at once. Every front end of a run (exp/run.h) installs the
// same handlers through stop_rule_with_signals.
#include <atomic>

#include "exp/trial.h"

namespace erl2d::exp {

// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& install_stop_signal_handlers();

// Whether a stop was asked for (by a signal or request_stop) since the handlers were installed.
bool stop_requested();

// Gives SIGINT, SIGTERM and SIGUSR1 back the handlers they had before install and clears the flag:
// a process that runs several commands (the Python module's erl2d.run) gets its own Ctrl-C back,
// and its next run starts afresh. Nothing happens when the handlers are not installed.
void uninstall_stop_signal_handlers();

// Sets the flag as a signal would (an MPI job that lost a rank stops every trial this way).
void request_stop();

// When a run stops early besides a signal (0 = never): after this many generations or episodes
// of each trial in this invocation, or at the first episode boundary after this many seconds.
struct StopAfter {
  int generations = 0;  // --stop-after G / stop_after=G
  int episodes = 0;     // --stop-after-episodes E / stop_after_episodes=E
  int seconds = 0;      // --stop-after-seconds S / stop_after_seconds=S (time-limited jobs)
  // The largest of each that a front end accepts.
  static constexpr int kMaxGenerations = 1000000, kMaxEpisodes = 1000000000, kMaxSeconds = 100000000;
};

// The StopRule for `after` with the signal handlers installed; the deadline counts from this call.
StopRule stop_rule_with_signals(const StopAfter& after);

}  // namespace erl2d::exp
