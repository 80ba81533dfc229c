#include "mpi/dispatcher.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <map>
#include <numeric>
#include <set>

#include "core/error.h"
#include "exp/config.h"
#include "exp/evaluation_codec.h"
#include "mpi/session.h"
#include "mpi/transport.h"

namespace erl2d::mpi {
namespace {
using Clock = std::chrono::steady_clock;
}

struct MpiDispatcher::Call {
  std::uint64_t id = 0;                              // numbered by evaluate_all, from 1
  const std::vector<exp::EvaluationTask>* tasks = nullptr;
  const exp::Config* config = nullptr;
  const exp::EpisodeProgress* progress = nullptr;
  const exp::PauseFlag* pause = nullptr;
  std::vector<exp::EvaluationResult> results;        // by task index; empty = not started
  std::vector<std::exception_ptr> errors;            // by task index
  std::size_t next = 0;                              // the next task not yet sent (MPI thread)
  std::size_t unfinished = 0;                        // tasks not yet answered (MPI thread)
  std::uint64_t config_id = 0;                       // its config as workers know it (MPI thread)
  const std::string* config_toml = nullptr;          // that config as TOML (a key of serve's config_ids)
  std::uint64_t config_hash = 0;                     // exp::config_hash, checked by the workers
  bool paused = false;                               // the pause went out (MPI thread)
  bool done = false;                                 // every task answered (guarded by mutex_)
  std::condition_variable finished;
};

struct MpiDispatcher::Flight {
  Call* call = nullptr;
  std::size_t index = 0;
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
  call.results.resize(tasks.size());
  call.errors.resize(tasks.size());
  call.unfinished = tasks.size();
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
  struct Worker {
    std::vector<Flight> flights;        // its tasks not answered yet
    std::set<std::uint64_t> configs;    // config ids it has
    Clock::time_point last_heard = Clock::now();
    bool lost = false;
  };
  std::vector<Worker> workers(slots_.size());
  std::vector<Call*> active;                        // calls with tasks unanswered, oldest first
  std::map<std::string, std::uint64_t> config_ids;  // config TOML -> id (its keys outlive every call)
  std::uint64_t next_call = 1;
  Transport transport;
  auto last_beat = Clock::now();

  auto call_of = [&](std::uint64_t id) -> Call* {
    for (Call* c : active)
      if (c->id == id) return c;
    return nullptr;
  };
  auto take_flight = [&](Worker& w, std::uint64_t call, std::size_t index) -> Call* {
    for (auto it = w.flights.begin(); it != w.flights.end(); ++it)
      if (it->call->id == call && it->index == index) {
        Call* c = it->call;
        w.flights.erase(it);
        --c->unfinished;
        return c;
      }
    return nullptr;  // not ours (a lost rank's late answer): ignored
  };
  // No more tasks of `c` go out; those sent stop at their next episode boundary.
  auto pause_call = [&](Call& c) {
    c.paused = true;
    c.unfinished -= c.tasks->size() - c.next;  // never sent: not started
    c.next = c.tasks->size();
    for (std::size_t r = 1; r < workers.size(); ++r)
      if (!workers[r].lost && std::any_of(workers[r].flights.begin(), workers[r].flights.end(),
                                          [&](const Flight& f) { return f.call == &c; }))
        transport.send(static_cast<int>(r), {.kind = Kind::pause, .call = c.id, .payload = {}});
  };
  auto lose = [&](std::size_t r, const std::string& why) {
    Worker& w = workers[r];
    w.lost = true;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      lost_ += fmt::format("{}{}", lost_.empty() ? "" : "; ", why);
    }
    if (on_lost_) on_lost_();
    for (const Flight& f : w.flights) --f.call->unfinished;  // its tasks: not started
    w.flights.clear();
    for (Call* c : active)
      if (!c->paused) pause_call(*c);
  };
  auto handle = [&](int from, const Message& m) {
    Worker& w = workers[static_cast<std::size_t>(from)];
    if (from <= 0 || static_cast<std::size_t>(from) >= workers.size() || w.lost) return;
    w.last_heard = Clock::now();
    if (m.kind == Kind::episode) {
      Call* c = call_of(m.call);
      if (c && *c->progress) (*c->progress)(m.index, static_cast<int>(m.value), m.flag);
    } else if (m.kind == Kind::result || m.kind == Kind::error) {
      Call* c = take_flight(w, m.call, m.index);
      if (!c) return;
      if (m.kind == Kind::result) {
        try {
          c->results[m.index] = exp::decode_result(m.payload, fmt::format("rank {}'s result", from));
        } catch (...) {
          c->errors[m.index] = std::current_exception();
        }
      } else {
        c->errors[m.index] = std::make_exception_ptr(
            RuntimeError(fmt::format("rank {}, evaluating individual {}: {}", from,
                                     (*c->tasks)[m.index].individual, m.payload)));
      }
    }
  };
  // Each worker's free threads get the next unsent task of the oldest call that has one.
  auto assign = [&] {
    const auto in_use = static_cast<std::size_t>(in_use_.load());
    for (std::size_t r = 1; r <= in_use; ++r) {
      Worker& w = workers[r];
      while (!w.lost && static_cast<int>(w.flights.size()) < slots_[r]) {
        const auto it = std::find_if(active.begin(), active.end(),
                                     [](const Call* c) { return !c->paused && c->next < c->tasks->size(); });
        if (it == active.end()) return;
        Call& c = **it;
        if (w.configs.insert(c.config_id).second)
          transport.send(static_cast<int>(r), {.kind = Kind::config, .index = c.config_id,
                                               .value = static_cast<std::int64_t>(c.config_hash),
                                               .payload = *c.config_toml});
        const std::size_t i = c.next++;
        transport.send(static_cast<int>(r), {.kind = Kind::task, .call = c.id, .index = i,
                                             .value = static_cast<std::int64_t>(c.config_id),
                                             .payload = exp::encode_task((*c.tasks)[i])});
        w.flights.push_back({&c, i});
      }
    }
  };
  // Calls whose every task is answered go back to their callers.
  auto finish = [&] {
    std::lock_guard<std::mutex> lock(mutex_);
    std::erase_if(active, [](Call* c) {
      if (c->unfinished != 0) return false;
      c->done = true;
      c->finished.notify_all();
      return true;
    });
  };

