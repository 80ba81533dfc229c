// The config hash identifies a config in manifests, snapshots and goldens: every config of
// configs/ keeps the hash it has always had (pinned here), and every trial golden's recorded
// config hash is the hash of the config its command names. A change to how configs are read or
// written that moved one would orphan published goldens and snapshots.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <regex>

#include "exp/config.h"
#include "support/files.h"

namespace fs = std::filesystem;
using erl2d::exp::config_hash;
using erl2d::exp::load_config;

TEST_CASE("every config of configs/ keeps its pinned hash", "[exp][config]") {
  const std::map<std::string, std::string> pinned = {
      {"course-assignment.toml", "b6b4822527ad6280"}, {"course-rl-only.toml", "95b3aaa2ece071e3"},
      {"course.toml", "5e942a1b73402cd9"},            {"default.toml", "ab2fbcc553a25f9c"},
      {"course-rough.toml", "44006cbc9e635996"},       {"course-body-edit.toml", "7f66a11bb2303788"},
      {"smoke-body-edit.toml", "3355771e653a03d9"},
      {"smoke-rl-only.toml", "9c984b3d0e282ecd"},     {"smoke.toml", "a65b5201d53ec5fb"},
      {"course-controllers.toml", "b6516fd0e383da50"}, {"smoke-controllers.toml", "f84c7870a7adfdfd"},
      {"thesis-erl.toml", "ab2fbcc553a25f9c"},        {"thesis-rl-only.toml", "05e161a2a14b070e"},
      // Gymnasium's robots (morphologies/), course-sized and smoke-sized, standing-height reward.
      {"hopper.toml", "723f3b84a2d540a6"},            {"hopper-rl-only.toml", "6c984d29cf65058c"},
      {"walker2d.toml", "c3633846cda657ca"},          {"walker2d-rl-only.toml", "213b8231d1ad9d60"},
      {"half-cheetah.toml", "24d4e3a2ea9bec3a"},      {"half-cheetah-rl-only.toml", "45c0fe19410c50dc"},
      {"smoke-hopper.toml", "dedf2c2ce6fc16de"},      {"smoke-hopper-rl-only.toml", "ef5a584e7f6df6c4"},
      {"smoke-walker2d.toml", "3801af572a50321e"},    {"smoke-walker2d-rl-only.toml", "63314b745b4e10c4"},
      {"smoke-half-cheetah.toml", "bf57e032dfa384d2"}, {"smoke-half-cheetah-rl-only.toml", "b272ec980ec8731c"},
      // Health rules (docs/ppo.md): Gymnasium's for its robots, the upright AntWalker's, the smoke's.
      {"hopper-gym.toml", "5a15ea5ee3750391"},        {"hopper-gym-rl-only.toml", "cad9a9208fd10e87"},
      {"walker2d-gym.toml", "31143a0ab32e0adf"},      {"walker2d-gym-rl-only.toml", "eff0bdcc01b95899"},
      {"course-upright.toml", "c6fa36f3ea9de1b2"},    {"course-rl-only-upright.toml", "05329ce286133fe0"},
      {"thesis-erl-upright.toml", "8add2286a3b52979"},  {"thesis-rl-only-upright.toml", "064f5c29fd2e034f"},
      {"smoke-health.toml", "fc4a3a391deb9fbe"},
      {"smoke-lamarckian.toml", "fa2adaf351b9705e"},  {"course-lamarckian.toml", "eeead801fcee0ee0"},
      {"smoke-es.toml", "78c146b24fc9c3a5"},          {"course-es.toml", "42921a8bbc64ede8"},
      {"course-es-rl-only.toml", "86e92bf43748ca4e"}, {"smoke-design.toml", "9a0df100c790d8e5"},
      {"course-design.toml", "af9742c00e09a63a"},     {"course-reshape.toml", "8a0948331256a676"},
  };
  int seen = 0;
  for (const auto& e : fs::directory_iterator(ERL2D_SOURCE_DIR "/configs")) {
    if (e.path().extension() != ".toml") continue;
    const std::string name = e.path().filename().string();
    INFO(name);
    const auto it = pinned.find(name);
    REQUIRE(it != pinned.end());  // a new config gets its hash pinned here
    CHECK(fmt::format("{:016x}", config_hash(load_config(e.path().string()))) == it->second);
    ++seen;
  }
  CHECK(seen == static_cast<int>(pinned.size()));
}

TEST_CASE("every trial golden's config hash is its config's hash today", "[exp][config][golden][published]") {
  const std::regex command(R"(^# command: erl2d run (configs/[A-Za-z0-9_.-]+\.toml) )");
  const std::regex trials_row(R"(^[0-9]+,[A-Za-z0-9_.-]+,[0-9a-f]{16},([0-9a-f]{16})$)");
  int checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(ERL2D_SOURCE_DIR "/golden")) {
    if (e.path().extension() != ".csv") continue;
    const std::string text = erl2d::test::slurp(e.path());
    if (text.rfind("# erl2d golden: trial\n", 0) != 0) continue;
    INFO(e.path().string());
    std::smatch m;
    std::string config, line;
    std::istringstream in(text);
    bool in_trials = false;
    while (std::getline(in, line)) {
      if (std::regex_search(line, m, command)) config = m[1];
      if (line == "[trials]") in_trials = true;
      else if (line.empty()) in_trials = false;
      else if (in_trials && std::regex_match(line, m, trials_row)) {
        REQUIRE(!config.empty());
        CHECK(m[1].str() == fmt::format("{:016x}", config_hash(load_config(ERL2D_SOURCE_DIR "/" + config))));
        ++checked;
      }
    }
  }
  CHECK(checked >= 4);  // the smoke goldens (2 trials each) and the published thesis trials
}
