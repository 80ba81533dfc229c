#pragma once
// One generation step of the outer loop: select survivors, refill with mutants of them.
//
// Every random draw comes from the streams passed in: parent choice from selection_rng (after
// the selection operator's own draws, if any), each mutation from its own split of
// mutation_base, so the child in slot k depends only on its parent and (mutation_base, k).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/rng.h"
#include "evo/individual.h"
#include "evo/mutation.h"
#include "evo/selection.h"
#include "morph/morphology.h"

namespace erl2d::evo {

struct Offspring {
  std::size_t parent_index;  // index into the population passed to next_generation
  Individual child;          // age 0, parent_id = the parent's id, fresh id, fitness 0 (unevaluated)
  std::string mutation;      // the mutation's description of what changed
};

struct GenerationStep {
  std::vector<std::size_t> survivors;  // indices into the population, ascending (not yet aged)
  std::vector<Offspring> offspring;    // in slot order 0, 1, ...
};

// Applies selection to pop; refills up to `size` with mutants of survivors chosen uniformly with
// selection_rng (one below() draw per offspring, in slot order), offspring slot k mutated with
// mutation_base.split(k). Children get age 0, parent_id = the parent's id and ids next_id,
// next_id + 1, ... (next_id is advanced). No offspring when the survivors already number `size`
// or more. Throws erl2d::RuntimeError when the selection returns no survivors from a non-empty
// population, or indices that are not ascending and in range (an operator bug).
GenerationStep next_generation(std::span<const Individual> pop, std::size_t size,
                               const Selection& selection, const Mutation& mutation,
                               Stream& selection_rng, const Stream& mutation_base,
                               std::uint64_t& next_id, const morph::MorphLimits& limits);

// The next population: the survivors of step (copies, age + 1, in index order) followed by its
// offspring (in slot order). Call it as evo::apply: with a std::vector argument, argument-dependent
// lookup also finds std::apply, which is chosen and does not compile.
std::vector<Individual> apply(std::span<const Individual> pop, const GenerationStep& step);

}  // namespace erl2d::evo
