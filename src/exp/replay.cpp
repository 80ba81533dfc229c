#include "exp/replay.h"

#include "core/error.h"
#include "exp/evaluator.h"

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
  Evaluator ev(sim::compile(task.morphology, config.sim, task.trial_seed), config, task.trial_seed, task.individual, state,
               task.controller);
  out.model = ev.model();
  const int steps = config.env.episode_steps;
  const int links = static_cast<int>(out.model.links.size());
  out.episodes.push_back(ev.run_episode([&](const env::WalkerEnv& e) {
    if (e.steps() % every != 0 && e.steps() != steps) return;
    ReplayFrame f{e.steps(), {}};
    f.links.reserve(links);
    for (int l = 0; l < links; ++l) f.links.push_back(e.world().link_state(l));
    out.frames.push_back(std::move(f));
  }));
  return out;
}

}  // namespace erl2d::exp
