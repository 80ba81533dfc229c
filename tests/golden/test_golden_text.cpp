#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "golden/divergence.h"
#include "golden/golden_text.h"

using namespace erl2d::golden;

namespace {

GoldenFile sample_golden() {
  GoldenFile g;
  g.name = "sample";
  g.set_meta("command", "made by a test");
  Section s{"rows", {{"step", Kind::kInt, true}, {"name", Kind::kText}, {"x", Kind::kF32}, {"y", Kind::kF64},
                     {"h", Kind::kHash}}, {}, {}};
  s.add({int_cell(0), text_cell("a"), f32_cell(0.1f), f64_cell(-0.0), hash_cell(0xdf53cf08d1829babull)});
  s.add({int_cell(100), text_cell("b"), f32_cell(1e-45f), f64_cell(1.0 / 3.0), hash_cell(1)});
  g.sections.push_back(s);
  return g;
}

std::string message_of(const std::string& text) {
  try {
    parse_golden(text, "g.csv", sample_golden());
  } catch (const erl2d::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("a golden's text reads back to the same bits", "[golden]") {
  const std::string text = to_text(sample_golden());
  CHECK(text.find("# erl2d golden: sample\n# command: made by a test\n\n[rows]\nstep,name,x,x_hex,y,y_hex,h\n") == 0);
  CHECK(text.find("0,a,0.1,0x1.99999ap-4,-0,-0x0p+0,df53cf08d1829bab\n") != std::string::npos);
  const GoldenFile back = parse_golden(text, "g.csv", sample_golden());
  CHECK(back.meta_value("command") == "made by a test");
  CHECK_FALSE(first_divergence(back, sample_golden()).has_value());
  CHECK(to_text(back) == text);
  CHECK(back.sections[0].lines == std::vector<int>{6, 7});
}

TEST_CASE("malformed goldens are refused with the file and line", "[golden]") {
  const std::string good = to_text(sample_golden());
  CHECK(message_of("") == "g.csv: empty file, not an erl2d golden");
  CHECK(message_of(replaced(good, "golden: sample", "golden: other")).find("g.csv:1: a golden of 'other'") == 0);
  CHECK(message_of(replaced(good, "x,x_hex,y", "x,y")).find("g.csv:5: wrong columns in [rows]") == 0);
  CHECK(message_of(replaced(good, ",df53cf08d1829bab", "")).find("g.csv:6: 6 fields in a row of [rows], expected 7") == 0);
  CHECK(message_of(replaced(good, "0.1,0x1.99999ap-4", "0.2,0x1.99999ap-4")).find("g.csv:6: column x: the decimal 0.2") == 0);
  CHECK(message_of(replaced(good, "0.1,0x1.99999ap-4", "0.1,0.1")).find("g.csv:6: column x_hex: '0.1' is not a hex float") == 0);
  CHECK(message_of(replaced(good, "df53cf08d1829bab", "df53cf08d1829bXb")).find("g.csv:6: column h:") == 0);
  CHECK(message_of(replaced(good, "[rows]", "[other]")).find("g.csv:4: unexpected section [other]") == 0);
  CHECK(message_of("# erl2d golden: sample\n\n[rows]\n") == "g.csv:3: section [rows] has no header line");
  CHECK(message_of("# erl2d golden: sample\n# c: d\n").find("g.csv:2: no section [rows]") == 0);
}

TEST_CASE("the first divergence names the row's keys, the quantity and both values exactly", "[golden]") {
  GoldenFile a = sample_golden(), b = sample_golden();
  b.sections[0].rows[1][3] = f64_cell(0.25);
  const auto d = first_divergence(a, b);
  REQUIRE(d.has_value());
  CHECK(describe(*d) == "step 100: y: now 0x1p-2 (0.25), golden 0x1.5555555555555p-2 (0.3333333333333333) ([rows] row 2)");
  b = sample_golden();
  b.sections[0].rows.pop_back();
  const auto missing = first_divergence(a, b);
  REQUIRE(missing.has_value());
  CHECK(missing->quantity == "row");
  CHECK(missing->actual.find("missing") == 0);
  b = sample_golden();
  b.sections[0].rows[0][2] = f32_cell(std::bit_cast<float>(std::bit_cast<std::uint32_t>(0.1f) + 1));  // one ulp
  REQUIRE(first_divergence(a, b).has_value());
  CHECK(first_divergence(a, b)->quantity == "x");
}
