#include "io/trial_snapshot.h"

#include <bit>

namespace erl2d::io {
namespace {

bool same_individual(const evo::Individual& a, const evo::Individual& b) {
  return a.id == b.id && a.parent_id == b.parent_id && a.age == b.age && a.morphology == b.morphology &&
         std::bit_cast<std::uint64_t>(a.fitness) == std::bit_cast<std::uint64_t>(b.fitness);
}

}  // namespace

bool operator==(const TrialSnapshot& a, const TrialSnapshot& b) {
  if (a.config_toml != b.config_toml || a.config_hash != b.config_hash || a.trial != b.trial || a.seed != b.seed ||
      a.next_generation != b.next_generation || a.next_id != b.next_id || a.generations_csv != b.generations_csv ||
      a.population.size() != b.population.size() || a.learners.size() != b.learners.size())
    return false;
  for (std::size_t i = 0; i < a.population.size(); ++i)
    if (!same_individual(a.population[i], b.population[i])) return false;
  for (std::size_t i = 0; i < a.learners.size(); ++i)
    if (a.learners[i].first != b.learners[i].first || !(a.learners[i].second == b.learners[i].second)) return false;
  return true;
}

}  // namespace erl2d::io
