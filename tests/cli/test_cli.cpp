#include <catch2/catch.hpp>

#include "support/skip.h"

#include <filesystem>
#include <fstream>

#include "support/run_cli.h"

using erl2d::test::json_field;
using erl2d::test::run_cli;

namespace {
const std::string kSimulate = "simulate morphologies/antwalker.xml --steps 3000 --actions random --seed 7 --json";
using erl2d::test::kHwcapsMask;
}  // namespace

TEST_CASE("simulate prints the same hash twice and under the hwcaps mask", "[cli][determinism]") {
  const auto a = run_cli(kSimulate), b = run_cli(kSimulate), masked = run_cli(kSimulate, kHwcapsMask);
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  REQUIRE(masked.code == 0);
  const std::string hash = json_field(a.output, "hash");
  WARN("simulate antwalker random seed 7: hash " << hash << ", final_x " << json_field(a.output, "final_x"));
  CHECK(hash.size() == 16);
  CHECK(json_field(b.output, "hash") == hash);
  CHECK(json_field(masked.output, "hash") == hash);
  CHECK(json_field(a.output, "steps") == "3000");
  CHECK_FALSE(json_field(a.output, "final_x").empty());
  CHECK_FALSE(json_field(a.output, "return").empty());
  CHECK(a.output == masked.output);
}

TEST_CASE("simulate under qemu -cpu Nehalem prints the same hash", "[cli][determinism][qemu]") {
  if (!erl2d::test::have_qemu())
    ERL2D_SKIP("qemu-x86_64 (Debian package qemu-user) is not installed");
  const auto native = run_cli(kSimulate), emulated = run_cli(kSimulate, erl2d::test::kNehalem);
  REQUIRE(native.code == 0);
  INFO(emulated.output);
  REQUIRE(emulated.code == 0);
  CHECK(json_field(emulated.output, "hash") == json_field(native.output, "hash"));
}

TEST_CASE("train prints the same learner hashes twice, under the mask and under qemu",
          "[cli][determinism][train][whole-run]") {
  const std::string train = "train morphologies/antwalker.xml --episodes 3 --seed 1 --json";
  const auto a = run_cli(train), b = run_cli(train), masked = run_cli(train, kHwcapsMask);
  INFO(a.output);
  REQUIRE(a.code == 0);
  const std::string hash = json_field(a.output, "final_learner_hash");
  WARN("train antwalker 3 episodes seed 1: final learner hash " << hash);
  CHECK(hash.size() == 16);
  CHECK(b.output == a.output);
  CHECK(masked.output == a.output);
  if (!erl2d::test::kAddressSanitizer && erl2d::test::have_qemu()) {
    const auto emulated = run_cli(train, erl2d::test::kNehalem);
    CHECK(emulated.output == a.output);
  }
}

TEST_CASE("every subcommand answers --help", "[cli]") {
  for (const char* sub : {"simulate", "render", "check", "bench", "train", "run", "report"}) {
    const auto r = run_cli(std::string(sub) + " --help");
    INFO(sub << ": " << r.output);
    CHECK(r.code == 0);
    CHECK(r.output.find("Usage") != std::string::npos);
  }
  CHECK(run_cli("--help").code == 0);
}

TEST_CASE("usage errors exit 2", "[cli]") {
  CHECK(run_cli("").code == 2);
  CHECK(run_cli("no-such-command").code == 2);
  CHECK(run_cli("simulate").code == 2);
  CHECK(run_cli("simulate morphologies/antwalker.xml --actions dance").code == 2);
  CHECK(run_cli("simulate morphologies/antwalker.xml --steps -3").code == 2);
  const auto missing = run_cli("simulate no/such/file.xml");
  CHECK(missing.code == 2);
  CHECK(missing.output.find("no/such/file.xml") != std::string::npos);
}

TEST_CASE("check accepts the baseline and refuses malformed files with FILE:LINE", "[cli][check]") {
  const auto good = run_cli("check morphologies/antwalker.xml");
  INFO(good.output);
  CHECK(good.code == 0);
  CHECK(good.output.find("ok") != std::string::npos);
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(ERL2D_SOURCE_DIR "/tests/data/morph")) {
    if (e.path().extension() != ".xml" || e.path().filename().string().rfind("valid_", 0) == 0) continue;
    const std::string rel = "tests/data/morph/" + e.path().filename().string();
    const auto r = run_cli("check " + rel);
    INFO(rel << ": " << r.output);
    CHECK(r.code == 2);
    CHECK(r.output.find(rel + ":") != std::string::npos);
    ++n;
  }
  CHECK(n >= 5);
}

TEST_CASE("render writes an SVG with the motors labelled", "[cli][render]") {
  const std::string out = std::filesystem::temp_directory_path() / "erl2d_test_render.svg";
  const auto r = run_cli("render morphologies/antwalker.xml -o " + out);
  INFO(r.output);
  REQUIRE(r.code == 0);
  std::ifstream in(out);
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(svg.find("front_upper_thigh_joint") != std::string::npos);
  CHECK(svg.find("motor back_lower_shin") != std::string::npos);
  std::filesystem::remove(out);
}

TEST_CASE("a bad config is refused with the file, line and key", "[cli][config]") {
  const auto r = run_cli("simulate morphologies/antwalker.xml --steps 10 --config tests/data/config/unknown_key.toml");
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK(r.output.find("tests/data/config/unknown_key.toml:3:") != std::string::npos);
  CHECK(r.output.find("sim.time_step") != std::string::npos);
  const auto ok = run_cli("simulate morphologies/antwalker.xml --steps 10 --config configs/default.toml --json");
  INFO(ok.output);
  CHECK(ok.code == 0);
}

TEST_CASE("simulate stops where a terminating health rule ends the episode", "[cli][health]") {
  const std::filesystem::path cfg = std::filesystem::temp_directory_path() / "erl2d_test_simulate_health.toml";
  // No torso is ever 5 m up: the first step is unhealthy.
  std::ofstream(cfg) << "[env]\nterminate_when_unhealthy = true\nhealthy_z_range = [5.0, 10.0]\n";
  const auto r = run_cli("simulate morphologies/antwalker.xml --steps 100 --actions sine --json --config " + cfg.string());
  INFO(r.output);
  CHECK(r.code == 0);
  CHECK(json_field(r.output, "steps") == "1");
  CHECK(json_field(r.output, "terminated") == "true");
  const auto text = run_cli("simulate morphologies/antwalker.xml --steps 100 --actions sine --config " + cfg.string());
  CHECK(text.output.find("1 steps of sine actions, seed 1 (the health rule ended the episode after step 1)") !=
        std::string::npos);
  // Without a rule the key is not printed (every existing output keeps its text).
  const auto plain = run_cli("simulate morphologies/antwalker.xml --steps 10 --json");
  CHECK(plain.output.find("terminated") == std::string::npos);
  std::filesystem::remove(cfg);
}
