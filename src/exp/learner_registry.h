#pragma once
// Controllers by name: config key experiment.learner picks the algorithm every evaluation,
// replay and `erl2d train` uses ("ppo", the thesis' PPO; "es", OpenAI-ES, rl/es_learner.h). A learner is a
// plug-in: its factory in a file of exp/learners/ and one line in exp/learners/plugins.def
// (exp/learner_spec.h says what the factory gets); the algorithm implements rl::Learner.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exp/config.h"
#include "rl/learner.h"

namespace erl2d::exp {

// A learner for a body with these widths: continuing from `state`, or fresh with the streams
// of (seed, individual, controller) (exp/controller_streams.h; controller 0's are
// exp/train_episode.h's learner_seeds(seed, {individual})). InputError naming
// experiment.learner when config names no registered algorithm, or another one than the state's.
std::unique_ptr<rl::Learner> make_learner(const Config& config, int obs_dim, int act_dim, std::uint64_t seed,
                                          std::uint64_t individual, const std::optional<rl::LearnerState>& state,
                                          int controller = 0);

// The registered names, in registration order.
std::vector<std::string> learner_names();

// InputError naming experiment.learner and the known names unless `name` is registered.
void check_learner_name(const std::string& name);

}  // namespace erl2d::exp
