// The project's tournament selection (src/evo/plugins/tournament_selection.cpp), which is also the
// course assignment's solution: instructor side, so a student's kit leaves this file out (it
// would fail with the placeholder). The rules file (docs/course/rules/tournament.csv) checks
// every rule through `erl2d grade --rules`; these cases pin the handout's worked numbers.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "evo/evo_test_support.h"
#include "evo/registry.h"

using namespace erl2d;

namespace {

std::vector<evo::Individual> tournament_population(const std::vector<int>& ages, const std::vector<double>& fitness) {
  std::vector<evo::Individual> pop;
  for (std::size_t i = 0; i < ages.size(); ++i)
    pop.push_back(evo_test::individual(100 + i, ages[i], fitness[i]));
  return pop;
}

}  // namespace

TEST_CASE("tournament draws 3 x below(remaining) per survivor and nothing else", "[course]") {
  const auto t = evo::make_selection("tournament");
  const auto pop = tournament_population(std::vector<int>(10, 0), {1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  Stream rng(5, Purpose::kSelection), expected(5, Purpose::kSelection);
  (void)t->survivors(pop, rng);
  for (std::uint64_t remaining = 10; remaining > 5; --remaining)
    for (int c = 0; c < 3; ++c) (void)expected.below(remaining);  // the handout's 15 calls for n = 10
  CHECK(rng.state() == expected.state());
}

TEST_CASE("tournament: NaN loses to every number, ties go to the younger, then the lower index", "[course]") {
  const auto t = evo::make_selection("tournament");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // n = 1: the one individual survives whatever its fitness, after three draws of below(1).
  Stream one(1, Purpose::kSelection);
  CHECK(t->survivors(tournament_population({3}, {nan}), one) == std::vector<std::size_t>{0});
  // Equal fitness everywhere: in every tournament the youngest contestant wins, so over many
  // seeds the single survivor of n = 2 is the younger one whenever both were drawn, and
  // individual 1 (age 0) can never lose to individual 0 (age 4).
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Stream a(seed, Purpose::kSelection), b(seed, Purpose::kSelection);
    const auto kept = t->survivors(tournament_population({4, 0}, {2.5, 2.5}), a);
    REQUIRE(kept.size() == 1);
    bool drew_young = false;
    for (int c = 0; c < 3; ++c) drew_young = drew_young || b.below(2) == 1;
    CHECK(kept[0] == (drew_young ? 1u : 0u));
    // NaN against a number: the number wins whenever drawn.
    Stream n(seed, Purpose::kSelection), m(seed, Purpose::kSelection);
    const auto kept_nan = t->survivors(tournament_population({0, 0}, {nan, -1e300}), n);
    bool drew_number = false;
    for (int c = 0; c < 3; ++c) drew_number = drew_number || m.below(2) == 1;
    CHECK(kept_nan[0] == (drew_number ? 1u : 0u));
    // Equal fitness and age: the lower index wins whenever drawn.
    Stream p(seed, Purpose::kSelection), q(seed, Purpose::kSelection);
    const auto kept_tie = t->survivors(tournament_population({1, 1}, {0.0, 0.0}), p);
    bool drew_low = false;
    for (int c = 0; c < 3; ++c) drew_low = drew_low || q.below(2) == 0;
    CHECK(kept_tie[0] == (drew_low ? 0u : 1u));
  }
}
