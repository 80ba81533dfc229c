#pragma once
// What a learner plug-in (exp/learners/) is made from: the body's widths, the config (each
// algorithm reads its own section) and the keys of a fresh learner's streams, or the state to
// continue from. The registry (exp/learner_registry.h) builds one per make_learner call.
#include <cstdint>
#include <memory>
#include <optional>

#include "exp/config.h"
#include "rl/learner.h"

namespace erl2d::exp {

struct LearnerSpec {
  const Config& config;                          // every section (an algorithm reads its own)
  int obs_dim = 0;                               // observation width of the body
  int act_dim = 0;                               // action width (motors)
  std::uint64_t seed = 0;                        // trial (or train) seed: keys a fresh learner's streams
  std::uint64_t individual = 0;                  // individual id: keys them too
  const std::optional<rl::LearnerState>& state;  // continue from this; none = fresh
  int controller = 0;                            // which of the individual's controllers: keys a fresh one's streams
};

}  // namespace erl2d::exp
