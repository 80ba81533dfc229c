// The plug-in operators of src/evo/plugins/: registered by one line each, made by name.
#include <catch2/catch.hpp>

#include <vector>

#include "evo/registry.h"
#include "evo_test_support.h"
#include "morph/mjcf_writer.h"
#include "morph/validate.h"

using namespace erl2d;
using Catch::Matchers::Contains;

// The course's operator: only what holds for the student's placeholder and for a solution alike
// (a student's kit runs this file with either); the solution's own tests are instructor side,
// tests/course/test_tournament_selection.cpp.
TEST_CASE("tournament is registered and returns ceil(n / 2) ascending indices", "[evo][plugins][course]") {
  const auto t = evo::make_selection("tournament");
  CHECK(t->name() == "tournament");
  for (int n = 1; n <= 7; ++n) {
    std::vector<evo::Individual> pop;
    for (int i = 0; i < n; ++i) pop.push_back(evo_test::individual(static_cast<std::uint64_t>(i), 0, 5.0 - i));
    Stream rng(1, Purpose::kTest);
    const std::vector<std::size_t> kept = t->survivors(pop, rng);
    REQUIRE(kept.size() == static_cast<std::size_t>((n + 1) / 2));
    for (std::size_t k = 0; k < kept.size(); ++k) {
      CHECK(kept[k] < static_cast<std::size_t>(n));
      if (k > 0) CHECK(kept[k - 1] < kept[k]);
    }
  }
}

TEST_CASE("motor-strength scales one motor's gear by 1.25 or 0.8 and changes nothing else", "[evo][plugins]") {
  const auto m = evo::make_mutation("motor-strength");
  CHECK(m->name() == "motor-strength");
  const morph::Morphology& parent = evo_test::antwalker();
  int stronger = 0, weaker = 0;
  for (std::uint64_t k = 0; k < 40; ++k) {
    Stream rng = Stream(7, Purpose::kMutation, {0}).split(k), again = Stream(7, Purpose::kMutation, {0}).split(k);
    const evo::MutationResult r = m->mutate(parent, rng, {});
    CHECK(morph::write_morphology(r.child) == morph::write_morphology(m->mutate(parent, again, {}).child));
    CHECK_NOTHROW(morph::validate(r.child, {}));
    CHECK(r.child.root == parent.root);  // shapes and hinges untouched
    REQUIRE(r.child.motors.size() == parent.motors.size());
    int changed = 0;
    for (std::size_t i = 0; i < parent.motors.size(); ++i) {
      if (r.child.motors[i].gear == parent.motors[i].gear) continue;
      ++changed;
      const double ratio = r.child.motors[i].gear / parent.motors[i].gear;
      if (ratio == 1.25) ++stronger;
      else if (ratio == 0.8) ++weaker;
      else FAIL("gear ratio " << ratio);
    }
    CHECK(changed == 1);
    CHECK_THAT(r.description, Contains("gear"));
  }
  CHECK(stronger > 5);
  CHECK(weaker > 5);
}

TEST_CASE("motor-strength keeps gears within [10, 1000] N m", "[evo][plugins]") {
  morph::Morphology weak = evo_test::two_link();
  weak.motors[0].gear = 11;  // x0.8 would leave the range: x1.25 instead
  const auto m = evo::make_mutation("motor-strength");
  for (std::uint64_t k = 0; k < 10; ++k) {
    Stream rng(3, Purpose::kMutation, {k});
    const double g = m->mutate(weak, rng, {}).child.motors[0].gear;
    CHECK((g == 11 * 1.25));
  }
}

TEST_CASE("motor-strength takes its factors from its own config section", "[evo][plugins]") {
  evo::MutationParams params;
  params.plugin = {{"stronger", 2.0}, {"weaker", 0.5}};
  const auto m = evo::make_mutation("motor-strength", params);
  const morph::Morphology& parent = evo_test::antwalker();
  bool seen_stronger = false, seen_weaker = false;
  for (std::uint64_t k = 0; k < 40; ++k) {
    Stream rng = Stream(7, Purpose::kMutation, {0}).split(k);
    const evo::MutationResult r = m->mutate(parent, rng, {});
    for (std::size_t i = 0; i < parent.motors.size(); ++i) {
      const double ratio = r.child.motors[i].gear / parent.motors[i].gear;
      if (ratio == 2.0) seen_stronger = true;
      if (ratio == 0.5) seen_weaker = true;
      CHECK((ratio == 1.0 || ratio == 2.0 || ratio == 0.5));
    }
  }
  CHECK(seen_stronger);
  CHECK(seen_weaker);
  CHECK(evo::mutation_section_keys("motor-strength").size() == 2);
  CHECK(evo::mutation_section_keys("reshape").empty());
}
