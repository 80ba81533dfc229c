// libFuzzer target: the morphology reader (tests/fuzz/fuzz_inputs.h says what it checks).
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  erl2d::fuzz::morphology({reinterpret_cast<const char*>(data), size});
  return 0;
}
