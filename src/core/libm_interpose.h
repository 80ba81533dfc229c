#pragma once
// Routing of Box2D's own libm calls through the deterministic math.
//
// Debian's libbox2d.so imports sinf, cosf, sincosf, atan2f and expf from libm. The dynamic linker
// binds those imports to a definition in the executable when one exists, so libm_interpose.cpp
// defines them extern "C" on top of SLEEF. It is linked into every executable that links Box2D
// (through erl2d_sim). The counters let a test prove the calls really arrive here.
#include <cstdint>

namespace erl2d::det {

// Calls received by the interposed functions on this thread since it started (all five summed).
std::uint64_t routed_libm_calls();

// Forces the linker to keep the interposing object; sim calls it once when building a world.
void ensure_libm_interposed();

}  // namespace erl2d::det
