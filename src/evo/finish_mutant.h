#pragma once
// The last two steps every body operator shares (docs/evolution.md, steps 5 and 6 of
// add-remove-segment): re-rest the edited body on the ground, then validate it.
#include <optional>
#include <string_view>

#include "evo/mutation.h"
#include "morph/morphology.h"

namespace erl2d::evo {

// Nothing: the parent unchanged, "no valid mutation". Otherwise the child re-rested
// (rest_on_ground at kRestClearance) and checked by morph::validate under limits; an invalid
// child is a bug in erl2d (the parent was valid and every edit keeps the rules), thrown as
// RuntimeError naming the operator and the edit.
MutationResult finish_mutant(std::optional<MutationResult> r, const morph::Morphology& parent,
                             const morph::MorphLimits& limits, std::string_view operator_name);

}  // namespace erl2d::evo
