#include "core/fp_env.h"

#include <fmt/format.h>
#include <xmmintrin.h>

#include "core/error.h"

namespace erl2d {

std::uint32_t mxcsr_control() { return _mm_getcsr() & ~0x3Fu; }

void require_default_fp_env(const std::string& where) {
  const std::uint32_t csr = mxcsr_control();
  if (csr != kDefaultMxcsr) {
    throw RuntimeError(fmt::format(
        "{}: the floating-point control register MXCSR is {:#06x}, expected {:#06x} (round to "
        "nearest, no flush-to-zero, no denormals-are-zero). Some library or the environment "
        "changed it; results would not be reproducible, so erl2d stops.",
        where, csr, kDefaultMxcsr));
  }
}

}  // namespace erl2d
