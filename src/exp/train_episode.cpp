#include "exp/train_episode.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "core/fp_env.h"

namespace erl2d::exp {
namespace {

bool all_finite(std::span<const float> v) {
  for (const float x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

EpisodeRecord train_episode(rl::Learner& learner, env::WalkerEnv& env, Stream& reset_rng) {
  return train_episode(learner, env, reset_rng, StepObserver{});
}

EpisodeRecord train_episode(rl::Learner& learner, env::WalkerEnv& env, Stream& reset_rng,
                            const StepObserver& observe) {
  require_default_fp_env("PPO episode");
  EpisodeRecord rec;
  rec.episode = learner.episodes();
  env.Reset(reset_rng);
  learner.begin_episode();
  env::GaitMeter gait;
  gait.start_episode(env);
  if (observe) observe(env);
  const int steps = env.params().episode_steps;
  double env_return = 0;  // the environment's current episode's return
  for (int step = 0; step < steps; ++step) {
    const std::span<const float> action = learner.act(env.observation());
    if (!all_finite(action)) {
      rec.failure = fmt::format("learning: the policy's action is not finite at step {}", step);
      break;
    }
    const env::StepResult r = env.Step(action);
    if (!std::isfinite(r.reward) || !all_finite(env.observation())) {
      rec.failure = fmt::format("physics: the {} is not finite after step {} (torso x {})",
                                std::isfinite(r.reward) ? "observation" : "reward", step, env.fitness());
      break;
    }
    learner.record(r.reward);
    env_return += r.reward;
    gait.step(env, r);
    if (observe) observe(env);
    if (r.terminated) {  // a complete episode: it sets the record; the next one starts at once
      rec.final_x = env.fitness();
      rec.episode_return = env_return;
      learner.terminate();
      if (step + 1 < steps) {
        env.Reset(reset_rng);
        gait.start_episode(env);
        if (observe) observe(env);
        env_return = 0;
      }
    }
  }
  if (!rec.failure.empty()) {
    rec.episode_return = std::numeric_limits<double>::quiet_NaN();
    rec.final_x = std::numeric_limits<float>::quiet_NaN();
    rec.gait = gait.measures();
    return rec;
  }
  // No termination: the rollout's one episode ran to the time limit, complete. (An episode begun
  // after a termination is shorter than the rollout, so the rollout's end cuts it: the record
  // stays that of the last termination.)
  const env::GaitMeasures measured = gait.measures();
  if (measured.terminations == 0) {
    rec.final_x = env.fitness();
    rec.episode_return = env_return;
  }
  rec.gait = measured;
  rec.update = learner.end_episode(env.observation());
  rec.learner_hash = learner.hash();
  if (!rec.update.fault.empty()) {
    rec.failure = rec.update.fault;
    rec.episode_return = std::numeric_limits<double>::quiet_NaN();
    rec.final_x = std::numeric_limits<float>::quiet_NaN();
  }
  return rec;
}

runfolder::Gait gait_cells(const env::GaitMeasures& g) {
  return runfolder::Gait{g.torso_height, g.torso_contact, g.upright, g.falls, g.terminations};
}

rl::LearnerSeeds learner_seeds(std::uint64_t seed, std::initializer_list<std::uint64_t> indices) {
  return rl::LearnerSeeds{Stream(seed, Purpose::kPolicyInit, indices), Stream(seed, Purpose::kPolicySample, indices),
                          Stream(seed, Purpose::kMinibatch, indices)};
}

}  // namespace erl2d::exp
