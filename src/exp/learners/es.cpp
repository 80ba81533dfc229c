// OpenAI-ES (rl/es_learner.h, docs/es.md), registered as "es": [es] configures it, a fresh one
// draws its streams from controller_seeds(seed, individual, controller), as PPO does: the
// initial weights from the init stream, the noise key from the action stream.
#include <memory>

#include "exp/controller_streams.h"
#include "exp/learner_spec.h"
#include "rl/es_learner.h"

namespace erl2d::exp {

std::unique_ptr<rl::Learner> make_es_learner(const LearnerSpec& s) {
  if (s.state) return std::make_unique<rl::EsLearner>(*s.state, s.config.es);
  return std::make_unique<rl::EsLearner>(s.obs_dim, s.act_dim, s.config.es,
                                         controller_seeds(s.seed, s.individual, s.controller));
}

}  // namespace erl2d::exp
