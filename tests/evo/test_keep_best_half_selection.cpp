#include <catch2/catch.hpp>

#include <limits>
#include <vector>

#include "core/rng.h"
#include "evo/keep_best_half_selection.h"
#include "evo_test_support.h"

using namespace erl2d::evo;
using evo_test::individual;
using Indices = std::vector<std::size_t>;

namespace {
Indices best_half(const std::vector<Individual>& pop) {
  erl2d::Stream rng(0, erl2d::Purpose::kSelection);
  return make_keep_best_half_selection()->survivors(pop, rng);
}
}  // namespace

TEST_CASE("keep-best-half keeps the fitter ceil(n/2), in index order", "[evo][keep-best-half]") {
  CHECK(best_half({individual(0, 0, 1), individual(1, 0, 4), individual(2, 0, 2), individual(3, 0, 3)}) == Indices{1, 3});
  CHECK(best_half({individual(0, 0, 1), individual(1, 0, 4), individual(2, 0, 2)}) == Indices{1, 2});
  CHECK(best_half({individual(0, 9, -1)}) == Indices{0});
  CHECK(best_half({}).empty());
}

TEST_CASE("keep-best-half breaks ties by age, then id, NaN last", "[evo][keep-best-half]") {
  // Three keep two: the fittest, then one of the tied pair.
  CHECK(best_half({individual(5, 2, 3), individual(6, 1, 3), individual(7, 9, 5)}) == Indices{1, 2});  // younger
  CHECK(best_half({individual(9, 1, 3), individual(4, 1, 3), individual(7, 9, 5)}) == Indices{1, 2});  // lower id
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(best_half({individual(0, 0, nan), individual(1, 5, -1e300)}) == Indices{1});
}
