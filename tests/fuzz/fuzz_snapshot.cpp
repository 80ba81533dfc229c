// libFuzzer target: the snapshot reader (tests/fuzz/fuzz_inputs.h says what it checks).
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  erl2d::fuzz::snapshot({reinterpret_cast<const char*>(data), size});
  return 0;
}
