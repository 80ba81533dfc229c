#include "mpi/dispatcher.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <numeric>

#include "core/error.h"
#include "mpi/scheduler.h"
#include "mpi/session.h"
#include "mpi/transport.h"

namespace erl2d::mpi {

struct MpiDispatcher::Call : ScheduledCall {
  bool done = false;  // every task answered (guarded by mutex_)
  std::condition_variable finished;
};

MpiDispatcher::MpiDispatcher(Session& session, double timeout_s, std::function<void()> on_lost)
    : session_(session), timeout_s_(timeout_s), on_lost_(std::move(on_lost)), slots_(session.size(), 0) {
  // Every worker says hello with its thread count before any task goes out.
  Transport transport;
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s_);
  for (int heard = 0; heard < session_.size() - 1;) {
    int from = 0;
    Message m;
    if (transport.receive(from, m)) {
      if (m.kind == Kind::hello && from > 0 && slots_[from] == 0) {
        slots_[from] = static_cast<int>(std::max<std::int64_t>(m.value, 1));
        ++heard;
      }
      continue;
    }
    if (Clock::now() >= end) {
      std::string silent;
      for (int r = 1; r < session_.size(); ++r)
        if (slots_[r] == 0) silent += fmt::format("{}{}", silent.empty() ? "" : ", ", r);
      throw RuntimeError(fmt::format("--mpi: rank(s) {} did not report within {:.0f} s (--mpi-timeout)", silent,
                                     timeout_s_));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  in_use_ = workers();
  thread_ = std::thread([this] { serve(); });
}

MpiDispatcher::~MpiDispatcher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

int MpiDispatcher::threads() const { return std::accumulate(slots_.begin(), slots_.begin() + 1 + in_use_.load(), 0); }

void MpiDispatcher::use_workers(int k) { in_use_ = std::clamp(k, 1, workers()); }

std::string MpiDispatcher::lost() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lost_;
}

std::vector<exp::EvaluationResult> MpiDispatcher::evaluate_all(const std::vector<exp::EvaluationTask>& tasks,
                                                               const exp::Config& config,
                                                               const exp::EpisodeProgress& progress,
                                                               const exp::PauseFlag* pause) {
  if (tasks.empty()) return {};
  Call call;
  call.tasks = &tasks;
  call.config = &config;
  call.progress = &progress;
  call.pause = pause;
  call.results.resize(tasks.size());  // also for a call MPI's failure gives back before it is scheduled
  call.errors.resize(tasks.size());
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!lost_.empty()) throw RuntimeError(fmt::format("the MPI job lost a rank: {}", lost_));
    arrived_.push_back(&call);
    wake_.notify_all();
    call.finished.wait(lock, [&call] { return call.done; });
  }
  for (const std::exception_ptr& e : call.errors)  // the first failure by task index
    if (e) std::rethrow_exception(e);
  return std::move(call.results);
}

void MpiDispatcher::serve() {
  Transport transport;
  Scheduler scheduler(
      slots_, timeout_s_, [&](int rank, const Message& m) { transport.send(rank, m); },
      [this](const std::string& why) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          lost_ += fmt::format("{}{}", lost_.empty() ? "" : "; ", why);
        }
        if (on_lost_) on_lost_();
      },
      Clock::now());
  auto give_back = [this](const std::vector<ScheduledCall*>& calls) {  // to their callers
    std::lock_guard<std::mutex> lock(mutex_);
    for (ScheduledCall* c : calls) {
      Call* call = static_cast<Call*>(c);
      call->done = true;
      call->finished.notify_all();
    }
  };
  try {
    for (;;) {
      std::vector<Call*> arrived;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (closing_ && arrived_.empty() && scheduler.idle()) break;
        arrived.assign(arrived_.begin(), arrived_.end());
        arrived_.clear();
      }
      for (Call* c : arrived) scheduler.add(*c);
      bool busy = false;
      int from = 0;
      Message m;
      while (transport.receive(from, m)) {
        scheduler.receive(from, m, Clock::now());
        busy = true;
      }
      scheduler.check_pauses();
      scheduler.assign(in_use_.load());
      const auto now = Clock::now();
      scheduler.check_silence(now);
      scheduler.heartbeat(now);
      give_back(scheduler.take_finished());
      transport.progress();
      if (!busy) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait_for(lock, std::chrono::milliseconds(1), [this] { return !arrived_.empty() || closing_; });
      }
    }
    if (scheduler.stop_workers()) transport.flush(timeout_s_);
  } catch (const std::exception& e) {
    // MPI itself failed: every call ends with what was answered (the rest as not started) and the
    // job counts as having lost a rank.
    if (on_lost_) on_lost_();
    std::vector<ScheduledCall*> calls = scheduler.take_all();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      lost_ += fmt::format("{}MPI failed on rank 0: {}", lost_.empty() ? "" : "; ", e.what());
      calls.insert(calls.end(), arrived_.begin(), arrived_.end());
      arrived_.clear();
    }
    give_back(calls);
  }
}

}  // namespace erl2d::mpi
