#include "exp/learner_registry.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.h"
#include "exp/learner_spec.h"

namespace erl2d::exp {

// The learners' factories, declared from their registration lines (learners/plugins.def).
#define ERL2D_LEARNER(name, factory) std::unique_ptr<rl::Learner> factory(const LearnerSpec&);
#include "exp/learners/plugins.def"
#undef ERL2D_LEARNER

namespace {

struct Entry {
  const char* name;                                         // experiment.learner's value
  std::unique_ptr<rl::Learner> (*make)(const LearnerSpec&); // the factory
};

// In learners/plugins.def order.
constexpr Entry kLearners[] = {
#define ERL2D_LEARNER(name, factory) {name, factory},
#include "exp/learners/plugins.def"
#undef ERL2D_LEARNER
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
