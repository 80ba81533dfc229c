#include "exp/replay.h"

#include "core/error.h"
#include "exp/episode_runner.h"

namespace erl2d::exp {

Replay replay_evaluation(const EvaluationTask& task, const Config& config, int every, const PauseFlag* cancel) {
  if (task.episodes < 1) throw InputError("replay: the evaluation has no episode to replay");
  if (every < 1) throw InputError("replay: record every k >= 1 steps");
  Replay out;
  // All episodes but the last through evaluate() itself: the trial's own code path.
  EvaluationTask first = task;
  first.episodes = task.episodes - 1;
  std::optional<rl::LearnerState> state = task.learner;
  if (first.episodes > 0) {
    EvaluationResult r = evaluate(first, config, 0, {}, cancel);
    if (cancel && *cancel) throw RuntimeError("replay: cancelled");
    out.episodes = std::move(r.episodes);
    state = std::move(r.learner);
  }
  // The last one as evaluate() runs an episode, from the learner state it had reached (the
  // state is the whole learner: snapshots and resumes rely on that).
  EpisodeRunner ev(task.morphology, config, task.trial_seed, task.individual, state,
               task.controller);
  const int steps = config.env.episode_steps;
  const int links = static_cast<int>(ev.model().links.size());  // design learning scales sizes, never the links
  // The observer sees the env after its first reset, after every step, and after each reset that
  // follows a termination (env.steps() back at 0). It keeps the latest pose, so that the pose a
  // termination ended an episode at is recorded even off the `every` grid.
  int rollout_step = 0, episode = 0, last_step = -1;
  bool latest_recorded = false;
  ReplayFrame latest;
  auto pose_of = [&](const env::WalkerEnv& e) {
    ReplayFrame f{e.steps(), rollout_step, episode, false, {}};
    f.links.reserve(links);
    for (int l = 0; l < links; ++l) f.links.push_back(e.world().link_state(l));
    return f;
  };
  out.episodes.push_back(ev.run_episode([&](const env::WalkerEnv& e) {
    if (e.steps() == 0 && last_step > 0) {  // a reset after a termination: the last pose was terminal
      latest.terminated = true;
      if (latest_recorded) out.frames.back().terminated = true;
      else out.frames.push_back(std::move(latest));
      ++episode;
    } else if (e.steps() > 0) {
      ++rollout_step;
    }
    last_step = e.steps();
    const bool record = e.steps() == 0 || rollout_step % every == 0 || rollout_step == steps;
    if (record) {
      out.frames.push_back(pose_of(e));
      latest_recorded = true;
    } else {
      latest = pose_of(e);
      latest_recorded = false;
    }
  }));
  out.model = ev.model();  // the body the last episode ran on (with design learning, the mean body)
  // A termination on the rollout's last step has no reset after it: the gait's count says so.
  int seen = 0;
  for (const ReplayFrame& f : out.frames) seen += f.terminated ? 1 : 0;
  if (!out.frames.empty() && out.episodes.back().gait.terminations > seen) out.frames.back().terminated = true;
  return out;
}

}  // namespace erl2d::exp
