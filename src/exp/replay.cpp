#include "exp/replay.h"

#include "core/error.h"
#include "env/walker_env.h"
#include "rl/ppo_learner.h"

namespace erl2d::exp {

Replay replay_evaluation(const EvaluationTask& task, const Config& config, int every) {
  if (task.episodes < 1) throw InputError("replay: the evaluation has no episode to replay");
  if (every < 1) throw InputError("replay: record every k >= 1 steps");
  Replay out;
  // All episodes but the last through evaluate() itself: the trial's own code path.
  EvaluationTask first = task;
  first.episodes = task.episodes - 1;
  std::optional<rl::LearnerState> state = task.learner;
  if (first.episodes > 0) {
    EvaluationResult r = evaluate(first, config, 0, {});
    out.episodes = std::move(r.episodes);
    state = std::move(r.learner);
  }
  // The last one as evaluate() runs an episode, from the learner state it had reached (the
  // state is the whole learner: snapshots and resumes rely on that).
  out.model = sim::compile(task.morphology, config.sim);
  env::WalkerEnv env(out.model, config.env);
  const int steps = config.env.episode_steps;
  rl::PpoLearner learner = state ? rl::PpoLearner(*state, steps, config.ppo)
                                 : rl::PpoLearner(env.obs_dim(), env.act_dim(), steps, config.ppo,
                                                  learner_seeds(task.trial_seed, {task.individual}));
  Stream reset(task.trial_seed, Purpose::kEnvReset, {task.individual, learner.episodes()});
  const int links = static_cast<int>(out.model.links.size());
  out.episodes.push_back(train_episode(learner, env, reset, [&](const env::WalkerEnv& e) {
    if (e.steps() % every != 0 && e.steps() != steps) return;
    ReplayFrame f{e.steps(), {}};
    f.links.reserve(links);
    for (int l = 0; l < links; ++l) f.links.push_back(e.world().link_state(l));
    out.frames.push_back(std::move(f));
  }));
  return out;
}

}  // namespace erl2d::exp
