#pragma once
// The shape mutation after Ha (2018), registered as "reshape" (docs/evolution.md, "reshape"):
// one segment gets longer or shorter, thicker or thinner, its hinge range wider or narrower, its
// motor stronger or weaker, or its capsule becomes a box of the same extent, within the bounds of
// config section [mutation] (evo/mutation_params.h).
#include <memory>
#include <optional>
#include <string>

#include "core/rng.h"
#include "evo/mutation.h"
#include "evo/mutation_params.h"
#include "morph/morphology.h"

namespace erl2d::evo {

// What one reshape step changes, in the order of the reshape_*_weight keys.
enum class ReshapeKind { kLength, kThickness, kRange, kGear, kBox };

// Applies one reshape of `kind` with factor f to the first geom (or the hinge, or its motor) of
// the body `body_index` in tree order (0 = the root). Nothing when it cannot be made: no such
// body; a sphere's length; no hinge, an unlimited hinge or no motor on it; the first geom is not
// a capsule (box); the clamped value equals the old one; or the edited body overlaps at rest
// somewhere its parent did not. Not yet re-rested nor validated.
std::optional<MutationResult> reshape_body(const morph::Morphology& parent, std::size_t body_index, ReshapeKind kind,
                                           double f, const MutationParams& p);

// Up to p.draws picks, each three draws: the kind (one weighted uniform_double), the body
// (rng.below(bodies), tree order, the root included) and the factor (one uniform_double u,
// f = scale_min * (scale_max / scale_min)^u); the first that can be made is the edit. Nothing
// when none could. Not yet re-rested nor validated.
std::optional<MutationResult> reshape_segment(const morph::Morphology& parent, Stream& rng, const MutationParams& p);

// The operator (name() "reshape"): reshape_segment, then re-rested and validated as
// add-remove-segment's children are; "no valid mutation" (the parent) when no pick could be made.
std::unique_ptr<Mutation> make_reshape(const MutationParams& p);

}  // namespace erl2d::evo
