#pragma once
// Which geoms of a body overlap at rest (joint angles 0), pair by pair, with the capsules of
// segment_geometry.h: reshape accepts a child only if it overlaps nowhere its parent did not.
#include <cstddef>
#include <utility>
#include <vector>

#include "morph/morphology.h"

namespace erl2d::evo {

// Every pair (i, j), i < j, of geoms of two different bodies that overlap at rest, by their
// index in tree order (bodies in pre-order, each body's geoms in file order), ascending.
std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const morph::Morphology& m);

// Whether `child` (the same bodies and geoms as the tree `before` was taken of, in the same
// order) has an overlapping pair that is not in `before`.
bool overlaps_anew(const std::vector<std::pair<std::size_t, std::size_t>>& before, const morph::Morphology& child);

}  // namespace erl2d::evo
