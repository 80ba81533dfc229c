#include "exp/evaluator.h"

namespace erl2d::exp {
namespace {

rl::PpoLearner make_learner(const env::WalkerEnv& env, const Config& config, std::uint64_t seed,
                            std::uint64_t individual, const std::optional<rl::LearnerState>& state) {
  const int steps = config.env.episode_steps;
  return state ? rl::PpoLearner(*state, steps, config.ppo)
               : rl::PpoLearner(env.obs_dim(), env.act_dim(), steps, config.ppo, learner_seeds(seed, {individual}));
}

}  // namespace

Evaluator::Evaluator(sim::Model model, const Config& config, std::uint64_t seed, std::uint64_t individual,
                     const std::optional<rl::LearnerState>& learner)
    : model_(std::move(model)),
      env_(model_, config.env),
      learner_(make_learner(env_, config, seed, individual, learner)),
      seed_(seed),
      individual_(individual) {}

EpisodeRecord Evaluator::run_episode(const StepObserver& observe) {
  Stream reset(seed_, Purpose::kEnvReset, {individual_, learner_.episodes()});
  return observe ? train_episode(learner_, env_, reset, observe) : train_episode(learner_, env_, reset);
}

}  // namespace erl2d::exp
