#pragma once
// The canonical planar-MJCF text of a morphology: byte-stable, so that files, diffs and hashes
// of equal trees are equal. Form: the description comment, <mujoco>, <compiler>, <worldbody>
// with every physics value explicit (no <default>), <actuator>; 2-space indent; attributes in
// a fixed order; numbers in fmt's shortest round-trip form. MuJoCo loads the result as it is
// (2.2 too: <compiler autolimits="true"/> lets it take a motor's ctrlrange without ctrllimited;
// tests/mujoco checks every kind of body erl2d writes).
#include <cstdint>
#include <string>

#include "morph/morphology.h"

namespace erl2d::morph {

// The canonical text; m should have passed validate(). Reading it back gives m again (up to
// line numbers and source).
std::string write_morphology(const Morphology& m);

// Writes the canonical text to path + ".tmp", then renames it onto path, so that a reader never
// sees half a file. Failures throw erl2d::RuntimeError naming the path.
void save_morphology(const Morphology& m, const std::string& path);

// erl2d::Hasher over the canonical text without the description and without the compiler's
// autolimits="true" (a MuJoCo-version statement, not part of the body): equal bodies hash equally
// whatever their comments say, and every hash recorded before the writer emitted autolimits
// still holds (golden/ pins them).
std::uint64_t morphology_hash(const Morphology& m);

}  // namespace erl2d::morph
