#pragma once
// The "add" edit of the add-remove-segment mutation (docs/evolution.md, "Mutation"): one new
// segment at the distal end of an existing one. Returns the edited tree, or nothing when the
// edit is invalid or impossible; the child is not yet re-rested on the ground nor validated
// (add_remove_segment.cpp does both).
#include <optional>
#include <string>

#include "core/rng.h"
#include "evo/mutation.h"
#include "morph/morphology.h"

namespace erl2d::evo {

inline constexpr int kMaxAddDraws = 8;              // candidates tried by add_segment before it gives up
inline constexpr double kDefaultRangeDegrees = 35;  // new hinge range +-35 degrees when the copied body has no hinge
inline constexpr int kDefaultAxisSign = -1;         // new hinge axis 0 -1 0 when the copied body has no hinge (as the antwalker's)
inline constexpr double kDefaultGear = 150;         // new motor gear when the copied body has no motor, N m per unit control

// Adds a copy of body `body_name`'s first capsule as a new child body of it, hinged and motorized
// at the capsule's distal end (the end farther from the body's hinge: `to` unless `from` is
// strictly farther). Nothing when there is no such body, it is the root, it has no capsule, the
// new capsule would overlap a geom of any other body (at rest; bodies coinciding with it, as the
// Walker2d's two legs do, and their subtrees aside), or the tree already has limits.max_segments
// bodies.
std::optional<MutationResult> add_segment_to(const morph::Morphology& parent, const std::string& body_name,
                                             const morph::MorphLimits& limits);

// add_segment_to on a candidate drawn uniformly (rng.below) among the non-root bodies with a
// capsule, in tree order; an invalid one is set aside and another drawn from the rest, at most
// kMaxAddDraws draws. Nothing (and no draw) when the tree is at the segment cap or has no
// candidate; nothing when every draw was invalid.
std::optional<MutationResult> add_segment(const morph::Morphology& parent, Stream& rng,
                                          const morph::MorphLimits& limits);

}  // namespace erl2d::evo
