#include <bit>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/error.h"
#include "report/aggregate.h"
#include "report/sample_stats.h"
#include "report_fixtures.h"

using erl2d::test::report_data;
using erl2d::test::summarize;
namespace report = erl2d::report;
using Catch::Detail::Approx;

TEST_CASE("sample mean and std (n - 1), 0 for one value, NaN for none", "[report]") {
  const std::vector<double> v = {1, 2, 4};
  const report::MeanStd s = report::mean_std(v);
  CHECK(s.n == 3);
  CHECK(s.mean == Approx(7.0 / 3).epsilon(1e-15));
  CHECK(s.std == Approx(std::sqrt(7.0 / 3)).epsilon(1e-15));  // ((4/3)^2 + (1/3)^2 + (5/3)^2) / 2 = 7/3
  const std::vector<double> one = {-3.5};
  CHECK(report::mean_std(one).mean == -3.5);
  CHECK(report::mean_std(one).std == 0.0);
  CHECK(std::isnan(report::mean_std(std::vector<double>{}).mean));
}

TEST_CASE("the best agent: highest fitness, NaN lowest, ties to the lower id", "[report]") {
  const auto b0 = report::best_per_generation(report::read_trial(report_data("run_erl/trial_00")));
  REQUIRE(b0.size() == 3);
  CHECK(b0[0].individual == 1);
  CHECK(b0[1].individual == 1);  // 4 and 1 tie at 2.5; 4 comes first in the file, 1 has the lower id
  CHECK(b0[1].last_return == 25.0);
  CHECK(b0[2].individual == 5);
  const auto b1 = report::best_per_generation(report::read_trial(report_data("run_erl/trial_01")));
  CHECK(b1[2].individual == 3);  // 5 failed (nan) and ranks below every number
  const auto all_nan = report::best_per_generation(report::read_trial(report_data("all_nan/trial_00")));
  REQUIRE(all_nan.size() == 2);
  CHECK(all_nan[1].individual == 0);  // everyone failed: the lowest id
  CHECK(std::isnan(all_nan[1].fitness));
}

TEST_CASE("per method and generation: mean and sample std over trials, hand-computed", "[report]") {
  // Given in reverse: trials are summed in order of their index whatever the order on input.
  const report::Summary s = summarize({report_data("run_rl/trial_01"), report_data("run_erl/trial_01"),
                                       report_data("run_rl/trial_00"), report_data("run_erl/trial_00")});
  REQUIRE(s.methods.size() == 2);
  REQUIRE(s.notes.size() == 2);  // the failed evaluations (nan): two of erl, one of rl-only
  CHECK(s.notes[0].rfind("erl: 2 of ", 0) == 0);
  CHECK(s.notes[1].rfind("rl-only: 1 of ", 0) == 0);
  const report::MethodSummary& erl = s.methods[0];
  const report::MethodSummary& rl = s.methods[1];
  CHECK(erl.method == "erl");
  CHECK(rl.method == "rl-only");
  CHECK(erl.trials == std::vector<int>{0, 1});
  CHECK(erl.common_generations == 3);
  CHECK(erl.longest_generations == 3);
  REQUIRE(erl.curve.size() == 3);
  REQUIRE(rl.curve.size() == 3);
  const double r2 = std::sqrt(2.0);
  // erl best fitness per generation: trial 0 = 2, 2.5, 4; trial 1 = 1.5, 3.5, 5.
  CHECK(erl.curve[0].fitness.mean == 1.75);
  CHECK(erl.curve[0].fitness.std == Approx(0.5 / r2));
  CHECK(erl.curve[1].fitness.mean == 3.0);
  CHECK(erl.curve[1].fitness.std == Approx(1.0 / r2));
  CHECK(erl.curve[2].fitness.mean == 4.5);
  CHECK(erl.curve[2].fitness.std == Approx(1.0 / r2));
  // erl best agent's last return: trial 0 = 20, 25, 35; trial 1 = 12, 26, 40.
  CHECK(erl.curve[0].last_return.mean == 16.0);
  CHECK(erl.curve[0].last_return.std == Approx(8.0 / r2));
  CHECK(erl.curve[1].last_return.mean == 25.5);
  CHECK(erl.curve[2].last_return.mean == 37.5);
  CHECK(erl.curve[2].last_return.std == Approx(5.0 / r2));
  CHECK(erl.curve[2].trials == 2);
  // rl-only fitness: trial 0 = -0.5, -0.2 (tie of ids 1 and 2), 0.5; trial 1 = -0.5, 0 (nan beside), 1.
  CHECK(rl.curve[0].fitness.mean == -0.5);
  CHECK(rl.curve[0].fitness.std == 0.0);
  CHECK(rl.curve[1].fitness.mean == Approx(-0.1));
  CHECK(rl.curve[1].fitness.std == Approx(0.2 / r2));
  CHECK(rl.curve[2].fitness.mean == 0.75);
  // rl-only last return: trial 0 = -3, -1 (id 1 of the tie), 2; trial 1 = -2, 0, 4.
  CHECK(rl.curve[0].last_return.mean == -2.5);
  CHECK(rl.curve[1].last_return.mean == -0.5);
  CHECK(rl.curve[1].last_return.std == Approx(1.0 / r2));
  CHECK(rl.curve[2].last_return.mean == 3.0);
  CHECK(rl.curve[2].last_return.std == Approx(r2));
  CHECK(&rl.final_stats() == &rl.curve[2]);
}

