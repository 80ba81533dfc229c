#pragma once
// The replays a page asks for (picture/checked_replay.h: recomputed from the snapshot and checked
// against the record bit for bit, as erl2d replay does), computed one at a time on one thread at
// the lowest priority (SCHED_IDLE, nice 19), so that a run beside the page loses no time to
// them, and kept: the same request is answered from memory. A request the folder cannot answer
// (the snapshot it needs was not kept, say) is refused with the reason.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <tuple>

namespace erl2d::serve {

struct ReplayAnswer {
  enum Kind { kReady, kPending, kRefused } kind = kPending;
  std::string svg;      // kReady: the animated SVG
  std::string check;    // kReady: what the comparison with the record found, in words
  bool same = false;    // kReady: bit-identical to the record
  std::string reason;   // kRefused: why (the replay's own message)
  int waiting = 0;      // kPending: requests ahead of it, this one included
};

class ReplayQueue {
 public:
  // At most `max_kept` answers kept (the oldest go first), at most `max_waiting` requests queued.
  explicit ReplayQueue(std::size_t max_kept = 24, std::size_t max_waiting = 16);
  ~ReplayQueue();
  ReplayQueue(const ReplayQueue&) = delete;
  ReplayQueue& operator=(const ReplayQueue&) = delete;

  // Generation g's best of the trial folder: its answer when there is one, else queued (or
  // refused when the queue is full).
  ReplayAnswer ask(const std::string& trial_dir, int g);

  // Ends a replay in progress at its next episode, and every later one at once (stopping).
  void cancel() { cancel_ = true; }

 private:
  using Key = std::tuple<std::string, int, std::string>;  // trial folder, generation, generations.csv's stamp
  void work();
  std::size_t max_kept_, max_waiting_;
  std::atomic<bool> cancel_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::deque<Key> waiting_;
  std::map<Key, std::pair<ReplayAnswer, std::chrono::steady_clock::time_point>> kept_;
  std::thread thread_;
};

}  // namespace erl2d::serve
