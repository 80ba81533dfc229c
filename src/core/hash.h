#pragma once
// A 64-bit hash over raw bits (FNV-1a on little-endian bytes) for trajectories, learner states
// and morphologies. Hashing the bit pattern, not a printed value, means any change of any bit
// changes the hash (with overwhelming probability), and -0.0 and 0.0 hash differently on purpose.
#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>

namespace erl2d {

class Hasher {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 0x100000001B3ull;
  }
  void u64(std::uint64_t v) { bytes(&v, sizeof v); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void u32(std::uint32_t v) { bytes(&v, sizeof v); }
  void floats(std::span<const float> v) { bytes(v.data(), v.size_bytes()); }
  void doubles(std::span<const double> v) { bytes(v.data(), v.size_bytes()); }
  void str(std::string_view s) {
    u64(s.size());
    bytes(s.data(), s.size());
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ull;
};

// 16 lower-case hex digits, the printed form of every erl2d hash.
std::string hex64(std::uint64_t v);

}  // namespace erl2d
