#include <catch2/catch.hpp>
#include <xmmintrin.h>

#include "core/error.h"
#include "core/fp_env.h"

TEST_CASE("MXCSR is at its default and a flush-to-zero change is caught", "[core][fp_env]") {
  CHECK(erl2d::mxcsr_control() == erl2d::kDefaultMxcsr);
  CHECK_NOTHROW(erl2d::require_default_fp_env("test"));
  const unsigned saved = _mm_getcsr();
  _mm_setcsr(saved | 0x8040u);  // FTZ and DAZ
  CHECK_THROWS_AS(erl2d::require_default_fp_env("test"), erl2d::RuntimeError);
  _mm_setcsr(saved);
  CHECK_NOTHROW(erl2d::require_default_fp_env("test"));
}
