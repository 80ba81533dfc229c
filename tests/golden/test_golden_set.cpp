// Golden sets (a folder of trial goldens, like golden/thesis/): `verify RUN --golden SET`
// finds each run trial's golden by method and trial, one line per trial, absent trials named;
// `report SET` gives the same tables as the run folders the goldens were made from.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "support/files.h"
#include "support/run_cli.h"

using erl2d::test::fresh_dir;
using erl2d::test::run_cli;
using erl2d::test::slurp;
using erl2d::test::spit;
namespace fs = std::filesystem;

namespace {


// report.md without its "Read from ..." line, which names the folders.
std::string report_body(const fs::path& md) {
  std::string s = slurp(md);
  const std::size_t a = s.find("Read from "), b = s.find('\n', a);
  REQUIRE(a != std::string::npos);
  return s.erase(a, b - a);
}

// The run folders the set is made from, run once for the whole test case: Catch runs the case
// once per SECTION, and the trials would otherwise run again for each (4 times the work, about
// 30 s under the sanitizers). The sections change only the set, made anew each time.
const fs::path& smoke_runs() {
  static const fs::path dir = [] {
    const fs::path d = fresh_dir("golden_set_runs");
    const auto erl = run_cli("run configs/smoke.toml --trials 0-1 --threads 2 --out " + (d / "erl").string());
    const auto rl = run_cli("run configs/smoke-rl-only.toml --trials 0 --threads 1 --out " + (d / "rl").string());
    REQUIRE(erl.code == 0);
    REQUIRE(rl.code == 0);
    return d;
  }();
  return dir;
}

}  // namespace

TEST_CASE("a golden set verifies each trial against its own golden and names the absent ones", "[golden][trials]") {
  const fs::path& runs = smoke_runs();
  const fs::path dir = fresh_dir("golden_set");
  // The set: trial goldens one per trial and method, in subfolders, as golden/thesis/ is laid out.
  const fs::path set = dir / "set";
  fs::create_directories(set / "erl");
  fs::create_directories(set / "rl-only");
  for (const char* k : {"00", "01"}) {
    const auto w = run_cli("verify " + (runs / "erl" / ("trial_" + std::string(k))).string() + " --write-golden " +
                           (set / "erl" / ("trial_" + std::string(k) + ".csv")).string() + " --command smoke");
    REQUIRE(w.code == 0);
  }
  REQUIRE(run_cli("verify " + (runs / "rl" / "trial_00").string() + " --write-golden " +
                  (set / "rl-only" / "trial_00.csv").string())
              .code == 0);
  spit(set / "README.md", "not a golden\n");  // other files in the set are ignored

  SECTION("each run trial is identical; the set's other trials are listed as absent") {
    const auto v = run_cli("verify " + (runs / "erl").string() + " --golden " + set.string());
    INFO(v.output);
    CHECK(v.code == 0);
    CHECK(v.output.find("erl trial 0 (") != std::string::npos);
    CHECK(v.output.find("erl trial 1 (") != std::string::npos);
    CHECK(v.output.find(": identical to ") != std::string::npos);
    CHECK(v.output.find("rl-only trial 0 of the golden set") != std::string::npos);
    CHECK(v.output.find("identical: 2 of 2 run trials") != std::string::npos);
  }
  SECTION("an RL-only run verifies through the same set") {
    const auto v = run_cli("verify " + (runs / "rl").string() + " --golden " + set.string());
    INFO(v.output);
    CHECK(v.code == 0);
  }
  SECTION("a trial without a golden, or a divergent one, fails the verification") {
    fs::remove(set / "erl" / "trial_01.csv");
    const auto missing = run_cli("verify " + (runs / "erl").string() + " --golden " + set.string());
    INFO(missing.output);
    CHECK(missing.code == 1);
    CHECK(missing.output.find("erl trial 1 (") != std::string::npos);
    CHECK(missing.output.find("no golden in") != std::string::npos);
    // The rl-only golden renamed to stand for erl trial 1: it diverges, and the line says where.
    std::string text = slurp(set / "rl-only" / "trial_00.csv");
    const std::string row = "0,rl-only,";
    const std::size_t at = text.find(row);
    REQUIRE(at != std::string::npos);
    text.replace(at, row.size(), "0,erl,");
    // Its rows are led by trial 0; only the [trials] row is renamed, so trial 0 of erl is now in two files.
    spit(set / "erl" / "trial_01.csv", text);
    const auto twice = run_cli("verify " + (runs / "erl").string() + " --golden " + set.string());
    INFO(twice.output);
    CHECK(twice.code == 2);
    CHECK(twice.output.find("erl trial 0 is also in") != std::string::npos);
  }
  SECTION("report reads the set and prints what the run folders give") {
    const auto from_runs =
        run_cli("report " + (runs / "erl").string() + " " + (runs / "rl").string() + " -o " + (dir / "rep_runs").string());
    const auto from_set = run_cli("report " + set.string() + " -o " + (dir / "rep_set").string());
    INFO(from_runs.output);
    INFO(from_set.output);
    REQUIRE(from_runs.code == 0);
    REQUIRE(from_set.code == 0);
    CHECK(report_body(dir / "rep_runs" / "report.md") == report_body(dir / "rep_set" / "report.md"));
    CHECK(slurp(dir / "rep_runs" / "report_fitness.svg") == slurp(dir / "rep_set" / "report_fitness.svg"));
    // The gait (smoke runs measure it; the goldens hold it in [gait]): each best agent's last
    // episode there is its row of generations.csv here, so table, CSV and figure agree.
    CHECK(report_body(dir / "rep_set" / "report.md").find("\n## Gait of the final best agents\n") != std::string::npos);
    CHECK(from_set.output.find("Gait of the final best agents:") != std::string::npos);
    for (const char* f : {"report_table.csv", "report_curves.csv", "report_gait.svg"}) {
      INFO(f);
      CHECK(slurp(dir / "rep_runs" / f) == slurp(dir / "rep_set" / f));
    }
    CHECK(slurp(dir / "rep_set" / "report_table.csv").find("\nerl,erl,2,3,torso_height,") != std::string::npos);
    CHECK(from_set.output.find("| erl vs rl-only (n = 2, 1) |") != std::string::npos);
    // --trials keeps the chosen trial indices of every method.
    const auto only0 = run_cli("report " + set.string() + " --trials 0 -o " + (dir / "rep0").string());
    INFO(only0.output);
    CHECK(only0.code == 0);
    CHECK(only0.output.find("| erl | 1 |") != std::string::npos);
    const auto none = run_cli("report " + set.string() + " --trials 7 -o " + (dir / "rep7").string());
    CHECK(none.code == 2);
    CHECK(none.output.find("--trials 7: none of the trials") != std::string::npos);
  }
  fs::remove_all(dir);
}
