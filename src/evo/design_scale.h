#pragma once
// A body with every segment's size scaled by given factors: the bodies design learning samples
// and learns (experiment.design_learning, exp/design_learning.h; after Ha 2018).
//
// Factor 2b scales segment b's length, factor 2b + 1 its thickness (b in tree order, the root
// included, as reshape counts bodies). Each is applied to `base` as reshape_body applies one
// step (evo/reshape.h): the first part's length or radius (a box's half thickness) times the
// factor, clamped to [mutation]'s absolute bounds (length_min/max, radius_min/max), children
// moved with a stretched part's end; lengths first, segment by segment, then thicknesses. A
// factor reshape cannot apply leaves that size as it was and is marked unapplied: a sphere's
// length, a value the clamp leaves unchanged, or an edit that would make parts overlap at rest
// where they did not. The result is re-rested on the ground and validated, as a mutant is.
#include <span>
#include <vector>

#include "evo/mutation_params.h"
#include "morph/morphology.h"

namespace erl2d::evo {

struct ScaledBody {
  morph::Morphology body;     // the scaled body, re-rested and valid
  std::vector<bool> applied;  // per factor: whether it changed the body
};

// `factors` has 2 x count_segments(base.root) values, each > 0. Throws std::invalid_argument otherwise.
ScaledBody scale_segments(const morph::Morphology& base, std::span<const double> factors, const MutationParams& p,
                          const morph::MorphLimits& limits);

}  // namespace erl2d::evo
