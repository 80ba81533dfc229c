#include "io/trial_snapshot.h"

#include <algorithm>

#include <bit>

#include "runfolder/csv_table.h"

namespace erl2d::io {
namespace {

using runfolder::same_rows;

bool same_individual(const evo::Individual& a, const evo::Individual& b) {
  return a.id == b.id && a.parent_id == b.parent_id && a.age == b.age && a.morphology == b.morphology &&
         std::bit_cast<std::uint64_t>(a.fitness) == std::bit_cast<std::uint64_t>(b.fitness);
}

bool same_episode(const EpisodeDone& a, const EpisodeDone& b) {
  return a.episode == b.episode && a.learner_hash == b.learner_hash && a.failure == b.failure &&
         std::bit_cast<std::uint64_t>(a.episode_return) == std::bit_cast<std::uint64_t>(b.episode_return) &&
         std::bit_cast<std::uint32_t>(a.final_x) == std::bit_cast<std::uint32_t>(b.final_x);
}

}  // namespace

bool evaluation_finished(const TrialSnapshot& s, std::size_t i, int per_individual) {
  const auto& done = s.generation_episodes[i];
  return done.size() >= static_cast<std::size_t>(per_individual) || (!done.empty() && !done.back().failure.empty());
}

std::size_t episodes_in_progress(const TrialSnapshot& s, int per_individual) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.generation_episodes.size(); ++i)
    n += evaluation_finished(s, i, per_individual) ? static_cast<std::size_t>(per_individual)
                                                   : s.generation_episodes[i].size();
  return n;
}

const rl::LearnerState* find_learner(const TrialSnapshot& s, std::uint64_t individual, int controller) {
  const auto it = std::lower_bound(s.learners.begin(), s.learners.end(), std::pair{individual, controller},
                                   [](const ControllerLearner& c, const std::pair<std::uint64_t, int>& key) {
                                     return std::pair{c.individual, c.controller} < key;
                                   });
  return it != s.learners.end() && it->individual == individual && it->controller == controller ? &it->learner
                                                                                                : nullptr;
}

bool operator==(const TrialSnapshot& a, const TrialSnapshot& b) {
  if (a.config_toml != b.config_toml || a.config_hash != b.config_hash || a.trial != b.trial || a.seed != b.seed ||
      a.next_generation != b.next_generation || a.next_id != b.next_id || !same_rows(a.generation_rows, b.generation_rows) ||
      !same_rows(a.episode_rows, b.episode_rows) || !same_rows(a.failure_rows, b.failure_rows) ||
      a.generation_episodes.size() != b.generation_episodes.size() ||
      a.population.size() != b.population.size() || a.learners.size() != b.learners.size() ||
      a.controllers != b.controllers || !same_rows(a.controller_rows, b.controller_rows))
    return false;
  for (std::size_t i = 0; i < a.learners.size(); ++i) {
    const ControllerLearner &x = a.learners[i], &y = b.learners[i];
    if (x.individual != y.individual || x.controller != y.controller || !(x.learner == y.learner)) return false;
  }
  for (std::size_t i = 0; i < a.population.size(); ++i)
    if (!same_individual(a.population[i], b.population[i])) return false;
  for (std::size_t i = 0; i < a.generation_episodes.size(); ++i) {
    const auto &x = a.generation_episodes[i], &y = b.generation_episodes[i];
    if (x.size() != y.size()) return false;
    for (std::size_t e = 0; e < x.size(); ++e)
      if (!same_episode(x[e], y[e])) return false;
  }
  return true;
}

}  // namespace erl2d::io
