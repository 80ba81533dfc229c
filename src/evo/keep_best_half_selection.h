#pragma once
// A deliberately simple selection, registered as "keep-best-half": the example plug-in of
// docs/evolution.md ("Adding an operator"). Ranks by fitness, highest first (NaN last), ties by
// lower age, then lower id; keeps the first ceil(n/2), returned in index order. The rng is not used.
#include <memory>

#include "evo/selection.h"

namespace erl2d::evo {

std::unique_ptr<Selection> make_keep_best_half_selection();

}  // namespace erl2d::evo
