#include "evo/weighted_pick.h"

namespace erl2d::evo {

std::size_t pick_weighted(Stream& rng, std::span<const double> weights) {
  double total = 0;
  for (double w : weights) total += w;
  const double x = rng.uniform_double() * total;
  double sum = 0;
  std::size_t last = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (!(weights[i] > 0)) continue;
    sum += weights[i];
    last = i;
    if (x < sum) return i;
  }
  return last;
}

}  // namespace erl2d::evo
