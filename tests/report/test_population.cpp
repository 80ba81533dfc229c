// report/population.h: pooled quartiles, body size and the lineage of the final best body.
#include <catch2/catch.hpp>

#include <cmath>

#include "report/population.h"
#include "report/report_fixtures.h"
#include "report/trial_folders.h"

using namespace erl2d;
using Catch::Matchers::Contains;

namespace {

using erl2d::test::fixture_trials;

}  // namespace

TEST_CASE("population_summary: per method and generation, quartiles of every individual, the best, body size",
          "[report][population]") {
  const auto trials = fixture_trials({test::report_data("run_erl"), test::report_data("run_rl")});
  const report::PopulationSummary p = report::population_summary(trials);
  REQUIRE(p.methods.size() == 2);
  CHECK(p.methods[0].method == "erl");
  CHECK(p.methods[1].method == "rl-only");
  const report::MethodPopulation& erl = p.methods[0];
  CHECK(erl.trials == 2);
  REQUIRE(erl.curve.size() == 3);
  // Generation 1 of trial 0 has one failed individual (nan): left out of the quartiles, counted.
  int failed = 0;
  for (const auto& g : erl.curve) failed += g.failed;
  CHECK(failed >= 1);
  for (const auto& g : erl.curve) {
    INFO("generation " << g.generation);
    CHECK(g.trials == 2);
    CHECK(g.individuals + g.failed == 6);
    CHECK(g.q1 <= g.median);
    CHECK(g.median <= g.q3);
    CHECK(g.q3 <= g.best);
    CHECK(g.min_segments <= g.segments);
    CHECK(g.segments <= g.max_segments);
  }
  // Generation 0 of trial 0 is 1.0, 2.0, 0.5 (segments 13 each): the pool has them.
  CHECK(erl.curve[0].best >= 2.0);
  CHECK(erl.curve[0].min_segments <= 13);
}

TEST_CASE("population_summary: the lineage of the final best body follows the parent column", "[report][population]") {
  const report::PopulationSummary p = report::population_summary(fixture_trials({test::report_data("run_erl/trial_00")}));
  REQUIRE(p.lineage);
  const report::Lineage& l = *p.lineage;
  CHECK(l.method == "erl");
  CHECK(l.generation == 2);
  REQUIRE(!l.ancestors.empty());
  // The chain ends at the final best and starts in the initial population (parent -1).
  CHECK(l.ancestors.front().parent == -1);
  for (std::size_t i = 1; i < l.ancestors.size(); ++i)
    CHECK(l.ancestors[i].parent == static_cast<std::int64_t>(l.ancestors[i - 1].individual));
  const report::Ancestor& best = l.ancestors.back();
  CHECK(best.generations.back() == 2);
  {  // trial 0's final best is 5 (4.0 m), child of 4, child of 2
    CHECK(l.trial == 0);
    REQUIRE(l.ancestors.size() == 3);
    CHECK(l.ancestors[0].individual == 2);
    CHECK(l.ancestors[1].individual == 4);
    CHECK(best.individual == 5);
    CHECK(best.fitness.back() == 4.0);
    CHECK(best.segments == 15);
  }
}

TEST_CASE("the population figures draw as SVG with their titles and legends, the same bytes each time",
          "[report][population]") {
  const report::PopulationSummary p =
      report::population_summary(fixture_trials({test::report_data("run_erl"), test::report_data("run_rl")}));
  for (const report::Figure& f : {report::population_figure(p), report::body_size_figure(p), report::lineage_figure(p)}) {
    INFO(f.name);
    const std::string svg = report::figure_svg(f);
    CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"900\" height=\"540\"", 0) == 0);
    CHECK_THAT(svg, Contains("<title>" + f.title + "</title>"));
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find("inf") == std::string::npos);
    CHECK(report::figure_svg(f) == svg);
  }
  CHECK_THAT(report::figure_svg(report::population_figure(p)), Contains(">erl (2)</text>") && Contains(">median</text>"));
  CHECK_THAT(report::figure_svg(report::body_size_figure(p)), Contains(">mean motors</text>"));
  CHECK_THAT(report::figure_svg(report::lineage_figure(p)), Contains("Ancestors, oldest first"));
  // No trial with a finite final fitness: the lineage figure says so instead.
  const report::PopulationSummary none = report::population_summary(fixture_trials({test::report_data("all_nan")}));
  CHECK_FALSE(none.lineage);
  CHECK_THAT(report::figure_svg(report::lineage_figure(none)), Contains("No trial has a final best body"));
}
