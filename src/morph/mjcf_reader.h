#pragma once
// Reads the planar subset of MuJoCo's MJCF into a morphology tree (docs/morphology-format.md).
//
// Every problem is an erl2d::InputError "FILE:LINE: what is wrong (and what to do)": malformed
// XML, unknown or physics-changing elements and attributes erl2d cannot follow, anything out of
// the x-z plane, bad numbers, and whatever validate() refuses. Cosmetic parts are skipped;
// MuJoCo solver details that Box2D does not model are skipped with one warning per attribute.
#include <string>
#include <string_view>
#include <vector>

#include "morph/morphology.h"

namespace erl2d::morph {

// Reads and validates the file at path. The file's size is checked against
// limits.max_file_bytes before it is read. warnings (if given) receives one
// "FILE:LINE: ..." line per ignored attribute name and per ignored floor geom.
Morphology read_morphology(const std::string& path, const MorphLimits& limits = {},
                           std::vector<std::string>* warnings = nullptr);

// The same for text already in memory; source names it in messages and becomes m.source.
Morphology parse_morphology(std::string_view xml, const std::string& source,
                            const MorphLimits& limits = {},
                            std::vector<std::string>* warnings = nullptr);

}  // namespace erl2d::morph
