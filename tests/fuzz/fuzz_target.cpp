// libFuzzer target: one reader of outside bytes, ERL2D_FUZZ_TARGET (a function of fuzz_inputs.h,
// named in targets.txt); tests/fuzz/CMakeLists.txt builds this file once per target.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  erl2d::fuzz::ERL2D_FUZZ_TARGET({reinterpret_cast<const char*>(data), size});
  return 0;
}
