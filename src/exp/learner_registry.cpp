#include "exp/learner_registry.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.h"
#include "exp/controller_streams.h"
#include "rl/ppo_learner.h"

namespace erl2d::exp {
namespace {

// What a registered algorithm is made from.
struct LearnerSpec {
  const Config& config;                         // every section (an algorithm reads its own)
  int obs_dim = 0;                              // observation width of the body
  int act_dim = 0;                              // action width (motors)
  std::uint64_t seed = 0;                       // trial (or train) seed: keys a fresh learner's streams
  std::uint64_t individual = 0;                 // individual id: keys them too
  const std::optional<rl::LearnerState>& state; // continue from this; none = fresh
  int controller = 0;                           // which of the individual's controllers: keys a fresh one's streams
};

std::unique_ptr<rl::Learner> make_ppo(const LearnerSpec& s) {
  const int steps = s.config.env.episode_steps;
  if (s.state) return std::make_unique<rl::PpoLearner>(*s.state, steps, s.config.ppo);
  return std::make_unique<rl::PpoLearner>(s.obs_dim, s.act_dim, steps, s.config.ppo,
                                          controller_seeds(s.seed, s.individual, s.controller));
}

struct Entry {
  const char* name;                                         // experiment.learner's value
  std::unique_ptr<rl::Learner> (*make)(const LearnerSpec&); // the factory
};

// One line per algorithm.
constexpr Entry kLearners[] = {
    {"ppo", make_ppo},
};

}  // namespace

std::vector<std::string> learner_names() {
  std::vector<std::string> out;
  for (const Entry& e : kLearners) out.emplace_back(e.name);
  return out;
}

void check_learner_name(const std::string& name) {
  for (const Entry& e : kLearners)
    if (name == e.name) return;
  require_config(false, "experiment.learner",
                 fmt::format("unknown learner '{}'; known learners: {}", name, fmt::join(learner_names(), ", ")));
}

std::unique_ptr<rl::Learner> make_learner(const Config& config, int obs_dim, int act_dim, std::uint64_t seed,
                                          std::uint64_t individual, const std::optional<rl::LearnerState>& state,
                                          int controller) {
  if (state && state->algorithm != config.experiment.learner)
    throw InputError(fmt::format("a learner state made by learner '{}' cannot continue as experiment.learner '{}' "
                                 "(the config of a run cannot change its algorithm)",
                                 state->algorithm, config.experiment.learner));
  for (const Entry& e : kLearners)
    if (config.experiment.learner == e.name) return e.make({config, obs_dim, act_dim, seed, individual, state, controller});
  check_learner_name(config.experiment.learner);  // throws
  return nullptr;
}

}  // namespace erl2d::exp
