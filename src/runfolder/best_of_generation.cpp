#include "runfolder/best_of_generation.h"

#include <cmath>

namespace erl2d::runfolder {

bool fitter(double fitness, std::uint64_t id, double best_fitness, std::uint64_t best_id) {
  const bool n = std::isnan(fitness), best_n = std::isnan(best_fitness);
  if (n != best_n) return best_n;
  if (!n && fitness != best_fitness) return fitness > best_fitness;
  return id < best_id;
}

std::size_t best_of_generation(std::span<const GenerationRow> rows) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (fitter(rows[i].fitness, rows[i].individual, rows[best].fitness, rows[best].individual)) best = i;
  return best;
}

}  // namespace erl2d::runfolder
