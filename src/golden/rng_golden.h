#pragma once
// Layer golden "rng": the first draws of Philox streams (src/core/rng.h) keyed by several
// (seed, purpose, indices): raw words, uniform floats and doubles, normals, below(n), and
// split children. Any change of key derivation, counter use or a distribution shows here.
#include "golden/table.h"

namespace erl2d::golden {

GoldenFile make_rng_golden();

}  // namespace erl2d::golden
