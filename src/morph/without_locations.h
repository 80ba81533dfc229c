#pragma once
// Trees compared by content: read(write(m)) equals m except where the text was (line numbers,
// source file), so comparisons go through this copy.
#include "morph/morphology.h"

namespace erl2d::morph {

// A copy of m with every `line` field 0 and source empty.
Morphology without_locations(Morphology m);

}  // namespace erl2d::morph
