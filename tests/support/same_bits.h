#pragma once
// Exact equality of floating-point results: the same bit patterns (so NaN equals the same NaN and
// -0 differs from +0), which is what erl2d's determinism promises.
#include <bit>
#include <cstdint>
#include <vector>

namespace erl2d::test {

inline bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }
inline bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// The first n values of a and b.
inline bool same_bits(const float* a, const float* b, int n) {
  for (int i = 0; i < n; ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

inline bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && same_bits(a.data(), b.data(), static_cast<int>(a.size()));
}

}  // namespace erl2d::test
