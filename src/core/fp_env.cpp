#include "core/fp_env.h"

#include <fmt/format.h>
#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

#include "core/error.h"

namespace erl2d {

#if defined(__x86_64__)
std::uint32_t mxcsr_control() { return _mm_getcsr() & ~0x3Fu; }
constexpr const char* kRegister = "MXCSR";
#elif defined(__aarch64__)
// FPCR holds only control bits (the sticky flags are FPSR's): rounding mode, flush-to-zero, default
// NaN, alternative half precision, exception traps. Linux starts every thread with all of them 0.
std::uint32_t mxcsr_control() {
  std::uint64_t fpcr = 0;
  __asm__ volatile("mrs %0, fpcr" : "=r"(fpcr));
  return static_cast<std::uint32_t>(fpcr);
}
constexpr const char* kRegister = "FPCR";
#else
#error "erl2d's floating-point environment check knows x86-64 (MXCSR) and aarch64 (FPCR)"
#endif

void require_default_fp_env(const std::string& where) {
  const std::uint32_t csr = mxcsr_control();
  if (csr != kDefaultMxcsr) {
    throw RuntimeError(fmt::format(
        "{}: the floating-point control register {} is {:#06x}, expected {:#06x} (round to "
        "nearest, no flush-to-zero, no denormals-are-zero). Some library or the environment "
        "changed it; results would not be reproducible, so erl2d stops.",
        where, kRegister, csr, kDefaultMxcsr));
  }
}

}  // namespace erl2d
