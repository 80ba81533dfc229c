#include "mpi/worker.h"

#include <fmt/format.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/error.h"
#include "exp/config.h"
#include "exp/evaluation.h"
#include "exp/task_codec.h"
#include "mpi/session.h"
#include "mpi/transport.h"
#include "sim/world.h"

namespace erl2d::mpi {
namespace {

using Clock = std::chrono::steady_clock;

struct Job {
  std::uint64_t call = 0;                     // rank 0's call id
  std::uint64_t index = 0;                    // task index within the call
  std::shared_ptr<const exp::Config> config;  // the trial's config
  exp::EvaluationTask task;
  std::shared_ptr<exp::PauseFlag> pause;      // set by a pause message for this call
};

// The evaluation threads and what they hand back to the MPI thread.
class Pool {
 public:
  explicit Pool(int threads) {
    sim::initialize_box2d_globals();
    for (int t = 0; t < threads; ++t) threads_.emplace_back([this] { work(); });
  }
  ~Pool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closing_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  void add(Job job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back(std::move(job));
    }
    wake_.notify_one();
  }
  // The messages finished since the last call; waits up to `wait` for one when there are none.
  std::vector<Message> take(std::chrono::milliseconds wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    outbox_ready_.wait_for(lock, wait, [this] { return !outbox_.empty(); });
    return std::exchange(outbox_, {});
  }

 private:
  void post(Message m) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      outbox_.push_back(std::move(m));
    }
    outbox_ready_.notify_one();
  }
  void work() {
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return closing_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      Message done{.kind = Kind::result, .call = job.call, .index = job.index, .payload = {}};
      try {
        const exp::EvaluationResult r = exp::evaluate(
            job.task, *job.config, job.index,
            [&](std::size_t, int episode, bool failed) {
              post({.kind = Kind::episode, .call = job.call, .index = job.index, .value = episode, .flag = failed, .payload = {}});
            },
            job.pause.get());
        done.payload = exp::encode_result(r);
      } catch (const std::exception& e) {
        done.kind = Kind::error;
        done.payload = e.what();
      }
      post(std::move(done));
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;          // a job arrived, or closing
  std::condition_variable outbox_ready_;  // a message to send
  std::deque<Job> jobs_;
  std::vector<Message> outbox_;
  bool closing_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace

void serve_evaluations(Session& session, int threads, double timeout_s) {
  for (int sig : {SIGINT, SIGTERM, SIGUSR1}) std::signal(sig, SIG_IGN);
  const std::string rank0 = fmt::format("rank {} (worker): rank 0", session.rank());
  Transport transport;
  transport.send(0, {.kind = Kind::hello, .value = threads, .payload = {}});
  std::map<std::uint64_t, std::shared_ptr<const exp::Config>> configs;  // by config id
  struct CallState {
    std::shared_ptr<exp::PauseFlag> pause = std::make_shared<exp::PauseFlag>(false);
    int unfinished = 0;  // its tasks here not yet answered
  };
  std::map<std::uint64_t, CallState> calls;
  int running = 0;  // tasks sent here and not answered yet
  bool stopping = false;
  auto last_heard = Clock::now();
  auto last_sent = Clock::now();
  Pool pool(threads);
  while (!(stopping && running == 0)) {
    int from = 0;
    Message m;
    while (transport.receive(from, m)) {
      last_heard = Clock::now();
      switch (m.kind) {
        case Kind::config: {
          auto c = std::make_shared<exp::Config>(exp::parse_config(m.payload, fmt::format("{}'s config", rank0)));
          if (exp::config_hash(*c) != static_cast<std::uint64_t>(m.value))
            throw RuntimeError(fmt::format("{}'s config does not read back with the same hash here: every rank must "
                                           "run the same erl2d build",
                                           rank0));
          configs[m.index] = std::move(c);
          break;
        }
        case Kind::task: {
          const auto config = configs.find(static_cast<std::uint64_t>(m.value));
          if (config == configs.end())
            throw RuntimeError(fmt::format("{} sent a task for config {} before the config", rank0, m.value));
          CallState& call = calls[m.call];
          ++call.unfinished;
          ++running;
          pool.add({m.call, m.index, config->second, exp::decode_task(m.payload, fmt::format("{}'s task", rank0)),
                    call.pause});
          break;
        }
        case Kind::pause:
          if (auto it = calls.find(m.call); it != calls.end()) *it->second.pause = true;
          break;
        case Kind::stop:
          stopping = true;
          break;
        default:  // heartbeat; nothing else comes from rank 0
          break;
      }
    }
    for (Message& out : pool.take(std::chrono::milliseconds(1))) {
      if (out.kind != Kind::episode) {
        --running;
        if (auto it = calls.find(out.call); it != calls.end() && --it->second.unfinished == 0) calls.erase(it);
      }
      transport.send(0, out);
      last_sent = Clock::now();
    }
    transport.progress();
    const auto now = Clock::now();
    if (now - last_sent >= std::chrono::seconds(1)) {
      transport.send(0, {.kind = Kind::heartbeat, .payload = {}});
      last_sent = now;
    }
    if (std::chrono::duration<double>(now - last_heard).count() > timeout_s)
      throw RuntimeError(fmt::format("{} has been silent for {:.0f} s (--mpi-timeout): lost", rank0, timeout_s));
  }
  transport.flush(timeout_s);
}

}  // namespace erl2d::mpi
