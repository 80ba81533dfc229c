#include "nn/batched_tanh.h"

#include <emmintrin.h>
#include <sleef.h>

#include "core/det_math.h"

namespace erl2d::nn {

// Why not a loop over det::tanh: SLEEF's portable C build (det::tanh) costs ~46 ns per float,
// its SSE2 build ~12 ns per float, and an actor plus critic evaluate 256 tanh per sample; tanh
// is most of an MLP's time. Both builds are SLEEF's "cinz" (consistent, no FMA) variant of one
// algorithm; the SSE2 one uses only IEEE-exact SSE2 instructions (add/sub/mul/div, logic and
// conversions under MXCSR's default rounding; no rcpps/rsqrtps, no CPU dispatch), so it gives
// the same bits on every x86-64 CPU. An exhaustive run over all 2^32 inputs found it equal to
// Sleef_cinz_tanhf1_u10purec (det::tanh) in every bit; tests/nn/test_batched_tanh.cpp keeps a
// strided sample of that check.
void tanh_inplace(float* x, std::size_t n) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) _mm_storeu_ps(x + i, Sleef_cinz_tanhf4_u10sse2(_mm_loadu_ps(x + i)));
  for (; i < n; ++i) x[i] = det::tanh(x[i]);
}

void tanh_inplace(double* x, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) x[i] = det::tanh(x[i]);
}

}  // namespace erl2d::nn
