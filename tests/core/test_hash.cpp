#include <catch2/catch.hpp>

#include "core/hash.h"

TEST_CASE("the hash sees every bit and matches FNV-1a", "[core][hash]") {
  erl2d::Hasher empty;
  CHECK(erl2d::hex64(empty.value()) == "cbf29ce484222325");
  erl2d::Hasher a;
  a.bytes("a", 1);
  CHECK(erl2d::hex64(a.value()) == "af63dc4c8601ec8c");  // FNV-1a 64 of "a"
  erl2d::Hasher z, nz;
  z.f32(0.0f);
  nz.f32(-0.0f);
  CHECK(z.value() != nz.value());
}
