#pragma once
// Evaluating individuals: the unit of parallel work, and the one interface that dispatches it.
//
// A task is plain data (body, learner state or none, seeds, episode count) and its result is
// plain data, so a dispatcher may run tasks on threads here or ship them to other processes
// (MPI ranks) without touching evo or rl. Results are written to the task's index, never in
// completion order, and every task uses only its own streams: results never depend on how many
// workers run them or in which order they finish.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "exp/config.h"
#include "exp/train_episode.h"
#include "morph/morphology.h"
#include "rl/learner_state.h"

namespace erl2d::exp {

struct EvaluationTask {
  std::uint64_t trial_seed = 0;              // the trial's seed: every stream is keyed by it
  std::uint64_t individual = 0;              // individual id: keys its learner and episode streams
  morph::Morphology morphology;              // the body
  std::optional<rl::LearnerState> learner;   // the controller so far; none = a fresh one
  int episodes = 0;                          // PPO episodes to run (at most: see `pause`)
  int controller = 0;                        // which of the individual's controllers (experiment.controllers_per_body):
                                             // keys a fresh learner's streams and the reset noise; 0 = the only one when K = 1
};

struct EvaluationResult {
  rl::LearnerState learner;                  // the controller after the episodes (unset when none ran)
  std::vector<EpisodeRecord> episodes;       // one record per episode run, in order
  bool failed = false;                       // the last episode hit a NaN or infinity (its `failure` says
                                             // where); no more episodes ran and `learner` is unset
};

// Set (by any thread) to ask every task to stop at its next episode boundary: each returns the
// episodes it finished, fewer than asked for, and the tasks not yet begun return none. The
// caller continues them later from their learners; results are the same as without the pause.
using PauseFlag = std::atomic<bool>;

// Called after every finished episode (from worker threads; implementations must be
// thread-safe): task index, episode index within the task, and whether the episode failed
// (then it is the task's last: its remaining episodes will not run).
using EpisodeProgress = std::function<void(std::size_t task, int episode, bool failed)>;

// Runs one task on the calling thread (what every dispatcher calls): all its episodes, or those
// before *pause was seen set (pause may be null).
EvaluationResult evaluate(const EvaluationTask& task, const Config& config, std::size_t task_index,
                          const EpisodeProgress& progress, const PauseFlag* pause = nullptr);

class EvaluationDispatcher {
 public:
  virtual ~EvaluationDispatcher() = default;
  // Result i belongs to task i. `pause` (may be null): see PauseFlag.
  virtual std::vector<EvaluationResult> evaluate_all(const std::vector<EvaluationTask>& tasks, const Config& config,
                                                     const EpisodeProgress& progress, const PauseFlag* pause) = 0;
};

// A pool of worker threads on this machine, started once. Workers take the next unstarted task
// of the oldest waiting call, so all cores stay busy when the task count is not a multiple of
// the thread count as long as another call has tasks waiting: several trials may call
// evaluate_all at the same time from their own threads (`erl2d run --parallel-trials`), and
// their tasks share the workers. Within one call a worker that finishes early takes the next
// task; only the last tasks of the last call can leave a worker idle.
class ThreadDispatcher : public EvaluationDispatcher {
 public:
  explicit ThreadDispatcher(int threads);
  ~ThreadDispatcher() override;  // joins the workers
  ThreadDispatcher(const ThreadDispatcher&) = delete;
  ThreadDispatcher& operator=(const ThreadDispatcher&) = delete;
  // Thread-safe: may be called from several threads at once.
  std::vector<EvaluationResult> evaluate_all(const std::vector<EvaluationTask>& tasks, const Config& config,
                                             const EpisodeProgress& progress, const PauseFlag* pause) override;
  int threads() const { return static_cast<int>(workers_.size()); }

 private:
  struct Call;  // one evaluate_all in progress
  void work();

  std::mutex mutex_;
  std::condition_variable wake_;     // a call arrived, or the pool is closing
  std::deque<Call*> waiting_;        // calls with unstarted tasks, oldest first
  bool closing_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace erl2d::exp
