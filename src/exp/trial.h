#pragma once
// One trial of an experiment (ERL or RL-only) from its seed to its trial folder:
//
//   trial_KK/config.toml        the resolved config
//   trial_KK/manifest.json      erl2d version, git commit, compiler, flags, libraries, seed, config hash
//   trial_KK/generations.csv    one row per individual per generation (docs/experiments.md)
//   trial_KK/episodes.csv       one row per episode: generation, individual, episode, final x, return, learner hash
//   trial_KK/failures.csv       one row per failed evaluation (a NaN or infinity): where and why
//   trial_KK/morphologies/      every individual's body, ind_NNNN.xml, written when it is created
//   trial_KK/best/gen_GGG.xml   the best body of each generation
//   trial_KK/snapshot.bin       everything the rest of the trial reads (and snapshot.prev.bin)
//   trial_KK/snapshots/gen_GGG.bin  with [snapshots] keep = "all": the state at the start of generation GGG
//   trial_KK/timing.csv         wall-clock seconds per generation: the one file that is not reproducible
//
// Files are rewritten atomically. A snapshot is taken after every generation and, inside one,
// every [snapshots] every_episodes episodes and on a stop request (each individual's episodes
// so far), so an interrupted trial resumes from its last snapshot with the same bits as a run
// that was never stopped.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "exp/config.h"
#include "exp/evaluation.h"

namespace erl2d::exp {

// What a progress display needs (called from worker threads, serialised by the caller).
struct TrialProgress {
  int trial = 0;                 // trial index
  int generation = 0;            // generation being evaluated
  int generations = 0;           // planned generations
  int individuals_done = 0;      // individuals of this generation whose evaluation finished
  int population = 0;            // individuals per generation
  std::size_t episodes_done = 0; // episodes finished in this trial so far
  std::size_t episodes_total = 0;// episodes the whole trial runs
};
using TrialProgressFn = std::function<void(const TrialProgress&)>;

struct TrialSummary {
  int generations = 0;           // generations completed (in all invocations)
  int ran = 0;                   // generations run by this call
  bool complete = false;         // every planned generation is done
  bool stopped = false;          // stopped early (a stop request, the deadline or stop_after) after a snapshot
  std::size_t episodes_in_generation = 0;  // stopped inside a generation: its episodes finished so far
  int failed = 0;                // evaluations of this call that failed (NaN or infinity; failures.csv)
  double best_fitness = 0;       // best fitness of the last generation, m
  double best_return = 0;        // its last-episode return
  int best_segments = 0;         // its body size
};

// When to stop early, always with a snapshot on disk: at the next episode boundary of every
// individual being evaluated (requested, deadline, after_episodes) or after a generation.
struct StopRule {
  const std::atomic<bool>* requested = nullptr;  // set by a signal handler (SIGINT, SIGTERM)
  int after_generations = 0;                     // > 0: stop after this many generations of this call
  std::size_t after_episodes = 0;                // > 0: stop once this many episodes of this call are done
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();  // time-limited jobs

  // A signal or the deadline: they stop every trial of a command (those not started stay so),
  // where after_generations and after_episodes count per trial.
  bool interrupted() const {
    return (requested && requested->load()) ||
           (deadline != std::chrono::steady_clock::time_point::max() && std::chrono::steady_clock::now() >= deadline);
  }
};

// Runs trial `trial` (seed = seeds[trial]) into folder `dir` (created) from generation 0.
TrialSummary run_trial(const Config& config, int trial, std::uint64_t seed, const std::string& dir,
                       EvaluationDispatcher& dispatcher, const TrialProgressFn& progress, const StopRule& stop = {});

// Continues the trial in `dir` from its newest good snapshot (the config comes from the
// snapshot). `warning` receives a note when the newest snapshot was bad and the previous used.
TrialSummary resume_trial(const std::string& dir, EvaluationDispatcher& dispatcher, const TrialProgressFn& progress,
                          const StopRule& stop, std::string& warning);

}  // namespace erl2d::exp
