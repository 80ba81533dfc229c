#pragma once
// One episode of a learner on its body: roll out env.episode_steps steps, then update.
// This is the unit of work of every experiment (ERL evaluations, RL-only, `erl2d train`).
#include <cstdint>
#include <functional>
#include <string>

#include "env/walker_env.h"
#include "rl/learner.h"
#include "rl/ppo_learner.h"

namespace erl2d::exp {

struct EpisodeRecord {
  std::uint64_t episode = 0;       // index of this episode in the learner's life (0-based)
  double episode_return = 0;       // sum of unscaled rewards, summed in double in step order
  float final_x = 0;               // torso x after the last step, m (the fitness)
  std::uint64_t learner_hash = 0;  // hash of the whole learner state after the update
  rl::UpdateStats update;          // what the learner's update did
  std::string failure;             // non-empty: a NaN or infinity arose in physics or learning (what, where);
                                   // the episode stopped there and the learner is unusable
};

// Resets env with `reset_rng`, runs one episode with learner acting and learning. Checks every
// step's action, observation and reward, and the update, for NaN and infinity: the first one
// found ends the episode with `failure` saying where it arose.
EpisodeRecord train_episode(rl::Learner& learner, env::WalkerEnv& env, Stream& reset_rng);

// Called with the env after its reset and after every step (env.steps() says which): to record
// an episode (erl2d replay), never to change it.
using StepObserver = std::function<void(const env::WalkerEnv&)>;

// The same episode, with `observe` called as StepObserver says; the same bits as without it.
EpisodeRecord train_episode(rl::Learner& learner, env::WalkerEnv& env, Stream& reset_rng,
                            const StepObserver& observe);

// The streams of a fresh learner for (seed, indices...): init, actions, minibatches.
rl::LearnerSeeds learner_seeds(std::uint64_t seed, std::initializer_list<std::uint64_t> indices);

}  // namespace erl2d::exp
