#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "core/rng.h"

using erl2d::Purpose;
using erl2d::Stream;

TEST_CASE("Philox4x32-10 matches the Random123 known-answer vectors", "[core][rng]") {
  // From Random123's kat_vectors: philox4x32 10 rounds.
  auto r = erl2d::philox4x32({0, 0, 0, 0}, {0, 0});
  CHECK(r == std::array<std::uint32_t, 4>{0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u});
  r = erl2d::philox4x32({0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}, {0xffffffffu, 0xffffffffu});
  CHECK(r == std::array<std::uint32_t, 4>{0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu});
  r = erl2d::philox4x32({0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u}, {0xa4093822u, 0x299f31d0u});
  CHECK(r == std::array<std::uint32_t, 4>{0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u});
}

TEST_CASE("streams are reproducible and independent of use order", "[core][rng]") {
  Stream a(42, Purpose::kTest, {1, 2});
  Stream b(42, Purpose::kTest, {1, 2});
  Stream other(42, Purpose::kTest, {1, 3});
  std::vector<std::uint64_t> xa, xb;
  for (int i = 0; i < 100; ++i) {
    xa.push_back(a.next_u64());
    other.next_u64();  // interleaved use of another stream changes nothing
    xb.push_back(b.next_u64());
  }
  CHECK(xa == xb);
  // Restoring a saved state continues the same sequence.
  Stream saved(a.state());
  CHECK(saved.next_u64() == a.next_u64());
  CHECK(saved.state() == a.state());
}

TEST_CASE("different keys give different streams", "[core][rng]") {
  std::set<std::uint64_t> firsts;
  for (std::uint64_t seed = 0; seed < 8; ++seed)
    for (auto p : {Purpose::kTest, Purpose::kSimActions, Purpose::kPolicyInit})
      for (std::uint64_t i = 0; i < 8; ++i) firsts.insert(Stream(seed, p, {i}).next_u64());
  CHECK(firsts.size() == 8u * 3u * 8u);
  Stream parent(1, Purpose::kTest);
  Stream c0 = parent.split(0), c1 = parent.split(1);
  CHECK(c0.next_u64() != c1.next_u64());
  parent.next_u64();
  CHECK(parent.split(0).next_u64() == Stream(1, Purpose::kTest).split(0).next_u64());
}

TEST_CASE("uniform and normal samples have the right moments", "[core][rng]") {
  Stream s(7, Purpose::kTest);
  const int n = 200000;
  double sum = 0, sum2 = 0, nsum = 0, nsum2 = 0, nsum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = s.uniform_double();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
    sum2 += u * u;
    const double z = s.normal();
    nsum += z;
    nsum2 += z * z;
    nsum4 += z * z * z * z;
    const float f = s.uniform_float();
    REQUIRE(f >= 0.0f);
    REQUIRE(f < 1.0f);
  }
  CHECK(sum / n == Approx(0.5).margin(0.005));
  CHECK(sum2 / n - (sum / n) * (sum / n) == Approx(1.0 / 12).margin(0.002));
  CHECK(nsum / n == Approx(0.0).margin(0.01));
  CHECK(nsum2 / n == Approx(1.0).margin(0.015));
  CHECK(nsum4 / n == Approx(3.0).margin(0.08));  // kurtosis of a normal
}

TEST_CASE("below() is unbiased over a small range", "[core][rng]") {
  Stream s(3, Purpose::kTest);
  std::array<int, 7> counts{};
  for (int i = 0; i < 70000; ++i) ++counts[s.below(7)];
  for (int c : counts) CHECK(std::abs(c - 10000) < 400);
}
