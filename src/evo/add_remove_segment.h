#pragma once
// The thesis' mutation, registered as "add-remove-segment" (docs/evolution.md, "Mutation").
//
// mutate(parent, rng, limits):
//  1. One draw rng.uniform_double(): below 0.5 adds a segment (add_segment.h), otherwise removes
//     one (remove_segment.h).
//  2. Add: a non-root body B with a capsule is drawn uniformly; a copy of B's first capsule
//     becomes a new child body of B, attached at B's capsule's distal end (its `to` point, or
//     `from` when that is strictly farther from B's hinge) with a motorized
//     hinge at the new body's origin (B's hinge range and axis sign, or -35..35 degrees and -1;
//     B's motor's gear and ctrl_max, or 150 and 1); the motor is appended to the actuators; the
//     names are B + "_ext" + k, k the smallest making body, "<body>_joint", "<body>_geom" and
//     motor "<body>" all new. A draw is invalid if the new capsule overlaps any geom of any
//     other body at rest (spheres as zero-length capsules, boxes as capsules along their longer
//     half axis; bodies that coincide with B and their subtrees aside) or the tree is at
//     limits.max_segments; another candidate is then drawn from those not yet tried, at most 8
//     draws.
//  3. Remove: a non-root body drawn uniformly among those whose removal leaves at least one
//     motor, taken with its whole subtree and the motors of the removed hinges.
//  4. If the chosen edit is impossible the other one is tried (with further draws from rng); if
//     both are, the child is the parent unchanged and the description is "no valid mutation".
//  5. The child is re-rested: the root body's z moves so that the lowest point of the whole body
//     at rest is kRestClearance above the ground (a longer leg must not start inside it).
//  6. The child passes morph::validate; if it did not, that is a bug, thrown as
//     erl2d::RuntimeError.
// The parent must pass morph::validate under limits. Deterministic: same parent, same stream
// state -> same child bytes.
#include <memory>

#include "evo/mutation.h"

namespace erl2d::evo {

inline constexpr double kRestClearance = 0.01;  // lowest point of a mutated body above the ground at rest, m

// The operator (its name() is "add-remove-segment"); registry.cpp registers it.
std::unique_ptr<Mutation> make_add_remove_segment();

}  // namespace erl2d::evo
