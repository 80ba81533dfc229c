// Gymnasium's Hopper, Walker2d and HalfCheetah (morphologies/) as starting bodies: each passes
// check, simulate and render, and its smoke-sized ERL and RL-only runs (configs/smoke-ROBOT*.toml,
// the standing-height reward) finish, give the same bytes on 1 and 2 threads, and, under ERL,
// change the body (the default mutation, add-remove-segment, finds sites on it).
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/files.h"
#include "support/run_cli.h"
#include "support/same_trials.h"

using erl2d::test::fresh_dir;
using erl2d::test::run_cli;
using erl2d::test::slurp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

struct Robot {
  const char* name;    // the configs' name: configs/NAME.toml, configs/smoke-NAME.toml
  const char* file;    // in morphologies/
  const char* check;   // what erl2d check says of it
};

const Robot kRobots[] = {
    {"hopper", "hopper.xml", "ok: model 'hopper', 4 segments in 4 links, 3 hinges, 3 motors"},
    {"walker2d", "walker2d.xml", "ok: model 'walker2d', 7 segments in 7 links, 6 hinges, 6 motors"},
    {"half-cheetah", "half_cheetah.xml", "ok: model 'cheetah', 7 segments in 7 links, 6 hinges, 6 motors"},
};

// The values of one column of a CSV text (header first line), top to bottom.
std::vector<std::string> column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  int at = -1, k = 0;
  for (std::istringstream h(line); std::getline(h, cell, ','); ++k)
    if (cell == name) at = k;
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (int i = 0; std::getline(row, cell, ','); ++i)
      if (i == at) out.push_back(cell);
  }
  return out;
}

}  // namespace

TEST_CASE("the Gymnasium robots pass check, simulate and render", "[cli][robots]") {
  const fs::path d = fresh_dir("robots_pictures");
  for (const Robot& r : kRobots) {
    INFO(r.file);
    const std::string body = std::string("morphologies/") + r.file;
    const auto c = run_cli("check " + body);
    INFO(c.output);
    CHECK(c.code == 0);
    CHECK_THAT(c.output, Contains(r.check));
    const auto s = run_cli("simulate " + body + " --steps 300 --actions random --json --config configs/" + r.name +
                           ".toml");
    INFO(s.output);
    CHECK(s.code == 0);
    CHECK(erl2d::test::json_field(s.output, "steps") == "300");
    const fs::path svg = d / (std::string(r.name) + ".svg");
    const auto p = run_cli("render " + body + " -o " + svg.string());
    INFO(p.output);
    CHECK(p.code == 0);
    CHECK(slurp(svg).find("<svg") != std::string::npos);
  }
  fs::remove_all(d);
}

TEST_CASE("the Gymnasium robots' smoke ERL and RL-only runs are the same on 1 and 2 threads",
          "[cli][robots][determinism][whole-run]") {
  for (const Robot& r : kRobots) {
    for (const std::string method : {"", "-rl-only"}) {
      const std::string config = "configs/smoke-" + std::string(r.name) + method + ".toml";
      INFO(config);
      const fs::path one = fresh_dir("robots_t1"), two = fresh_dir("robots_t2");
      const auto a = run_cli("run " + config + " --trials 0 --threads 1 --force --out " + one.string());
      INFO(a.output);
      REQUIRE(a.code == 0);
      const auto b = run_cli("run " + config + " --trials 0 --threads 2 --force --out " + two.string());
      INFO(b.output);
      REQUIRE(b.code == 0);
      CHECK(erl2d::test::require_same_trials(one, two, 1) > 5);
      const std::string gens = slurp(one / "trial_00" / "generations.csv");
      CHECK(column(gens, "fitness").size() == 3 * 4);
      for (const std::string& f : column(gens, "fitness")) CHECK(f != "nan");
      CHECK(slurp(one / "trial_00" / "config.toml").find("reward = \"standing-height\"") != std::string::npos);
      // ERL changes the body: mutants with other hashes (and other segment counts) than the start.
      const std::vector<std::string> hashes = column(gens, "morphology_hash");
      const std::set<std::string> distinct(hashes.begin(), hashes.end());
      if (method.empty()) {
        CHECK(distinct.size() > 2);
      } else {
        CHECK(distinct.size() == 1);
      }
      fs::remove_all(one);
      fs::remove_all(two);
    }
  }
}
