#pragma once
// Age-fitness Pareto selection, registered as "afpo" (the thesis' selection; docs/evolution.md).
//
// j dominates i iff fitness_j >= fitness_i and age_j <= age_i and (fitness_j > fitness_i or
// age_j < age_i) (Schmidt & Lipson's AFPO). NaN fitness counts as -infinity. The survivors are
// every individual no one dominates, in index order; two individuals equal in both age and
// fitness dominate neither, so both survive. A non-empty population always keeps at least one
// (the youngest of the fittest). The rng is not used.
#include <memory>

#include "evo/selection.h"

namespace erl2d::evo {

// Whether j dominates i under the rule above (NaN fitness = -infinity).
bool afpo_dominates(const Individual& j, const Individual& i);

std::unique_ptr<Selection> make_afpo_selection();

}  // namespace erl2d::evo
