#pragma once
// Every body edit in one operator, registered as "body-edit" (docs/evolution.md, "body-edit"):
// the thesis' add and remove (add-remove-segment's two edits), reshape and grow-limb, chosen by
// the weights of config section [mutation].
#include <memory>

#include "evo/mutation.h"
#include "evo/mutation_params.h"

namespace erl2d::evo {

// The operator (name() "body-edit"):
//  1. One weighted draw (uniform_double) over add_weight, remove_weight, reshape_weight,
//     grow_weight picks the edit.
//  2. The edit runs with its own draws from the same stream (add_segment, remove_segment,
//     reshape_segment, grow_limb). If it is impossible, the next edit of weight > 0 in the order
//     add, remove, reshape, grow (cyclically after the chosen one) is tried, and so on; if none is
//     possible the child is the parent, "no valid mutation".
//  3. The child is re-rested and validated as add-remove-segment's are.
std::unique_ptr<Mutation> make_body_edit(const MutationParams& p);

}  // namespace erl2d::evo
