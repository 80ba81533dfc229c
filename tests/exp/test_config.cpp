#include <catch2/catch.hpp>

#include "core/error.h"
#include "exp/config.h"

using namespace erl2d;

namespace {
std::string error_of(const std::string& text) {
  try {
    exp::parse_config(text, "cfg.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("an empty config gives the documented defaults", "[exp][config]") {
  const exp::Config c = exp::parse_config("", "empty.toml");
  CHECK(c.sim.dt == 1.0f / 60.0f);
  CHECK(c.sim.velocity_iterations == 8);
  CHECK(c.env.episode_steps == 3000);
  CHECK(c.env.torque_cost == 1e-6f);
  CHECK(c.morph.max_segments == 64);
}

TEST_CASE("config values are read and round-trip through to_toml", "[exp][config]") {
  const exp::Config c = exp::parse_config("[sim]\ndt = 0.01\nposition_iterations = 4\n[env]\nepisode_steps = 100\n", "a.toml");
  CHECK(c.sim.dt == 0.01f);
  CHECK(c.sim.position_iterations == 4);
  CHECK(c.env.episode_steps == 100);
  const exp::Config again = exp::parse_config(exp::to_toml(c), "b.toml");
  CHECK(exp::to_toml(again) == exp::to_toml(c));
  CHECK(again.sim.dt == c.sim.dt);
}

TEST_CASE("the shipped default config equals the built-in defaults", "[exp][config]") {
  CHECK(exp::to_toml(exp::load_config(ERL2D_SOURCE_DIR "/configs/default.toml")) == exp::to_toml(exp::Config{}));
}

TEST_CASE("config errors name the file, line and key", "[exp][config]") {
  CHECK_THAT(error_of("[sim]\nfoo = 1\n"), Catch::Contains("cfg.toml:2: unknown config key sim.foo"));
  CHECK_THAT(error_of("[sim]\ndt = \"x\"\n"), Catch::Contains("cfg.toml:2: config key sim.dt must be a number"));
  CHECK_THAT(error_of("[env]\nepisode_steps = 1.5\n"), Catch::Contains("env.episode_steps must be an integer"));
  CHECK_THAT(error_of("[env]\nepisode_steps = 0\n"), Catch::Contains("cfg.toml: config key env.episode_steps"));
  CHECK_THAT(error_of("[sim]\ndt = = 3\n"), Catch::Contains("cfg.toml:2:"));
  CHECK_THAT(error_of("[simulation]\n"), Catch::Contains("cfg.toml:1: unknown config section"));
  CHECK_THAT(error_of("sim = 3\n"), Catch::Contains("'sim' must be a table"));
}
