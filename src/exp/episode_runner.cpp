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
      controller_(controller),
      config_(config) {}

EpisodeRunner::EpisodeRunner(const morph::Morphology& genome, const Config& config, std::uint64_t seed,
                             std::uint64_t individual, const std::optional<rl::LearnerState>& learner, int controller)
    : EpisodeRunner(sim::compile(genome, config.sim, seed), config, seed, individual, learner, controller) {
  if (config.experiment.design_learning == DesignLearning::kNone) return;
  genome_ = genome;
  const std::size_t factors = 2 * static_cast<std::size_t>(morph::count_segments(genome.root));
  design_ = learner ? DesignDistribution::from_state(*learner, factors, config.design)
                    : DesignDistribution(factors, config.design);
}

rl::LearnerState EpisodeRunner::learner_state() const {
  rl::LearnerState s = learner_->state();
  if (design_) design_->store(s);
  return s;
}

EpisodeRecord EpisodeRunner::run_episode(const StepObserver& observe) {
  const std::uint64_t episode = learner_->episodes();
  std::vector<double> z;
  std::vector<bool> applied;
  bool sampled = false;
  if (design_) {  // this episode's body: the evaluation's last on the mean, the others sampled
    const auto per_evaluation = static_cast<std::uint64_t>(config_.experiment.episodes_per_generation);
    if ((episode + 1) % per_evaluation == 0) {
      z = design_->mean();
    } else {
      Stream rng(seed_, Purpose::kDesign, {individual_, static_cast<std::uint64_t>(controller_), episode});
      z = design_->sample(rng);
      sampled = true;
    }
    evo::ScaledBody body = evo::scale_segments(*genome_, design_factors(z), config_.mutation, config_.morph);
    model_ = sim::compile(body.body, config_.sim, seed_);  // env_ refers to model_: its next reset builds this body
    applied = std::move(body.applied);
  }
  Stream reset = controller_reset_stream(seed_, individual_, controller_, episode);
  EpisodeRecord rec = observe ? train_episode(*learner_, env_, reset, observe) : train_episode(*learner_, env_, reset);
  if (design_) {
    if (sampled && rec.failure.empty()) design_->update(z, applied, rec.episode_return, config_.design);
    if (rec.learner_hash != 0) rec.learner_hash = rl::hash_learner_state(learner_state());  // the design's too
  }
  return rec;
}

}  // namespace erl2d::exp
