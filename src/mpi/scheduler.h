#pragma once
// Rank 0's rules for an MPI job's evaluations, apart from MPI, threads and clocks (private to
// the mpi module; mpi/dispatcher.h is its transport): which worker gets which task, what a
// worker's message does, when a silent worker is lost and what that does, what a pause does,
// and when a call is finished. Every rule is a method, so each is tested alone with messages
// recorded instead of sent (tests/mpi/test_scheduler.cpp).
//
// Contract:
// - Assignment: each worker in use gets tasks while it has fewer in flight than its threads; a
//   task is the next unsent one of the oldest call that has one (calls are numbered from 1 as
//   they arrive). A worker gets a call's config (once per config) before its first task of it.
// - Results and errors go to their call and task index; an answer for a task not in flight on
//   that worker (a lost worker's late reply) is ignored.
// - A worker heard from by no message for more than timeout_s is lost: on_lost runs first (the
//   CLI turns it into a stop request), then its tasks in flight count as not started and every
//   active call is paused.
// - Pausing a call: its unsent tasks count as not started and the workers with its tasks in
//   flight are told to stop them at their next episode boundary.
// - A call is finished when every task is answered or counts as not started.
#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "exp/evaluation.h"
#include "mpi/message.h"

namespace erl2d::mpi {

using Clock = std::chrono::steady_clock;

// One evaluate_all call as the scheduler keeps it. The caller fills the first block and keeps
// the call alive until take_finished returns it.
struct ScheduledCall {
  const std::vector<exp::EvaluationTask>* tasks = nullptr;
  const exp::Config* config = nullptr;
  const exp::EpisodeProgress* progress = nullptr;  // may be null or empty
  const exp::PauseFlag* pause = nullptr;           // may be null
  std::vector<exp::EvaluationResult> results;      // by task index; empty = not started
  std::vector<std::exception_ptr> errors;          // by task index

  // The scheduler's.
  std::uint64_t id = 0;                      // numbered as they arrive, from 1
  std::size_t next = 0;                      // the next task not yet sent
  std::size_t unfinished = 0;                // tasks neither answered nor counted as not started
  std::uint64_t config_id = 0;               // its config as workers know it
  const std::string* config_toml = nullptr;  // that config as TOML (owned by the scheduler)
  std::uint64_t config_hash = 0;             // exp::config_hash, checked by the workers
  bool paused = false;                       // the pause went out
};

class Scheduler {
 public:
  using Send = std::function<void(int rank, const Message& m)>;
  using Lost = std::function<void(const std::string& why)>;

  // slots[r]: evaluation threads of rank r (slots[0] unused); every worker counts as heard at `now`.
  Scheduler(std::vector<int> slots, double timeout_s, Send send, Lost on_lost, Clock::time_point now);

  void add(ScheduledCall& c);  // a new call: numbered, its config given an id, its results sized
  void receive(int from, const Message& m, Clock::time_point now);
  void check_pauses();              // pauses each call whose pause flag is set
  void assign(int workers_in_use);  // tasks to ranks 1..workers_in_use with free threads
  void check_silence(Clock::time_point now);
  void heartbeat(Clock::time_point now);  // a heartbeat to every live worker, at most once a second
  std::vector<ScheduledCall*> take_finished();
  std::vector<ScheduledCall*> take_all();  // every active call, as they stand (MPI itself failed)
  // No more tasks: stop to every live worker; true when none was lost.
  bool stop_workers();

  bool idle() const { return active_.empty(); }
  bool lost(int rank) const { return workers_[static_cast<std::size_t>(rank)].lost; }
  std::size_t in_flight(int rank) const { return workers_[static_cast<std::size_t>(rank)].flights.size(); }

 private:
  struct Flight {
    ScheduledCall* call = nullptr;
    std::size_t index = 0;
  };
  struct Worker {
    std::vector<Flight> flights;      // its tasks not answered yet
    std::set<std::uint64_t> configs;  // config ids it has
    Clock::time_point last_heard;
    bool lost = false;
  };
  ScheduledCall* call_of(std::uint64_t id) const;
  ScheduledCall* take_flight(Worker& w, std::uint64_t call, std::size_t index);
  void pause(ScheduledCall& c);
  void lose(std::size_t rank, const std::string& why);

  std::vector<int> slots_;
  double timeout_s_;
  Send send_;
  Lost on_lost_;
  std::vector<Worker> workers_;
  std::vector<ScheduledCall*> active_;              // calls with tasks unanswered, oldest first
  std::map<std::string, std::uint64_t> config_ids_;  // config TOML -> id (its keys outlive every call)
  std::uint64_t next_call_ = 1;
  Clock::time_point last_beat_;
};

}  // namespace erl2d::mpi
