#pragma once
// Distance in units in the last place between two floats or doubles (ordered bit patterns).
#include <bit>
#include <cstdint>

namespace erl2d::test {

inline std::int64_t ulp_distance(double a, double b) {
  auto key = [](double v) {
    const std::int64_t i = std::bit_cast<std::int64_t>(v);
    return i < 0 ? INT64_MIN - i : i;
  };
  const std::int64_t d = key(a) - key(b);
  return d < 0 ? -d : d;
}

inline std::int64_t ulp_distance(float a, float b) {
  auto key = [](float v) {
    const std::int32_t i = std::bit_cast<std::int32_t>(v);
    return std::int64_t{i < 0 ? INT32_MIN - i : i};
  };
  const std::int64_t d = key(a) - key(b);
  return d < 0 ? -d : d;
}

}  // namespace erl2d::test
