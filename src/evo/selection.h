#pragma once
// The selection interface: which members of a population survive into the next generation.
//
// Operators are looked up by name (evo/registry.h, config key experiment.selection); see
// docs/evolution.md for the built-in ones and how to add one.
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "core/rng.h"
#include "evo/individual.h"

namespace erl2d::evo {

class Selection {
 public:
  virtual ~Selection() = default;
  // The name it is registered under (the value of experiment.selection).
  virtual std::string_view name() const = 0;
  // Indices into pop of the survivors, ascending. Must be deterministic given (pop, rng).
  virtual std::vector<std::size_t> survivors(std::span<const Individual> pop, Stream& rng) const = 0;
};

// The fitness the built-in operators rank by: a failed evaluation (NaN) ranks as -infinity, below
// every real fitness; two failures tie.
inline double ranked_fitness(const Individual& x) {
  return std::isnan(x.fitness) ? -std::numeric_limits<double>::infinity() : x.fitness;
}

}  // namespace erl2d::evo