  try {
    for (;;) {
      std::vector<Call*> arrived;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (closing_ && arrived_.empty() && active.empty()) break;
        arrived.assign(arrived_.begin(), arrived_.end());
        arrived_.clear();
      }
      for (Call* c : arrived) {  // number the call and its config
        c->id = next_call++;
        const auto id = config_ids.try_emplace(exp::to_toml(*c->config), config_ids.size() + 1).first;
        c->config_id = id->second;
        c->config_toml = &id->first;
        c->config_hash = exp::config_hash(*c->config);
        active.push_back(c);
      }
      bool busy = false;
      int from = 0;
      Message m;
      while (transport.receive(from, m)) {
        handle(from, m);
        busy = true;
      }
      for (Call* c : active)
        if (!c->paused && c->pause && c->pause->load()) pause_call(*c);
      assign();
      const auto now = Clock::now();
      for (std::size_t r = 1; r < workers.size(); ++r)
        if (!workers[r].lost && std::chrono::duration<double>(now - workers[r].last_heard).count() > timeout_s_)
          lose(r, fmt::format("rank {} sent nothing for {:.0f} s (--mpi-timeout): it died or hangs", r, timeout_s_));
      if (now - last_beat >= std::chrono::seconds(1)) {
        for (std::size_t r = 1; r < workers.size(); ++r)
          if (!workers[r].lost) transport.send(static_cast<int>(r), {.kind = Kind::heartbeat, .payload = {}});
        last_beat = now;
      }
      finish();
      transport.progress();
      if (!busy) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait_for(lock, std::chrono::milliseconds(1), [this] { return !arrived_.empty() || closing_; });
      }
    }
    bool all_live = true;
    for (std::size_t r = 1; r < workers.size(); ++r) {
      if (workers[r].lost) all_live = false;
      else transport.send(static_cast<int>(r), {.kind = Kind::stop, .payload = {}});
    }
    if (all_live) transport.flush(timeout_s_);
  } catch (const std::exception& e) {
    // MPI itself failed: every call ends with what was answered (the rest as not started) and the
    // job counts as having lost a rank.
    if (on_lost_) on_lost_();
    std::lock_guard<std::mutex> lock(mutex_);
    lost_ += fmt::format("{}MPI failed on rank 0: {}", lost_.empty() ? "" : "; ", e.what());
    active.insert(active.end(), arrived_.begin(), arrived_.end());
    arrived_.clear();
    for (Call* c : active) {
      c->done = true;
      c->finished.notify_all();
    }
  }
}

}  // namespace erl2d::mpi
