#pragma once
// Semantic checks of a morphology tree, whether read from a file or built in code (the mutation
// editor): sizes, ranges, names, motors, the segment cap. A tree that passes can be written,
// hashed and compiled into a Box2D model.
#include "morph/morphology.h"

namespace erl2d::morph {

// Throws erl2d::InputError "SOURCE:LINE: what is wrong" on the first problem, in tree order
// (SOURCE is m.source, or "morphology" for a tree built in code; LINE is the element's `line`
// field, left out when 0).
void validate(const Morphology& m, const MorphLimits& limits);

}  // namespace erl2d::morph
