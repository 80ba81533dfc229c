#include "exp/episode_runner.h"

#include "exp/controller_streams.h"
#include "exp/learner_registry.h"

namespace erl2d::exp {

EpisodeRunner::EpisodeRunner(sim::Model model, const Config& config, std::uint64_t seed, std::uint64_t individual,
                     const std::optional<rl::LearnerState>& learner, int controller)
    : model_(std::move(model)),
      env_(model_, config.env),
      learner_(make_learner(config, env_.obs_dim(), env_.act_dim(), seed, individual, learner, controller)),
      seed_(seed),
      individual_(individual),
      controller_(controller) {}

EpisodeRecord EpisodeRunner::run_episode(const StepObserver& observe) {
  Stream reset = controller_reset_stream(seed_, individual_, controller_, learner_->episodes());
  return observe ? train_episode(*learner_, env_, reset, observe) : train_episode(*learner_, env_, reset);
}

}  // namespace erl2d::exp
