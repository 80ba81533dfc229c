#pragma once
// One individual's episodes, run with learning: its compiled body, the walker environment on
// it and its learner (experiment.learner's algorithm, exp/learner_registry.h; fresh or
// continued), with the stream keys that determinism rests on. Every place that runs PPO
// episodes on a body (a trial's evaluations, erl2d replay, erl2d train)
// builds it here, so the keys are written once:
//   - a fresh learner's streams: learner_seeds(seed, {individual}) for controller 0, and
//     exp/controller_streams.h's for controllers 1..K-1 (experiment.controllers_per_body);
//   - each episode's reset noise: Stream(seed, kEnvReset, {individual, learner.episodes()}) for
//     controller 0 (controller_reset_stream for the others), keyed by the learner's own episode
//     count, so an episode is the same whether the individual's life ran in one process or
//     across a resume;
//   - with experiment.design_learning = "reinforce", each episode's body: drawn from the
//     individual's design distribution over its genome, Stream(seed, kDesign, {individual,
//     controller, episode}), the evaluation's last episode on the distribution's mean
//     (exp/design_learning.h).
#include <cstdint>
#include <memory>
#include <optional>

#include "env/walker_env.h"
#include "exp/config.h"
#include "exp/design_learning.h"
#include "exp/train_episode.h"
#include "rl/learner_state.h"
#include "rl/learner.h"
#include "sim/model.h"

namespace erl2d::exp {

class EpisodeRunner {
 public:
  // `model` compiled with config.sim; `learner` none = a fresh one for (seed, individual,
  // controller); `controller` keys the streams (0: the one-controller trial's).
  EpisodeRunner(sim::Model model, const Config& config, std::uint64_t seed, std::uint64_t individual,
            const std::optional<rl::LearnerState>& learner, int controller = 0);
  // From the individual's body (its genome), compiled with config.sim and the trial seed's
  // terrain; with design learning on, every episode compiles the body it runs on.
  EpisodeRunner(const morph::Morphology& genome, const Config& config, std::uint64_t seed, std::uint64_t individual,
                const std::optional<rl::LearnerState>& learner, int controller = 0);
  EpisodeRunner(const EpisodeRunner&) = delete;  // env_ refers to model_
  EpisodeRunner& operator=(const EpisodeRunner&) = delete;

  // One episode (reset, env.episode_steps steps with learning, the update); `observe` as StepObserver.
  EpisodeRecord run_episode(const StepObserver& observe = {});

  const sim::Model& model() const { return model_; }  // the last episode's body (with design learning, its sample)
  const env::WalkerEnv& env() const { return env_; }
  const rl::Learner& learner() const { return *learner_; }
  // The learner's state, with the design distribution's parts when the design is learned.
  rl::LearnerState learner_state() const;

 private:
  sim::Model model_;         // the body, compiled
  env::WalkerEnv env_;       // on model_
  std::unique_ptr<rl::Learner> learner_;  // the controller
  std::uint64_t seed_;       // the trial's (or train's) seed: keys every stream
  std::uint64_t individual_; // the individual's id: keys its streams
  int controller_;           // which of its controllers (0 .. controllers_per_body - 1): keys them too
  const Config& config_;
  std::optional<morph::Morphology> genome_;    // with design learning: the body the samples scale
  std::optional<DesignDistribution> design_;   // with design learning: its distribution
};

}  // namespace erl2d::exp
