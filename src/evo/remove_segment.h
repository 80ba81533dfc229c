#pragma once
// The "remove" edit of the add-remove-segment mutation (docs/evolution.md, "Mutation"): a body
// with its whole subtree. Returns the edited tree, or nothing when the edit is impossible; the
// child is not yet re-rested on the ground nor validated (add_remove_segment.cpp does both).
#include <optional>
#include <string>

#include "core/rng.h"
#include "evo/mutation.h"
#include "morph/morphology.h"

namespace erl2d::evo {

// Removes non-root body `body_name` with its subtree and the motors of the removed hinges.
// Nothing when it is the root, does not exist, or the removal would leave no motor.
std::optional<MutationResult> remove_body(const morph::Morphology& parent, const std::string& body_name);

// remove_body on a body drawn uniformly (one rng.below draw) among the non-root bodies whose
// removal leaves at least one motor, in tree order. Nothing (and no draw) when there is none.
std::optional<MutationResult> remove_segment(const morph::Morphology& parent, Stream& rng);

}  // namespace erl2d::evo
