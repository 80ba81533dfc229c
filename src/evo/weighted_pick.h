#pragma once
// One weighted choice from a stream: the choices of the shape operators (docs/evolution.md).
#include <cstddef>
#include <span>

#include "core/rng.h"

namespace erl2d::evo {

// One draw u = rng.uniform_double(): the first index i with u * total < w[0] + ... + w[i]
// (total the sum of the weights, at least one > 0); a choice of weight 0 is never made (should
// the product round up to the total, the last choice of weight > 0).
std::size_t pick_weighted(Stream& rng, std::span<const double> weights);

}  // namespace erl2d::evo
