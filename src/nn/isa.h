#pragma once
// The vector width of nn's float kernels, chosen once per process (docs/simd.md).
//
// Every float kernel of nn (the affine forward, the backward products, tanh, Adam, the Gaussian
// log-density) has an SSE2, an AVX2 and an AVX-512F body. They vectorise across outputs or
// samples, never across a sum, and apply to every coefficient the same IEEE single-precision
// operations in the same order (no FMA anywhere), so the three give identical bits and the
// choice is a matter of speed only. It never enters a hash, a snapshot or a golden.
//
// The choice: the widest path the CPU and the operating system support (CPUID feature bits and
// the XSAVE state enabled in XCR0), unless the environment variable ERL2D_ISA names one
// (sse2, avx2 or avx512). A name that is unknown or that this machine cannot run is an
// InputError (exit 2), raised by the first call of active_isa() (the CLI calls it at start).
#include <optional>
#include <string_view>

namespace erl2d::nn {

// kNeon is aarch64's one path: the SSE2 body's arithmetic in NEON registers (simd/vec.h).
enum class Isa { kSse2 = 0, kAvx2 = 1, kAvx512 = 2, kNeon = 3 };
#if defined(__aarch64__)
inline constexpr Isa kAllIsas[] = {Isa::kNeon};  // the paths this build has a body for
#else
inline constexpr Isa kAllIsas[] = {Isa::kSse2, Isa::kAvx2, Isa::kAvx512};
#endif

const char* isa_name(Isa isa);                        // "sse2", "avx2", "avx512", "neon"
std::optional<Isa> parse_isa(std::string_view name);  // inverse of isa_name; nullopt if unknown

// Whether this CPU and OS can run the path: AVX2 needs CPUID AVX+AVX2, OSXSAVE and XMM/YMM state
// enabled; AVX-512F also the opmask and upper-ZMM state. SSE2 is always true on x86-64, NEON on
// aarch64; no path of the other architecture is ever supported.
bool isa_supported(Isa isa);
Isa widest_supported_isa();

// The path in use. The first call decides it (ERL2D_ISA or widest_supported_isa()) and throws
// InputError for a bad ERL2D_ISA; later calls return the same value.
Isa active_isa();

// Switches the path in use (tests and `erl2d bench` compare the paths in one process). Throws
// InputError when the machine cannot run it. Not for use while another thread runs nn kernels.
void set_active_isa(Isa isa);

}  // namespace erl2d::nn
