#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_cli.h"

using erl2d::test::run_cli;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("erl2d_test_" + name);
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST_CASE("smoke trials give byte-identical generations.csv on 1 and 2 threads", "[cli][run][determinism]") {
  const fs::path one = fresh_dir("run_t1"), two = fresh_dir("run_t2");
  const auto a = run_cli("run configs/smoke.toml --trials 0-1 --threads 1 --out " + one.string());
  INFO(a.output);
  REQUIRE(a.code == 0);
  const auto b = run_cli("run configs/smoke.toml --trials 0-1 --threads 2 --out " + two.string());
  INFO(b.output);
  REQUIRE(b.code == 0);
  for (const char* t : {"trial_00", "trial_01"}) {
    const std::string csv1 = slurp(one / t / "generations.csv"), csv2 = slurp(two / t / "generations.csv");
    CHECK(csv1.rfind("generation,individual,parent,age,segments,motors,fitness,last_return,", 0) == 0);
    CHECK(std::count(csv1.begin(), csv1.end(), '\n') == 1 + 3 * 4);
    CHECK(csv1 == csv2);
    CHECK(slurp(one / t / "config.toml") == slurp(two / t / "config.toml"));
    CHECK(fs::exists(one / t / "best" / "gen_002.xml"));
    CHECK(slurp(one / t / "manifest.json").find("\"complete\": true") != std::string::npos);
  }
  CHECK(slurp(one / "trial_00" / "generations.csv") != slurp(one / "trial_01" / "generations.csv"));
  // Refuses to overwrite results unless told to.
  const auto again = run_cli("run configs/smoke.toml --trials 0 --out " + one.string());
  CHECK(again.code == 2);
  CHECK(again.output.find("--force") != std::string::npos);
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST_CASE("run refuses bad trial sets and configs", "[cli][run]") {
  CHECK(run_cli("run configs/smoke.toml --trials 20 --out /tmp/erl2d_never").code == 2);
  CHECK(run_cli("run no/such.toml").code == 2);
  const auto r = run_cli("run tests/data/config/unknown_key.toml");
  CHECK(r.code == 2);
  CHECK(r.output.find("unknown_key.toml:3:") != std::string::npos);
}
