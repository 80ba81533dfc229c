#include <catch2/catch.hpp>

#include <cmath>

#include "core/error.h"
#include "exp/config.h"

using namespace erl2d;

namespace {
std::string config_error(const std::string& text) {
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
  CHECK_THAT(config_error("[sim]\nfoo = 1\n"), Catch::Contains("cfg.toml:2: unknown config key sim.foo"));
  CHECK_THAT(config_error("[sim]\ndt = \"x\"\n"), Catch::Contains("cfg.toml:2: config key sim.dt must be a number"));
  CHECK_THAT(config_error("[env]\nepisode_steps = 1.5\n"), Catch::Contains("env.episode_steps must be an integer"));
  CHECK_THAT(config_error("[env]\nepisode_steps = 0\n"), Catch::Contains("cfg.toml: config key env.episode_steps"));
  CHECK_THAT(config_error("[sim]\ndt = = 3\n"), Catch::Contains("cfg.toml:2:"));
  CHECK_THAT(config_error("[simulation]\n"), Catch::Contains("cfg.toml:1: unknown config section"));
  CHECK_THAT(config_error("sim = 3\n"), Catch::Contains("'sim' must be a table"));
}

TEST_CASE("health rule keys: ranges read with inf, round-trip, and bad ranges name the key", "[exp][config][health]") {
  const exp::Config c = exp::parse_config(
      "[env]\nterminate_when_unhealthy = true\nhealthy_z_range = [0.5, inf]\nhealthy_angle_range = [-0.2, 0.2]\n"
      "healthy_reward = 1.0\n",
      "h.toml");
  CHECK(c.env.terminate_when_unhealthy);
  CHECK(c.env.healthy_z_range.lo == 0.5f);
  CHECK(std::isinf(c.env.healthy_z_range.hi));
  CHECK(c.env.healthy_angle_range.lo == -0.2f);
  CHECK(exp::to_toml(exp::parse_config(exp::to_toml(c), "again.toml")) == exp::to_toml(c));
  // At their defaults the keys are left out of the resolved config (every published hash stays).
  CHECK(exp::to_toml(exp::Config{}).find("healthy") == std::string::npos);
  CHECK_THAT(config_error("[env]\nhealthy_z_range = 0.5\n"),
             Catch::Contains("cfg.toml:2: config key env.healthy_z_range must be a range [lo, hi] of two numbers"));
  CHECK_THAT(config_error("[env]\nhealthy_z_range = [1, 0.5]\n"), Catch::Contains("env.healthy_z_range must be a range [lo, hi] with lo <= hi"));
  CHECK_THAT(config_error("[env]\nhealthy_z_range = [nan, 1]\n"), Catch::Contains("no nan"));
  CHECK_THAT(config_error("[env]\nhealthy_state_range = [-1e39, 1e39]\n"),
             Catch::Contains("env.healthy_state_range: -1e+39 is beyond a float's range"));
  CHECK_THAT(config_error("[env]\nhealthy_angle_range = [inf, inf]\n"),
             Catch::Contains("env.healthy_angle_range must be a range [lo, hi] that contains a number, not [inf, inf]"));
  CHECK_THAT(config_error("[env]\nterminate_when_unhealthy = true\n"),
             Catch::Contains("env.terminate_when_unhealthy") && Catch::Contains("no healthy range is bounded"));
  CHECK_THAT(config_error("[env]\nhealthy_reward = inf\n"), Catch::Contains("env.healthy_reward") && Catch::Contains("finite"));
}
