// extern "C" definitions that take Box2D's libm imports; see libm_interpose.h.
// <math.h> is deliberately not included: its declarations of these names would clash.
#include "core/libm_interpose.h"

#include <sleef.h>

namespace {
thread_local std::uint64_t g_routed_calls = 0;  // per thread: no shared cache line between workers
}

extern "C" {

float sinf(float x) noexcept {
  ++g_routed_calls;
  return Sleef_cinz_sinf1_u10purec(x);
}
float cosf(float x) noexcept {
  ++g_routed_calls;
  return Sleef_cinz_cosf1_u10purec(x);
}
void sincosf(float x, float* s, float* c) noexcept {
  ++g_routed_calls;
  const Sleef_float_2 r = Sleef_cinz_sincosf1_u10purec(x);
  *s = r.x;
  *c = r.y;
}
float atan2f(float y, float x) noexcept {
  ++g_routed_calls;
  return Sleef_cinz_atan2f1_u10purec(y, x);
}
float expf(float x) noexcept {
  ++g_routed_calls;
  return Sleef_cinz_expf1_u10purec(x);
}

}  // extern "C"

namespace erl2d::det {

std::uint64_t routed_libm_calls() { return g_routed_calls; }

void ensure_libm_interposed() {}

}  // namespace erl2d::det
