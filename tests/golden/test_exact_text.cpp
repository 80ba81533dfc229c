#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <limits>

#include "golden/exact_text.h"

using namespace erl2d::golden;

TEST_CASE("floats are written as the shortest decimal and the hex float, and read back exactly", "[golden]") {
  for (float v : {0.1f, -0.0f, 1.0f, 3.4028235e38f, 1e-45f, -2.5e-3f, std::numeric_limits<float>::infinity()}) {
    INFO(decimal_text(v) << " " << hex_text(v));
    CHECK(std::bit_cast<std::uint32_t>(*parse_f32(decimal_text(v))) == std::bit_cast<std::uint32_t>(v));
    CHECK(std::bit_cast<std::uint32_t>(*parse_f32(hex_text(v))) == std::bit_cast<std::uint32_t>(v));
  }
  for (double v : {0.1, -0.0, 1.0 / 3.0, 1.7976931348623157e308, 5e-324, -1e-300}) {
    INFO(decimal_text(v) << " " << hex_text(v));
    CHECK(std::bit_cast<std::uint64_t>(*parse_f64(decimal_text(v))) == std::bit_cast<std::uint64_t>(v));
    CHECK(std::bit_cast<std::uint64_t>(*parse_f64(hex_text(v))) == std::bit_cast<std::uint64_t>(v));
  }
  CHECK(decimal_text(0.1f) == "0.1");
  CHECK(hex_text(1.5) == "0x1.8p+0");
  CHECK(exact_text(-1.5f) == "-0x1.8p+0 (-1.5)");
}

TEST_CASE("number parsing refuses anything but one whole number", "[golden]") {
  for (const char* bad : {"", "1.5x", "x1.5", "--1", "0x", "1,5", " 1", "1 "}) {
    INFO("'" << bad << "'");
    CHECK_FALSE(parse_f64(bad).has_value());
    CHECK_FALSE(parse_f32(bad).has_value());
  }
  CHECK(*parse_f64("-0x1.8p+1") == -3.0);
  CHECK(*parse_f32("1e-3") == 1e-3f);
}
