#include <catch2/catch.hpp>

#include <limits>
#include <vector>

#include "core/rng.h"
#include "evo/afpo_selection.h"
#include "evo_test_support.h"

using namespace erl2d::evo;
using evo_test::individual;
using Indices = std::vector<std::size_t>;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

Indices afpo(const std::vector<Individual>& pop) {
  erl2d::Stream rng(0, erl2d::Purpose::kSelection);
  const erl2d::StreamState before = rng.state();
  Indices s = make_afpo_selection()->survivors(pop, rng);
  CHECK(rng.state() == before);  // afpo draws nothing
  return s;
}

}  // namespace

TEST_CASE("afpo: younger and fitter dominates", "[evo][afpo]") {
  CHECK(afpo_dominates(individual(0, 1, 5), individual(1, 2, 3)));
  CHECK(afpo_dominates(individual(0, 2, 5), individual(1, 2, 3)));  // same age, fitter
  CHECK(afpo_dominates(individual(0, 1, 3), individual(1, 2, 3)));  // same fitness, younger
  CHECK_FALSE(afpo_dominates(individual(0, 2, 3), individual(1, 2, 3)));  // exact tie
  CHECK_FALSE(afpo_dominates(individual(0, 3, 5), individual(1, 2, 3)));  // older
  CHECK(afpo({individual(0, 1, 5), individual(1, 2, 3)}) == Indices{0});
  CHECK(afpo({individual(0, 2, 3), individual(1, 1, 5)}) == Indices{1});
}

TEST_CASE("afpo: equal ages keep only the best and its exact ties", "[evo][afpo]") {
  // Generation 0: all age 0, so fitness alone decides (the thesis' strict reading would keep all).
  CHECK(afpo({individual(0, 0, 1), individual(1, 0, 4), individual(2, 0, 2), individual(3, 0, 3)}) == Indices{1});
  CHECK(afpo({individual(0, 0, 4), individual(1, 0, 1), individual(2, 0, 4), individual(3, 0, -2)}) == Indices{0, 2});
  CHECK(afpo({individual(0, 0, 7), individual(1, 0, 7)}) == Indices{0, 1});
}

TEST_CASE("afpo: a trade-off between age and fitness keeps both", "[evo][afpo]") {
  // Older and fitter versus younger and less fit: neither dominates.
  CHECK(afpo({individual(0, 3, 10), individual(1, 0, 2)}) == Indices{0, 1});
  // A front of three plus two dominated ones (each beaten by someone younger and fitter).
  const std::vector<Individual> pop{individual(0, 0, 1), individual(1, 2, 5), individual(2, 1, 3),
                                    individual(3, 2, 4), individual(4, 1, 0)};
  CHECK(afpo(pop) == Indices{0, 1, 2});
}

TEST_CASE("afpo: NaN fitness sorts below everything", "[evo][afpo]") {
  CHECK(afpo({individual(0, 0, kNaN), individual(1, 0, -1e300)}) == Indices{1});
  // A failed young one does not protect itself against an equally young real one...
  CHECK(afpo({individual(0, 5, -1e300), individual(1, 0, kNaN), individual(2, 0, -5)}) == Indices{2});
  // ...but the youngest survives when all failed (ties with equal age all survive).
  CHECK(afpo({individual(0, 1, kNaN), individual(1, 0, kNaN), individual(2, 0, kNaN)}) == Indices{1, 2});
  CHECK(afpo_dominates(individual(0, 0, -std::numeric_limits<double>::infinity()), individual(1, 1, kNaN)));
}

TEST_CASE("afpo: a non-empty population keeps someone, an empty one no one", "[evo][afpo]") {
  CHECK(afpo({}).empty());
  CHECK(afpo({individual(0, 4, 1)}) == Indices{0});
}
