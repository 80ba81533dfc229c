#include "exp/train_episode.h"

#include "core/fp_env.h"

namespace erl2d::exp {

EpisodeRecord train_episode(rl::PpoLearner& learner, env::WalkerEnv& env, Stream& reset_rng) {
  return train_episode(learner, env, reset_rng, StepObserver{});
}

EpisodeRecord train_episode(rl::PpoLearner& learner, env::WalkerEnv& env, Stream& reset_rng,
                            const StepObserver& observe) {
  require_default_fp_env("PPO episode");
  EpisodeRecord rec;
  rec.episode = learner.episodes();
  env.Reset(reset_rng);
  learner.begin_episode();
  if (observe) observe(env);
  bool done = false;
  while (!done) {
    const env::StepResult r = env.Step(learner.act(env.observation()));
    learner.record(r.reward);
    rec.episode_return += r.reward;
    done = r.truncated;
    if (observe) observe(env);
  }
  rec.final_x = env.fitness();
  rec.update = learner.end_episode(env.observation());
  rec.learner_hash = learner.hash();
  return rec;
}

rl::LearnerSeeds learner_seeds(std::uint64_t seed, std::initializer_list<std::uint64_t> indices) {
  return rl::LearnerSeeds{Stream(seed, Purpose::kPolicyInit, indices), Stream(seed, Purpose::kPolicySample, indices),
                          Stream(seed, Purpose::kMinibatch, indices)};
}

}  // namespace erl2d::exp
