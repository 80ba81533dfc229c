#pragma once
// Standard normals in bulk, for draws of thousands at a time (OpenAI-ES's weight noise,
// rl/es_learner.h). Box-Muller keeping both values of each pair of uniforms:
//   for j = 0, 1, ...:  u1 = 1 - rng.uniform_double(), then u2 = rng.uniform_double();
//                       r = sqrt(-2 det::log(u1)), and det::sincos(2 pi u2) gives s, c;
//                       out[2j] = float(r c), out[2j + 1] = float(r s)   (an odd count drops the last s)
// On x86-64 two pairs go at a time through SLEEF's deterministic SSE2 functions
// (Sleef_cinz_logd2_u10sse2, Sleef_cinz_sincosd2_u10sse2), which return the bits of the scalar
// ones det:: wraps (SLEEF's cinz contract, checked by tests/core/test_normal_fill.cpp); elsewhere
// the scalar loop. Both give the same floats, so the ISA never changes a bit.
#include <span>

#include "core/rng.h"

namespace erl2d {

void fill_normals(Stream& rng, std::span<float> out);

// The scalar loop alone (what other architectures run), for the test that the two agree.
void fill_normals_scalar(Stream& rng, std::span<float> out);

}  // namespace erl2d
