// Terrains through the command line: a bad terrain value is exit 2 naming its key (and the
// config file), a run on rough ground names its terrain in the manifest and the resolved config,
// and its pictures (replay's SVG, render's contact sheet) draw the terrain's profile.
#include <catch2/catch.hpp>

#include <fstream>

#include "support/files.h"
#include "support/run_cli.h"

using erl2d::test::fresh_dir;
using erl2d::test::run_cli;
using erl2d::test::slurp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

fs::path write_config(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST_CASE("a bad terrain parameter is exit 2 naming the key and the config", "[cli][terrain]") {
  const fs::path d = fresh_dir("terrain_bad");
  const struct {
    const char* text;
    const char* expect;
  } bad[] = {
      {"[sim]\nterrain = \"rough\"\nrough_wavelength = 0.05\n", "sim.rough_wavelength"},
      {"[sim]\nterrain = \"rough\"\nrough_amplitude = -0.1\n", "sim.rough_amplitude"},
      {"[sim]\nterrain = \"slope\"\nslope_angle = 45\n", "sim.slope_angle"},
      {"[sim]\nterrain = \"steps\"\nstep_height = 0\n", "sim.step_height"},
      {"[sim]\nterrain = \"steps\"\nstep_spacing = 0\n", "sim.step_spacing"},
      {"[sim]\nterrain = \"slope\"\nterrain_length = 6000\n", "sim.terrain_length"},
      {"[sim]\nterrain_start = -2\n", "sim.terrain_start"},
      {"[sim]\nterrain = \"hills\"\n", "sim.terrain must be \"flat\" or \"slope\" or \"steps\" or \"rough\""},
  };
  int i = 0;
  for (const auto& b : bad) {
    const fs::path config = write_config(d, "bad_" + std::to_string(i++) + ".toml", b.text);
    const auto r = run_cli("simulate morphologies/antwalker.xml --steps 10 --config " + config.string());
    INFO(b.text << r.output);
    CHECK(r.code == 2);
    CHECK_THAT(r.output, Contains(b.expect) && Contains(config.filename().string()));
  }
  fs::remove_all(d);
}

TEST_CASE("simulate on rough ground: the same for a seed, keyed by --seed", "[cli][terrain]") {
  const fs::path d = fresh_dir("terrain_simulate");
  const fs::path config = write_config(d, "rough.toml", "[sim]\nterrain = \"rough\"\nrough_amplitude = 0.1\n");
  const std::string cmd = "simulate morphologies/antwalker.xml --steps 600 --actions sine --json --config " + config.string();
  const auto a = run_cli(cmd + " --seed 3"), b = run_cli(cmd + " --seed 3"), flat = run_cli(
      "simulate morphologies/antwalker.xml --steps 600 --actions sine --json --seed 3");
  REQUIRE(a.code == 0);
  CHECK(a.output == b.output);
  CHECK(a.output != flat.output);
  fs::remove_all(d);
}

TEST_CASE("a run on rough ground names it in the manifest and draws it", "[cli][terrain][pictures]") {
  const fs::path d = fresh_dir("terrain_run");
  const std::string src = ERL2D_SOURCE_DIR;
  const fs::path config = write_config(d, "rough.toml",
                                       "[experiment]\nmethod = \"erl\"\ngenerations = 2\npopulation = 2\n"
                                       "episodes_per_generation = 1\nmorphology = \"" + src +
                                           "/morphologies/antwalker.xml\"\nseeds = \"" + src +
                                           "/seeds/thesis.txt\"\n[env]\nepisode_steps = 100\n[sim]\n"
                                           "terrain = \"rough\"\nrough_amplitude = 0.08\n[snapshots]\nkeep = \"all\"\n");
  const auto run = run_cli("run " + config.string() + " --trials 0 --threads 2 --out " + (d / "run").string());
  INFO(run.output);
  REQUIRE(run.code == 0);
  const fs::path trial = d / "run" / "trial_00";
  CHECK_THAT(slurp(trial / "manifest.json"),
             Contains("\"terrain\": \"rough amplitude 0.08 m wavelength 1 m from x = 1 m over 100 m (from the trial seed)\""));
  const std::string resolved = slurp(trial / "config.toml");
  CHECK_THAT(resolved, Contains("terrain = \"rough\"") && Contains("rough_amplitude = 0.08"));
  CHECK(resolved.find("rough_wavelength") == std::string::npos);  // a default: not stated

  const auto replay = run_cli("replay " + trial.string() + " --generation 1 -o " + (d / "walk.svg").string());
  INFO(replay.output);
  REQUIRE(replay.code == 0);
  CHECK_THAT(replay.output, Contains("bit-identical"));
  CHECK_THAT(slurp(d / "walk.svg"), Contains("<polygon points=") && Contains("fill=\"#d9ccb3\""));

  const auto sheet = run_cli("render " + trial.string() + " --generation 1 -o " + (d / "sheet.svg").string());
  INFO(sheet.output);
  REQUIRE(sheet.code == 0);
  CHECK_THAT(slurp(d / "sheet.svg"), Contains("<polyline points=") && Contains("stroke=\"#777\""));
  fs::remove_all(d);
}
