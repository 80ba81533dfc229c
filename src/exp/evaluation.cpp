#include "exp/evaluation.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "env/walker_env.h"
#include "rl/ppo_learner.h"
#include "sim/model.h"
#include "sim/world.h"

namespace erl2d::exp {

EvaluationResult evaluate(const EvaluationTask& task, const Config& config, std::size_t task_index,
                          const EpisodeProgress& progress, const PauseFlag* pause) {
  EvaluationResult r;
  if (task.episodes < 1 || (pause && pause->load())) return r;
  const sim::Model model = sim::compile(task.morphology, config.sim);
  env::WalkerEnv env(model, config.env);
  const int steps = config.env.episode_steps;
  rl::PpoLearner learner = task.learner
                               ? rl::PpoLearner(*task.learner, steps, config.ppo)
                               : rl::PpoLearner(env.obs_dim(), env.act_dim(), steps, config.ppo,
                                                learner_seeds(task.trial_seed, {task.individual}));
  r.episodes.reserve(task.episodes);
  for (int e = 0; e < task.episodes; ++e) {
    if (e > 0 && pause && pause->load()) break;
    // Keyed by the learner's own episode count, so an episode's reset noise is the same
    // whether the individual's life ran in one process or across a resume.
    Stream reset(task.trial_seed, Purpose::kEnvReset, {task.individual, learner.episodes()});
    r.episodes.push_back(train_episode(learner, env, reset));
    const bool failed = !r.episodes.back().failure.empty();
    if (progress) progress(task_index, e, failed);
    if (failed) {  // the learner is unusable: the evaluation ends failed
      r.failed = true;
      return r;
    }
  }
  r.learner = learner.state();
  return r;
}

std::vector<EvaluationResult> ThreadDispatcher::evaluate_all(const std::vector<EvaluationTask>& tasks,
                                                             const Config& config, const EpisodeProgress& progress,
                                                             const PauseFlag* pause) {
  std::vector<EvaluationResult> results(tasks.size());
  std::vector<std::exception_ptr> errors(tasks.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next.fetch_add(1); i < tasks.size(); i = next.fetch_add(1)) {
      try {
        results[i] = evaluate(tasks[i], config, i, progress, pause);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const int n = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads_), tasks.size()));
  sim::initialize_box2d_globals();  // before any worker touches Box2D
  if (n <= 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < n; ++t) pool.emplace_back(work);
    for (std::thread& t : pool) t.join();
  }
  for (const std::exception_ptr& e : errors)  // the first failure by task index, whatever finished first
    if (e) std::rethrow_exception(e);
  return results;
}

}  // namespace erl2d::exp
