#pragma once
// Rank 0's dispatcher of an MPI job, a thin transport over mpi/scheduler.h's rules:
// evaluate_all hands each task to a worker rank with a free thread, oldest call first, so the tasks of several trials running at once (each calling from
// its own thread) keep every worker busy although one population may be smaller than the
// workers' threads. Results go to their task's index, so they are the same bits as a
// ThreadDispatcher's for every rank count and thread count.
//
// Faults: a worker that sends nothing (not even its once-a-second heartbeat) for `timeout_s`
// seconds is lost (it died or hangs). Its tasks, and every task not yet sent, then return as
// not started, the others are paused (exp::PauseFlag), so each running trial writes its
// snapshot; later calls throw RuntimeError. The caller reports lost() and aborts the job.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "exp/evaluation.h"

namespace erl2d::mpi {

class Session;

class MpiDispatcher : public exp::EvaluationDispatcher {
 public:
  // Waits for every worker's hello. `on_lost` runs (on the MPI thread) when a worker is lost,
  // before anything is paused: the CLI turns it into a stop request for every trial.
  MpiDispatcher(Session& session, double timeout_s, std::function<void()> on_lost = {});
  ~MpiDispatcher() override;  // tells the workers to stop (unless a rank is lost)
  MpiDispatcher(const MpiDispatcher&) = delete;
  MpiDispatcher& operator=(const MpiDispatcher&) = delete;

  // Thread-safe: several trials may call at once.
  std::vector<exp::EvaluationResult> evaluate_all(const std::vector<exp::EvaluationTask>& tasks,
                                                  const exp::Config& config, const exp::EpisodeProgress& progress,
                                                  const exp::PauseFlag* pause) override;

  int workers() const { return static_cast<int>(slots_.size()) - 1; }  // ranks 1..N-1
  int threads() const;   // the evaluation threads of the workers in use, together: tasks that run at once
  // Hands tasks to ranks 1..k only from the next call on (erl2d bench mpi's scaling; default
  // all). Clamped to 1..workers().
  void use_workers(int k);
  // Empty while every worker answers, else what was lost ("rank 2 sent nothing for 60 s ...").
  std::string lost() const;

 private:
  struct Call;   // an evaluate_all call (mpi/scheduler.h's ScheduledCall, and how its caller waits)
  void serve();  // the MPI thread: moves messages between the transport and the Scheduler

  Session& session_;
  double timeout_s_;
  std::function<void()> on_lost_;
  std::vector<int> slots_;  // evaluation threads of each rank (index 0 unused)
  std::atomic<int> in_use_{0};  // workers tasks go to: ranks 1..in_use_

  mutable std::mutex mutex_;
  std::deque<Call*> arrived_;  // calls not yet seen by the MPI thread
  bool closing_ = false;
  std::string lost_;           // guarded by mutex_
  std::condition_variable wake_;
  std::thread thread_;
};

}  // namespace erl2d::mpi
