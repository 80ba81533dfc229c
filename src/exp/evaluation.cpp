#include "exp/evaluation.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <algorithm>

#include "exp/episode_runner.h"
#include "sim/model.h"
#include "sim/world.h"

namespace erl2d::exp {

EvaluationResult evaluate(const EvaluationTask& task, const Config& config, std::size_t task_index,
                          const EpisodeProgress& progress, const PauseFlag* pause) {
  EvaluationResult r;
  if (task.episodes < 1 || (pause && pause->load())) return r;
  EpisodeRunner ev(task.morphology, config, task.trial_seed, task.individual, task.learner,
               task.controller);
  r.episodes.reserve(task.episodes);
  for (int e = 0; e < task.episodes; ++e) {
    if (e > 0 && pause && pause->load()) break;
    r.episodes.push_back(ev.run_episode());
    const bool failed = !r.episodes.back().failure.empty();
    if (progress) progress(task_index, e, failed);
    if (failed) {  // the learner is unusable: the evaluation ends failed
      r.failed = true;
      return r;
    }
  }
  r.learner = ev.learner_state();
  return r;
}

struct ThreadDispatcher::Call {
  const std::vector<EvaluationTask>* tasks = nullptr;
  const Config* config = nullptr;
  const EpisodeProgress* progress = nullptr;
  const PauseFlag* pause = nullptr;
  std::vector<EvaluationResult> results;
  std::vector<std::exception_ptr> errors;
  std::size_t next = 0;       // the next unstarted task (guarded by the pool's mutex)
  std::size_t unfinished = 0; // tasks not yet finished (guarded by the pool's mutex)
  std::condition_variable finished;
};

ThreadDispatcher::ThreadDispatcher(int threads) {
  sim::initialize_box2d_globals();  // before any worker touches Box2D
  for (int t = 0; t < std::max(threads, 1); ++t) workers_.emplace_back([this] { work(); });
}

ThreadDispatcher::~ThreadDispatcher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadDispatcher::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return closing_ || !waiting_.empty(); });
    if (waiting_.empty()) return;  // closing, and nothing left to start
    Call& call = *waiting_.front();
    const std::size_t i = call.next++;
    if (call.next == call.tasks->size()) waiting_.pop_front();
    lock.unlock();
    try {
      call.results[i] = evaluate((*call.tasks)[i], *call.config, i, *call.progress, call.pause);
    } catch (...) {
      call.errors[i] = std::current_exception();
    }
    lock.lock();
    if (--call.unfinished == 0) call.finished.notify_all();
  }
}

std::vector<EvaluationResult> ThreadDispatcher::evaluate_all(const std::vector<EvaluationTask>& tasks,
                                                             const Config& config, const EpisodeProgress& progress,
                                                             const PauseFlag* pause) {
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
    waiting_.push_back(&call);
    wake_.notify_all();
    call.finished.wait(lock, [&call] { return call.unfinished == 0; });
  }
  for (const std::exception_ptr& e : call.errors)  // the first failure by task index, whatever finished first
    if (e) std::rethrow_exception(e);
  return std::move(call.results);
}

}  // namespace erl2d::exp
