#pragma once
// One episode of a learner on its body: roll out env.episode_steps steps, then update.
// This is the unit of work of every experiment (ERL evaluations, RL-only, `erl2d train`).
// With a health rule that terminates (env.terminate_when_unhealthy) the rollout stays
// env.episode_steps steps: the environment is reset after each termination and the rollout goes
// on (SB3's n_steps rollouts), so every update sees the same number of samples; its "final x"
// and "return" are those of the rollout's last complete episode (ended by termination or by the
// time limit; the one the rollout's end cuts is not complete).
#include <cstdint>
#include <functional>
#include <string>

#include "env/gait_meter.h"
#include "env/walker_env.h"
#include "rl/learner.h"
#include "rl/ppo_learner.h"
#include "runfolder/gait_cells.h"

namespace erl2d::exp {

struct EpisodeRecord {
  std::uint64_t episode = 0;       // index of this episode in the learner's life (0-based)
  double episode_return = 0;       // sum of unscaled rewards of the last complete episode, in double in step order
  float final_x = 0;               // torso x after the last complete episode's last step, m (the fitness)
  env::GaitMeasures gait;          // the gait measures over the whole rollout (env/gait_meter.h)
  std::uint64_t learner_hash = 0;  // hash of the whole learner state after the update
  rl::UpdateStats update;          // what the learner's update did
  std::string failure;             // non-empty: a NaN or infinity arose in physics or learning (what, where);
                                   // the episode stopped there and the learner is unusable
};

// Resets env with `reset_rng`, runs one episode with learner acting and learning. Checks every
// step's action, observation and reward, and the update, for NaN and infinity: the first one
// found ends the episode with `failure` saying where it arose.
EpisodeRecord train_episode(rl::Learner& learner, env::WalkerEnv& env, Stream& reset_rng);

// Called with the env after its reset and after every step (env.steps() says which; 0 again
// after a reset that follows a termination): to record an episode (erl2d replay), never to change it.
using StepObserver = std::function<void(const env::WalkerEnv&)>;

// The same episode, with `observe` called as StepObserver says; the same bits as without it.
EpisodeRecord train_episode(rl::Learner& learner, env::WalkerEnv& env, Stream& reset_rng,
                            const StepObserver& observe);

// The gait measures as the results files hold them.
runfolder::Gait gait_cells(const env::GaitMeasures& g);

// The streams of a fresh learner for (seed, indices...): init, actions, minibatches.
rl::LearnerSeeds learner_seeds(std::uint64_t seed, std::initializer_list<std::uint64_t> indices);

}  // namespace erl2d::exp
