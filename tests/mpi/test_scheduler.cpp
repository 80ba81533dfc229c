// Rank 0's rules (mpi/scheduler.h) one at a time, without MPI: messages are recorded instead of
// sent, the clock is passed in. Assignment, results by index, errors, pauses, heartbeats, the
// loss of a silent worker, and finishing.
#include <catch2/catch.hpp>

#include <atomic>
#include <string>
#include <vector>

#include "core/error.h"
#include "exp/config.h"
#include "exp/task_codec.h"
#include "mpi/scheduler.h"

using namespace erl2d;
using mpi::Clock;
using mpi::Kind;
using mpi::Message;

namespace {

struct Sent {
  int rank = 0;
  Message m;
};

// A scheduler over workers with the given threads (rank r has threads[r-1]), its messages recorded.
struct Bench {
  std::vector<Sent> sent;
  std::vector<std::string> lost;
  Clock::time_point t0 = Clock::now();
  mpi::Scheduler s;

  explicit Bench(std::vector<int> threads, double timeout_s = 5)
      : s(with_rank0(std::move(threads)), timeout_s, [this](int r, const Message& m) { sent.push_back({r, m}); },
          [this](const std::string& why) { lost.push_back(why); }, t0) {}

  static std::vector<int> with_rank0(std::vector<int> threads) {
    threads.insert(threads.begin(), 0);
    return threads;
  }
  // The sent messages of one kind, as "rank:call:index".
  std::vector<std::string> of(Kind k) const {
    std::vector<std::string> out;
    for (const Sent& x : sent)
      if (x.m.kind == k) out.push_back(std::to_string(x.rank) + ":" + std::to_string(x.m.call) + ":" +
                                       std::to_string(x.m.index));
    return out;
  }
  Clock::time_point at(double seconds) const {
    return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }
};

std::vector<exp::EvaluationTask> tasks(int n, std::uint64_t first_individual = 0) {
  std::vector<exp::EvaluationTask> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)].individual = first_individual + static_cast<std::uint64_t>(i);
  return out;
}

mpi::ScheduledCall call_of(const std::vector<exp::EvaluationTask>& t, const exp::Config& config,
                           const exp::PauseFlag* pause = nullptr) {
  mpi::ScheduledCall c;
  c.tasks = &t;
  c.config = &config;
  c.pause = pause;
  return c;
}

Message result_for(std::uint64_t call, std::size_t index, float final_x) {
  exp::EvaluationResult r;
  r.episodes.resize(1);
  r.episodes[0].final_x = final_x;
  return {.kind = Kind::result, .call = call, .index = index, .payload = exp::encode_result(r)};
}

}  // namespace

TEST_CASE("scheduler: each worker gets tasks up to its threads, the oldest call's first, its config once",
          "[mpi][scheduler]") {
  Bench b({2, 1});
  const exp::Config config;
  const auto ta = tasks(2), tb = tasks(3, 10);
  mpi::ScheduledCall a = call_of(ta, config), c = call_of(tb, config);
  b.s.add(a);
  b.s.add(c);
  CHECK(a.id == 1);
  CHECK(c.id == 2);
  b.s.assign(2);
  CHECK(b.of(Kind::task) == std::vector<std::string>{"1:1:0", "1:1:1", "2:2:0"});
  CHECK(b.of(Kind::config) == std::vector<std::string>{"1:0:1", "2:0:1"});  // one config, id 1, to each worker
  CHECK(b.s.in_flight(1) == 2);
  CHECK(b.s.in_flight(2) == 1);
  b.sent.clear();
  b.s.assign(2);  // nothing free: nothing sent
  CHECK(b.sent.empty());

  b.s.receive(1, result_for(1, 1, 2.5f), b.at(0.1));
  b.s.assign(2);
  CHECK(b.of(Kind::task) == std::vector<std::string>{"1:2:1"});  // the freed thread takes call 2's next
  CHECK(b.of(Kind::config).empty());                              // rank 1 has that config
  CHECK(a.results[1].episodes.at(0).final_x == 2.5f);
  CHECK(b.s.take_finished().empty());
  b.s.receive(1, result_for(1, 0, 1.0f), b.at(0.2));
  const auto done = b.s.take_finished();
  REQUIRE(done.size() == 1);
  CHECK(done[0] == &a);
  CHECK_FALSE(b.s.idle());
}

TEST_CASE("scheduler: workers in use limit assignment, and a second config goes out before its first task",
          "[mpi][scheduler]") {
  Bench b({1, 1});
  exp::Config one, two;
  two.experiment.population = one.experiment.population + 2;
  const auto ta = tasks(1), tb = tasks(1);
  mpi::ScheduledCall a = call_of(ta, one), c = call_of(tb, two);
  b.s.add(a);
  b.s.add(c);
  b.s.assign(1);  // rank 1 only
  CHECK(b.of(Kind::task) == std::vector<std::string>{"1:1:0"});
  b.s.receive(1, result_for(1, 0, 0), b.at(0.1));
  b.sent.clear();
  b.s.assign(1);
  REQUIRE(b.sent.size() == 2);
  CHECK(b.sent[0].m.kind == Kind::config);
  CHECK(b.sent[0].m.index == 2);
  CHECK(static_cast<std::uint64_t>(b.sent[0].m.value) == exp::config_hash(two));
  CHECK(b.sent[1].m.kind == Kind::task);
  CHECK(b.sent[1].m.value == 2);  // the task names its config id
}

