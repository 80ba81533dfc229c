#pragma once
// The floating-point environment every deterministic computation assumes: SSE rounding to
// nearest, no flush-to-zero, no denormals-are-zero, all exceptions masked (MXCSR = 0x1F80).
// A library or a debugger can change it; erl2d checks it on each thread before computing.
#include <cstdint>
#include <string>

namespace erl2d {

// On aarch64 the register is FPCR, whose default (round to nearest, no flush-to-zero, no default
// NaN, no traps) is 0; the names stay those of x86-64.
#if defined(__aarch64__)
inline constexpr std::uint32_t kDefaultMxcsr = 0;
#else
inline constexpr std::uint32_t kDefaultMxcsr = 0x1F80;
#endif

// MXCSR without the sticky exception flags (bits 0-5), which computations set and do not matter
// (aarch64: FPCR, which holds no flags).
std::uint32_t mxcsr_control();

// Throws RuntimeError naming the unexpected bits when MXCSR's control bits are not the default.
void require_default_fp_env(const std::string& where);

}  // namespace erl2d
