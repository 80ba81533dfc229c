#include "evo/generation.h"

#include <fmt/format.h>

#include "core/error.h"

namespace erl2d::evo {

namespace {

// A plug-in selection that breaks its contract must stop the run, not shape it silently.
void check_survivors(const std::vector<std::size_t>& s, std::size_t n, const Selection& selection) {
  if (n > 0 && s.empty())
    throw RuntimeError(fmt::format("selection '{}' kept no individual of {}: nothing to mutate", selection.name(), n));
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s[k] >= n || (k > 0 && s[k] <= s[k - 1]))
      throw RuntimeError(fmt::format("selection '{}' returned survivor indices that are not ascending "
                                     "indices into the population of {}", selection.name(), n));
}

}  // namespace

GenerationStep next_generation(std::span<const Individual> pop, std::size_t size, const Selection& selection,
                               const Mutation& mutation, Stream& selection_rng, const Stream& mutation_base,
                               std::uint64_t& next_id, const morph::MorphLimits& limits) {
  GenerationStep step;
  step.survivors = selection.survivors(pop, selection_rng);
  check_survivors(step.survivors, pop.size(), selection);
  for (std::size_t slot = 0; step.survivors.size() + slot < size; ++slot) {
    // Parent draws come in slot order from one stream; each mutation has its own split.
    const std::size_t parent = step.survivors[static_cast<std::size_t>(selection_rng.below(step.survivors.size()))];
    Stream rng = mutation_base.split(slot);
    MutationResult r = mutation.mutate(pop[parent].morphology, rng, limits);
    Offspring o{parent, {}, std::move(r.description)};
    o.child.id = next_id++;
    o.child.parent_id = static_cast<std::int64_t>(pop[parent].id);
    o.child.age = 0;
    o.child.morphology = std::move(r.child);
    step.offspring.push_back(std::move(o));
  }
  return step;
}

std::vector<Individual> apply(std::span<const Individual> pop, const GenerationStep& step) {
  std::vector<Individual> next;
  next.reserve(step.survivors.size() + step.offspring.size());
  for (std::size_t i : step.survivors) {
    next.push_back(pop[i]);
    next.back().age += 1;  // AFPO: surviving one selection makes an individual one generation older
  }
  for (const Offspring& o : step.offspring) next.push_back(o.child);
  return next;
}

}  // namespace erl2d::evo