TEST_CASE("the same trials give the same bits in any input order", "[report]") {
  const report::Summary a = summarize({report_data("run_erl"), report_data("run_rl")});
  const report::Summary b = summarize({report_data("run_rl/trial_01"), report_data("run_rl/trial_00"),
                                       report_data("run_erl/trial_01"), report_data("run_erl/trial_00")});
  REQUIRE(a.methods.size() == b.methods.size());
  for (std::size_t m = 0; m < a.methods.size(); ++m)
    for (std::size_t g = 0; g < a.methods[m].curve.size(); ++g) {
      CHECK(std::bit_cast<std::uint64_t>(a.methods[m].curve[g].fitness.std) ==
            std::bit_cast<std::uint64_t>(b.methods[m].curve[g].fitness.std));
      CHECK(std::bit_cast<std::uint64_t>(a.methods[m].curve[g].last_return.mean) ==
            std::bit_cast<std::uint64_t>(b.methods[m].curve[g].last_return.mean));
    }
}

TEST_CASE("uneven trials: final values at the last generation every trial reached, said in a note", "[report]") {
  const report::Summary s = summarize({report_data("uneven")});
  REQUIRE(s.methods.size() == 1);
  const report::MethodSummary& m = s.methods[0];
  CHECK(m.common_generations == 2);
  CHECK(m.longest_generations == 3);
  CHECK(m.incomplete == std::vector<int>{1});
  REQUIRE(m.curve.size() == 3);
  CHECK(m.curve[2].trials == 1);
  CHECK(m.curve[2].fitness.mean == 6.0);
  CHECK(m.curve[2].fitness.std == 0.0);
  CHECK(&m.final_stats() == &m.curve[1]);
  CHECK(m.final_stats().fitness.mean == 3.0);       // (4 + 2) / 2
  CHECK(m.final_stats().last_return.mean == 28.0);  // (40 + 16) / 2
  REQUIRE(s.notes.size() == 2);
  CHECK(s.notes[0].find("erl: trials differ in length (2 to 3 generations); final values are at generation 1") == 0);
  CHECK(s.notes[0].find("shortest: trial 1") != std::string::npos);
  CHECK(s.notes[1] == "erl: trial 1 is still running or was stopped (2 of 3 planned generations)");
}

TEST_CASE("a generation where everyone failed gives a NaN point, not a number", "[report]") {
  const report::Summary s = summarize({report_data("all_nan")});
  REQUIRE(s.methods[0].curve.size() == 2);
  CHECK(s.methods[0].curve[0].fitness.mean == 1.0);
  CHECK(std::isnan(s.methods[0].curve[1].fitness.mean));
  REQUIRE(s.notes.size() == 2);
  CHECK(s.notes[0] ==
        "erl: 2 of 4 evaluations failed with a NaN or infinity and rank last (why and where: failures.csv in each "
        "trial folder)");
  CHECK(s.notes[1] ==
        "erl: in trial 0 every individual failed (nan) in generation 1; the means there are nan and the "
        "curves break");
}

TEST_CASE("one trial twice is refused, naming both folders", "[report]") {
  try {
    summarize({report_data("duplicate")});
    FAIL("no error");
  } catch (const erl2d::InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("trial 0 of method erl appears twice") == 0);
    CHECK(m.find("duplicate/trial_00") != std::string::npos);
    CHECK(m.find("duplicate/trial_01") != std::string::npos);
  }
  CHECK_THROWS_AS(summarize({report_data("no_such_run")}), erl2d::InputError);
  CHECK_THROWS_AS(summarize({report_data("")}), erl2d::InputError);  // tests/data/report: no manifest, no trial_*
}
