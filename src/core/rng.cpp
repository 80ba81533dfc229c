#include "core/rng.h"

#include <cmath>

#include "core/det_math.h"

namespace erl2d {
namespace {

// SplitMix64 finaliser: a bijective 64-bit mix used to derive keys from (seed, purpose, index).
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::array<std::uint32_t, 2> to_key(std::uint64_t k) {
  return {static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k >> 32)};
}
std::uint64_t from_key(std::array<std::uint32_t, 2> k) {
  return std::uint64_t{k[0]} | (std::uint64_t{k[1]} << 32);
}

}  // namespace

std::array<std::uint32_t, 4> philox4x32(std::array<std::uint32_t, 4> c,
                                        std::array<std::uint32_t, 2> k) {
  constexpr std::uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
  constexpr std::uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;
  for (int round = 0; round < 10; ++round) {
    const std::uint64_t p0 = std::uint64_t{kM0} * c[0];
    const std::uint64_t p1 = std::uint64_t{kM1} * c[2];
    c = {static_cast<std::uint32_t>(p1 >> 32) ^ c[1] ^ k[0], static_cast<std::uint32_t>(p1),
         static_cast<std::uint32_t>(p0 >> 32) ^ c[3] ^ k[1], static_cast<std::uint32_t>(p0)};
    k[0] += kW0;
    k[1] += kW1;
  }
  return c;
}

Stream::Stream(std::uint64_t seed, Purpose purpose, std::initializer_list<std::uint64_t> indices) {
  std::uint64_t k = mix64(seed);
  k = mix64(k ^ (0x5055525000000000ull | static_cast<std::uint64_t>(purpose)));
  for (std::uint64_t i : indices) k = mix64(k ^ mix64(i + 0x1D1CE5ull));
  state_.key = to_key(k);
}

Stream Stream::split(std::uint64_t index) const {
  StreamState s;
  s.key = to_key(mix64(from_key(state_.key) ^ mix64(index + 0x5B117ull)));
  return Stream(s);
}

void Stream::refill() {
  const std::uint64_t n = state_.counter++;
  state_.block = philox4x32({static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n >> 32), 0u, 0u},
                            state_.key);
  state_.used = 0;
}

std::uint32_t Stream::next_u32() {
  if (state_.used >= 4) refill();
  return state_.block[state_.used++];
}

std::uint64_t Stream::next_u64() {
  const std::uint64_t lo = next_u32();
  return lo | (std::uint64_t{next_u32()} << 32);
}

float Stream::uniform_float() { return static_cast<float>(next_u32() >> 8) * 0x1.0p-24f; }

double Stream::uniform_double() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double Stream::uniform(double lo, double hi) { return lo + (hi - lo) * uniform_double(); }

std::uint64_t Stream::below(std::uint64_t n) {
  // Reject the top partial copy of [0, n) so every value is equally likely.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x;
  do x = next_u64();
  while (x >= limit);
  return x % n;
}

double Stream::normal() {
  const double u1 = 1.0 - uniform_double();  // (0, 1]: log is finite
  const double u2 = uniform_double();
  return std::sqrt(-2.0 * det::log(u1)) * det::cos(2.0 * det::kPi * u2);
}

}  // namespace erl2d
