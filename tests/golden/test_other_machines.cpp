// The golden suite on "other machines" through the erl2d CLI: glibc's FMA/AVX code paths
// masked, and an emulated Nehalem (no AVX, no FMA) under qemu-user.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "support/run_cli.h"
#include "support/skip.h"

using erl2d::test::run_cli;
namespace fs = std::filesystem;

namespace {

using erl2d::test::kHwcapsMask;

void check_layers(const std::string& prefix, const std::vector<std::string>& layers) {
  std::string args = "golden golden";
  for (const std::string& l : layers) args += " --layer " + l;
  const auto r = run_cli(args, prefix);
  INFO(prefix << "\n" << r.output);
  CHECK(r.code == 0);
  for (const std::string& layer : layers)
    CHECK(r.output.find(layer + std::string(layer.size() < 11 ? 12 - layer.size() : 1, ' ') + "identical") !=
          std::string::npos);
}

using erl2d::test::have_qemu;

}  // namespace

TEST_CASE("the layer goldens hold under the glibc hwcaps mask", "[golden][other_machine]") {
  check_layers(kHwcapsMask, {"det_math", "rng", "physics", "terrain-slope", "terrain-steps", "terrain-rough", "ppo_update",
                       "train", "es_update"});
}

TEST_CASE("smoke trials under the glibc hwcaps mask equal their goldens", "[golden][other_machine]") {
  // The thesis' ERL, Lamarckian inheritance, the ES learner and design learning.
  for (const auto& [config, golden] : {std::pair{"smoke", "smoke-erl"}, std::pair{"smoke-lamarckian", "smoke-lamarckian"},
                                       std::pair{"smoke-es", "smoke-es"},
                                       std::pair{"smoke-design", "smoke-design"}}) {
    INFO(config);
    const fs::path dir = fs::temp_directory_path() / "erl2d_test_golden_mask";
    fs::remove_all(dir);
    const auto run = run_cli(fmt::format("run configs/{}.toml --trials 1 --threads 3 --out {}", config, dir.string()),
                             kHwcapsMask);
    INFO(run.output);
    REQUIRE(run.code == 0);
    const auto v = run_cli(fmt::format("verify {} --golden golden/trial-{}.csv", (dir / "trial_01").string(), golden),
                           kHwcapsMask);
    INFO(v.output);
    CHECK(v.code == 0);
    fs::remove_all(dir);
  }
}

TEST_CASE("the layer goldens hold under qemu -cpu Nehalem", "[golden][other_machine][qemu]") {
  if (!have_qemu()) ERL2D_SKIP("qemu-x86_64 (Debian package qemu-user) is not installed");
  // train is left out to keep ctest short (about 15 s of emulation); tests/cli runs erl2d train
  // under Nehalem, and tools/cross-check runs every layer under Nehalem and qemu64.
  check_layers(erl2d::test::kNehalem, {"det_math", "rng", "physics", "terrain-rough", "ppo_update", "es_update"});
}
