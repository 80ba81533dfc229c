// The thesis' PPO (rl/ppo_learner.h, docs/ppo.md), registered as "ppo": [ppo] configures it, a
// fresh one draws its streams from controller_seeds(seed, individual, controller).
#include <memory>

#include "exp/controller_streams.h"
#include "exp/learner_spec.h"
#include "rl/ppo_learner.h"

namespace erl2d::exp {

std::unique_ptr<rl::Learner> make_ppo_learner(const LearnerSpec& s) {
  const int steps = s.config.env.episode_steps;
  if (s.state) return std::make_unique<rl::PpoLearner>(*s.state, steps, s.config.ppo);
  return std::make_unique<rl::PpoLearner>(s.obs_dim, s.act_dim, steps, s.config.ppo,
                                          controller_seeds(s.seed, s.individual, s.controller));
}

}  // namespace erl2d::exp
