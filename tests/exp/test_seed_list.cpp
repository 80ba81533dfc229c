#include <catch2/catch.hpp>

#include "core/error.h"
#include "exp/seed_list.h"

using namespace erl2d;

TEST_CASE("seed lists parse hex lines with comments and blanks", "[exp][seeds]") {
  const auto s = exp::parse_seed_list("# header\n\n0x10\n00000000000000ff  # trailing comment\nDEADBEEF\n", "s.txt");
  CHECK(s == std::vector<std::uint64_t>{0x10, 0xff, 0xdeadbeef});
  const auto thesis = exp::read_seed_list(ERL2D_SOURCE_DIR "/seeds/thesis.txt");
  CHECK(thesis.size() == 20);
  CHECK(thesis[0] == 0x709cfe3a6651fe7aull);
}

TEST_CASE("bad seed lines are refused with the line", "[exp][seeds]") {
  CHECK_THROWS_WITH(exp::parse_seed_list("12\nxyz\n", "s.txt"), Catch::Contains("s.txt:2: 'xyz' is not a 64-bit hex seed"));
  CHECK_THROWS_WITH(exp::parse_seed_list("11112222333344445\n", "s.txt"), Catch::Contains("s.txt:1:"));
  CHECK_THROWS_WITH(exp::parse_seed_list("# only comments\n", "s.txt"), Catch::Contains("no seeds"));
}

TEST_CASE("trial sets accept single indices, ranges and lists", "[exp][seeds]") {
  CHECK(exp::parse_trial_set("3", 20, "s") == std::vector<int>{3});
  CHECK(exp::parse_trial_set("0-3", 20, "s") == std::vector<int>{0, 1, 2, 3});
  CHECK(exp::parse_trial_set("5,0-1,5", 20, "s") == std::vector<int>{0, 1, 5});
  CHECK_THROWS_WITH(exp::parse_trial_set("20", 20, "s"), Catch::Contains("trial 20 does not exist"));
  CHECK_THROWS_WITH(exp::parse_trial_set("3-1", 20, "s"), Catch::Contains("backwards"));
  CHECK_THROWS_WITH(exp::parse_trial_set("a", 20, "s"), Catch::Contains("not a trial index"));
}
