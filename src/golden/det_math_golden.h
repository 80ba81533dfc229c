#pragma once
// Layer golden "det_math": every det:: function (src/core/det_math.h) on a fixed grid of inputs,
// in float and in double, including range-reduction arguments, under/overflow and zeros.
#include "golden/table.h"

namespace erl2d::golden {

GoldenFile make_det_math_golden();

}  // namespace erl2d::golden
