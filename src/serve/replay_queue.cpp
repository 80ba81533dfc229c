#include "serve/replay_queue.h"

#include <fmt/format.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "picture/checked_replay.h"

namespace erl2d::serve {
namespace {

// A refusal is kept this long: the folder may change (a snapshot written for the next generation).
constexpr std::chrono::seconds kRefusalKept{20};

void lowest_priority() {
  // Linux: both act on the calling thread alone. Best effort: a refusal leaves the normal priority.
  sched_param none{};
  (void)sched_setscheduler(0, SCHED_IDLE, &none);
  (void)setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), 19);
}

}  // namespace

ReplayQueue::ReplayQueue(std::size_t max_kept, std::size_t max_waiting)
    : max_kept_(max_kept), max_waiting_(max_waiting), thread_([this] { work(); }) {}

ReplayQueue::~ReplayQueue() {
  cancel_ = true;  // a replay in progress ends at its next episode
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

ReplayAnswer ReplayQueue::ask(const std::string& trial_dir, int g) {
  // Keyed by generations.csv's size and time too: a trial run anew in the same folder (--force)
  // is not answered with the old trial's replay.
  std::error_code ec;
  const std::filesystem::path table = std::filesystem::path(trial_dir) / "generations.csv";
  const auto size = std::filesystem::file_size(table, ec);
  const auto time = std::filesystem::last_write_time(table, ec);
  const Key key{trial_dir, g, fmt::format("{}:{}", ec ? 0 : size, ec ? 0 : time.time_since_epoch().count())};
  std::lock_guard<std::mutex> lock(mutex_);
  if (const auto it = kept_.find(key); it != kept_.end()) {
    const bool expired = it->second.first.kind == ReplayAnswer::kRefused &&
                         std::chrono::steady_clock::now() - it->second.second > kRefusalKept;
    if (!expired) return it->second.first;
    kept_.erase(it);
  }
  const auto at = std::find(waiting_.begin(), waiting_.end(), key);
  ReplayAnswer a;
  if (at != waiting_.end()) {
    a.waiting = static_cast<int>(at - waiting_.begin()) + 1;
    return a;
  }
  if (waiting_.size() >= max_waiting_) {
    a.kind = ReplayAnswer::kRefused;
    a.reason = fmt::format("{} replays are waiting already; ask again in a minute", waiting_.size());
    return a;
  }
  waiting_.push_back(key);
  a.waiting = static_cast<int>(waiting_.size());
  wake_.notify_all();
  return a;
}

void ReplayQueue::work() {
  lowest_priority();
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stop_ || !waiting_.empty(); });
    if (stop_) return;
    const auto key = waiting_.front();
    lock.unlock();
    ReplayAnswer a;
    try {
      const picture::CheckedReplay r = picture::checked_replay({std::get<0>(key), std::get<1>(key)}, {}, &cancel_);
      a.kind = ReplayAnswer::kReady;
      a.svg = picture::replay_svg(r);
      a.same = r.same();
      a.check = fmt::format("{}: final x {} m, return {}, learner hash {}; gait {}",
                            r.same() ? "bit-identical to the trial's record" : "DIFFERENT from the trial's record",
                            r.final_x, r.episode_return, r.learner_hash, r.gait_check);
    } catch (const std::exception& e) {
      a.kind = ReplayAnswer::kRefused;
      a.reason = e.what();
    }
    lock.lock();
    waiting_.pop_front();
    if (kept_.size() >= max_kept_) {
      auto oldest = std::min_element(kept_.begin(), kept_.end(),
                                     [](const auto& x, const auto& y) { return x.second.second < y.second.second; });
      kept_.erase(oldest);
    }
    kept_[key] = {std::move(a), std::chrono::steady_clock::now()};
  }
}

}  // namespace erl2d::serve