TEST_CASE("scheduler: a worker's error lands at its task index naming rank and individual, late answers are ignored",
          "[mpi][scheduler]") {
  Bench b({2});
  const exp::Config config;
  const auto t = tasks(2, 40);
  mpi::ScheduledCall a = call_of(t, config);
  b.s.add(a);
  b.s.assign(1);
  b.s.receive(1, {.kind = Kind::error, .call = 1, .index = 1, .payload = "out of memory"}, b.at(0.1));
  REQUIRE(a.errors[1]);
  CHECK_THROWS_WITH(std::rethrow_exception(a.errors[1]), "rank 1, evaluating individual 41: out of memory");
  b.s.receive(1, {.kind = Kind::result, .call = 1, .index = 1, .payload = "late"}, b.at(0.2));  // not in flight
  CHECK(a.unfinished == 1);
  b.s.receive(1, {.kind = Kind::result, .call = 1, .index = 0, .payload = "garbage"}, b.at(0.3));
  REQUIRE(a.errors[0]);  // a result that does not decode is that task's error
  CHECK_THROWS_AS(std::rethrow_exception(a.errors[0]), InputError);
  CHECK(b.s.take_finished().size() == 1);
}

TEST_CASE("scheduler: a pause flag stops a call's unsent tasks and tells the workers running its tasks",
          "[mpi][scheduler]") {
  Bench b({1, 1, 1});
  const exp::Config config;
  const auto t = tasks(5);
  exp::PauseFlag pause{false};
  mpi::ScheduledCall a = call_of(t, config, &pause);
  b.s.add(a);
  b.s.assign(2);  // tasks 0 and 1 to ranks 1 and 2; rank 3 not in use
  b.s.check_pauses();
  CHECK(b.of(Kind::pause).empty());
  pause = true;
  b.s.check_pauses();
  CHECK(b.of(Kind::pause) == std::vector<std::string>{"1:1:0", "2:1:0"});
  CHECK(a.unfinished == 2);  // tasks 2-4 count as not started
  b.sent.clear();
  b.s.assign(3);
  CHECK(b.of(Kind::task).empty());
  b.s.receive(1, result_for(1, 0, 0), b.at(0.1));
  b.s.receive(2, result_for(1, 1, 0), b.at(0.1));
  CHECK(b.s.take_finished().size() == 1);
  CHECK(a.results[4].episodes.empty());  // not started
}

TEST_CASE("scheduler: heartbeats once a second, a silent worker is lost, its tasks not started, every call paused",
          "[mpi][scheduler]") {
  Bench b({1, 1}, /*timeout_s=*/2);
  const exp::Config config;
  const auto ta = tasks(3), tb = tasks(2);
  mpi::ScheduledCall a = call_of(ta, config), c = call_of(tb, config);
  b.s.add(a);
  b.s.add(c);
  b.s.assign(2);  // a's tasks 0 -> rank 1, 1 -> rank 2
  b.s.heartbeat(b.at(0.5));
  CHECK(b.of(Kind::heartbeat).empty());
  b.s.heartbeat(b.at(1.0));
  CHECK(b.of(Kind::heartbeat) == std::vector<std::string>{"1:0:0", "2:0:0"});

  b.s.receive(1, {.kind = Kind::heartbeat, .payload = {}}, b.at(1.5));  // rank 1 speaks, rank 2 does not
  b.s.check_silence(b.at(2.0));
  CHECK(b.lost.empty());  // exactly the timeout is not past it
  b.sent.clear();
  b.s.check_silence(b.at(2.5));
  REQUIRE(b.lost == std::vector<std::string>{"rank 2 sent nothing for 2 s (--mpi-timeout): it died or hangs"});
  CHECK(b.s.lost(2));
  CHECK_FALSE(b.s.lost(1));
  CHECK(b.of(Kind::pause) == std::vector<std::string>{"1:1:0"});  // only live workers running a's tasks
  CHECK(a.unfinished == 1);  // rank 1's task; rank 2's and the unsent one: not started
  CHECK(c.unfinished == 0);
  b.s.receive(2, result_for(1, 1, 0), b.at(2.6));  // a lost rank's late answer
  CHECK(a.results[1].episodes.empty());
  b.s.heartbeat(b.at(3.0));
  CHECK(b.of(Kind::heartbeat) == std::vector<std::string>{"1:0:0"});
  b.s.receive(1, result_for(1, 0, 0), b.at(3.1));
  CHECK(b.s.take_finished().size() == 2);
  CHECK(b.s.idle());
  b.sent.clear();
  CHECK_FALSE(b.s.stop_workers());  // a rank was lost
  CHECK(b.of(Kind::stop) == std::vector<std::string>{"1:0:0"});
}

TEST_CASE("scheduler: episode messages reach the call's progress with task, episode and failure", "[mpi][scheduler]") {
  Bench b({1});
  const exp::Config config;
  const auto t = tasks(1);
  std::vector<std::string> seen;
  const exp::EpisodeProgress progress = [&](std::size_t task, int episode, bool failed) {
    seen.push_back(std::to_string(task) + ":" + std::to_string(episode) + (failed ? " failed" : ""));
  };
  mpi::ScheduledCall a = call_of(t, config);
  a.progress = &progress;
  b.s.add(a);
  b.s.assign(1);
  b.s.receive(1, {.kind = Kind::episode, .call = 1, .index = 0, .value = 0, .payload = {}}, b.at(0.1));
  b.s.receive(1, {.kind = Kind::episode, .call = 1, .index = 0, .value = 1, .flag = true, .payload = {}}, b.at(0.2));
  b.s.receive(1, {.kind = Kind::episode, .call = 9, .index = 0, .value = 0, .payload = {}}, b.at(0.3));  // no such call
  CHECK(seen == std::vector<std::string>{"0:0", "0:1 failed"});
  CHECK(b.s.stop_workers());
}
