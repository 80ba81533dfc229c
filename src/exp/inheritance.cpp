#include "exp/inheritance.h"

#include <map>
#include <string>

#include "env/walker_env.h"
#include "exp/learner_registry.h"
#include "sim/model.h"

namespace erl2d::exp {
namespace {

rl::EntrySource sources(const std::vector<std::string>& parent, const std::vector<std::string>& child) {
  std::map<std::string, int> where;
  for (std::size_t i = 0; i < parent.size(); ++i) where.emplace(parent[i], static_cast<int>(i));
  rl::EntrySource s;
  s.reserve(child.size());
  for (const std::string& name : child) {
    const auto it = where.find(name);
    s.push_back(it == where.end() ? -1 : it->second);
  }
  return s;
}

}  // namespace

SignalSources signal_sources(const morph::Morphology& parent, const morph::Morphology& child, const Config& config) {
  const env::SignalNames p = env::signal_names(sim::compile(parent, config.sim), config.env);
  const env::SignalNames c = env::signal_names(sim::compile(child, config.sim), config.env);
  SignalSources s{sources(p.observation, c.observation), sources(p.action, c.action)};
  for (const int a : s.action) s.kept_motors += a >= 0 ? 1 : 0;
  return s;
}

rl::LearnerState inherited_learner(const Config& config, const morph::Morphology& parent,
                                   const morph::Morphology& child, const rl::LearnerState& parent_learner,
                                   std::uint64_t seed, std::uint64_t child_id, int controller) {
  return inherited_learner(config, signal_sources(parent, child, config), parent_learner, seed, child_id, controller);
}

rl::LearnerState inherited_learner(const Config& config, const SignalSources& s,
                                   const rl::LearnerState& parent_learner, std::uint64_t seed, std::uint64_t child_id,
                                   int controller) {
  const int obs_dim = static_cast<int>(s.observation.size()), act_dim = static_cast<int>(s.action.size());
  const rl::LearnerState fresh =
      make_learner(config, obs_dim, act_dim, seed, child_id, std::nullopt, controller)->state();
  return rl::inherit_learner(parent_learner, fresh, s.observation, s.action);
}

}  // namespace erl2d::exp
