#pragma once
// The best individual of a generation, as the trial's best/ folder, `erl2d report`, `replay`
// and `render` all pick it: the highest fitness; NaN (a failed evaluation) below every number;
// ties to the lower id.
#include <cstdint>
#include <span>

#include "runfolder/generation_row.h"

namespace erl2d::runfolder {

// Does (fitness, id) beat the best so far (best_fitness, best_id)?
bool fitter(double fitness, std::uint64_t id, double best_fitness, std::uint64_t best_id);

// Index of the best of `rows` (one generation's rows); 0 when rows is empty.
std::size_t best_of_generation(std::span<const GenerationRow> rows);

}  // namespace erl2d::runfolder
