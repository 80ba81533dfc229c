#include "mpi/scheduler.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "exp/config.h"
#include "exp/task_codec.h"

namespace erl2d::mpi {

Scheduler::Scheduler(std::vector<int> slots, double timeout_s, Send send, Lost on_lost, Clock::time_point now)
    : slots_(std::move(slots)),
      timeout_s_(timeout_s),
      send_(std::move(send)),
      on_lost_(std::move(on_lost)),
      workers_(slots_.size()),
      last_beat_(now) {
  for (Worker& w : workers_) w.last_heard = now;
}

void Scheduler::add(ScheduledCall& c) {
  c.id = next_call_++;
  const auto id = config_ids_.try_emplace(exp::to_toml(*c.config), config_ids_.size() + 1).first;
  c.config_id = id->second;
  c.config_toml = &id->first;
  c.config_hash = exp::config_hash(*c.config);
  c.results.resize(c.tasks->size());
  c.errors.resize(c.tasks->size());
  c.next = 0;
  c.unfinished = c.tasks->size();
  c.paused = false;
  active_.push_back(&c);
}

ScheduledCall* Scheduler::call_of(std::uint64_t id) const {
  for (ScheduledCall* c : active_)
    if (c->id == id) return c;
  return nullptr;
}

ScheduledCall* Scheduler::take_flight(Worker& w, std::uint64_t call, std::size_t index) {
  for (auto it = w.flights.begin(); it != w.flights.end(); ++it)
    if (it->call->id == call && it->index == index) {
      ScheduledCall* c = it->call;
      w.flights.erase(it);
      --c->unfinished;
      return c;
    }
  return nullptr;  // not in flight here (a lost rank's late answer): ignored
}

void Scheduler::receive(int from, const Message& m, Clock::time_point now) {
  if (from <= 0 || static_cast<std::size_t>(from) >= workers_.size()) return;
  Worker& w = workers_[static_cast<std::size_t>(from)];
  if (w.lost) return;
  w.last_heard = now;
  if (m.kind == Kind::episode) {
    ScheduledCall* c = call_of(m.call);
    if (c && c->progress && *c->progress) (*c->progress)(m.index, static_cast<int>(m.value), m.flag);
  } else if (m.kind == Kind::result || m.kind == Kind::error) {
    ScheduledCall* c = take_flight(w, m.call, m.index);
    if (!c) return;
    if (m.kind == Kind::result) {
      try {
        c->results[m.index] = exp::decode_result(m.payload, fmt::format("rank {}'s result", from));
      } catch (...) {
        c->errors[m.index] = std::current_exception();
      }
    } else {
      c->errors[m.index] = std::make_exception_ptr(RuntimeError(
          fmt::format("rank {}, evaluating individual {}: {}", from, (*c->tasks)[m.index].individual, m.payload)));
    }
  }
}

void Scheduler::pause(ScheduledCall& c) {
  c.paused = true;
  c.unfinished -= c.tasks->size() - c.next;  // never sent: not started
  c.next = c.tasks->size();
  for (std::size_t r = 1; r < workers_.size(); ++r)
    if (!workers_[r].lost && std::any_of(workers_[r].flights.begin(), workers_[r].flights.end(),
                                         [&](const Flight& f) { return f.call == &c; }))
      send_(static_cast<int>(r), {.kind = Kind::pause, .call = c.id, .payload = {}});
}

void Scheduler::check_pauses() {
  for (ScheduledCall* c : active_)
    if (!c->paused && c->pause && c->pause->load()) pause(*c);
}

void Scheduler::lose(std::size_t r, const std::string& why) {
  Worker& w = workers_[r];
  w.lost = true;
  if (on_lost_) on_lost_(why);
  for (const Flight& f : w.flights) --f.call->unfinished;  // its tasks: not started
  w.flights.clear();
  for (ScheduledCall* c : active_)
    if (!c->paused) pause(*c);
}

void Scheduler::assign(int workers_in_use) {
  const std::size_t in_use = std::min(static_cast<std::size_t>(std::max(workers_in_use, 0)), workers_.size() - 1);
  for (std::size_t r = 1; r <= in_use; ++r) {
    Worker& w = workers_[r];
    while (!w.lost && static_cast<int>(w.flights.size()) < slots_[r]) {
      const auto it = std::find_if(active_.begin(), active_.end(),
                                   [](const ScheduledCall* c) { return !c->paused && c->next < c->tasks->size(); });
      if (it == active_.end()) return;
      ScheduledCall& c = **it;
      if (w.configs.insert(c.config_id).second)
        send_(static_cast<int>(r), {.kind = Kind::config, .index = c.config_id,
                                    .value = static_cast<std::int64_t>(c.config_hash), .payload = *c.config_toml});
      const std::size_t i = c.next++;
      send_(static_cast<int>(r), {.kind = Kind::task, .call = c.id, .index = i,
                                  .value = static_cast<std::int64_t>(c.config_id),
                                  .payload = exp::encode_task((*c.tasks)[i])});
      w.flights.push_back({&c, i});
    }
  }
}

void Scheduler::check_silence(Clock::time_point now) {
  for (std::size_t r = 1; r < workers_.size(); ++r)
    if (!workers_[r].lost && std::chrono::duration<double>(now - workers_[r].last_heard).count() > timeout_s_)
      lose(r, fmt::format("rank {} sent nothing for {:.0f} s (--mpi-timeout): it died or hangs", r, timeout_s_));
}

void Scheduler::heartbeat(Clock::time_point now) {
  if (now - last_beat_ < std::chrono::seconds(1)) return;
  for (std::size_t r = 1; r < workers_.size(); ++r)
    if (!workers_[r].lost) send_(static_cast<int>(r), {.kind = Kind::heartbeat, .payload = {}});
  last_beat_ = now;
}

std::vector<ScheduledCall*> Scheduler::take_finished() {
  std::vector<ScheduledCall*> done;
  std::erase_if(active_, [&](ScheduledCall* c) {
    if (c->unfinished != 0) return false;
    done.push_back(c);
    return true;
  });
  return done;
}

std::vector<ScheduledCall*> Scheduler::take_all() {
  std::vector<ScheduledCall*> all;
  all.swap(active_);
  return all;
}

bool Scheduler::stop_workers() {
  bool all_live = true;
  for (std::size_t r = 1; r < workers_.size(); ++r) {
    if (workers_[r].lost) all_live = false;
    else send_(static_cast<int>(r), {.kind = Kind::stop, .payload = {}});
  }
  return all_live;
}

}  // namespace erl2d::mpi
