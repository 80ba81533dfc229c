// Config overrides (`erl2d run --set SECTION.KEY=VALUE`): they replace what the file says, are
// checked like its keys with messages naming the override, and enter the resolved config and
// its hash exactly as if the file had said them.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "exp/config.h"

using namespace erl2d;
using Catch::Contains;

namespace {

std::string override_error(const std::vector<std::string>& overrides) {
  try {
    exp::parse_config("[experiment]\npopulation = 4\n", "c.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("an override is the same config as a file that says it", "[exp][config][set]") {
  const exp::Config set = exp::parse_config(
      "[experiment]\npopulation = 4\n", "c.toml",
      {"experiment.population=6", "experiment.selection=keep-best-half", "ppo.hidden=[32, 32]", "env.episode_steps=100",
       "sim.dt=0.02"});
  const exp::Config file = exp::parse_config(
      "[experiment]\npopulation = 6\nselection = \"keep-best-half\"\n[ppo]\nhidden = [32, 32]\n[env]\n"
      "episode_steps = 100\n[sim]\ndt = 0.02\n",
      "d.toml");
  CHECK(set.experiment.population == 6);
  CHECK(set.experiment.selection == "keep-best-half");
  CHECK(set.ppo.hidden == std::vector<int>{32, 32});
  CHECK(exp::to_toml(set) == exp::to_toml(file));
  CHECK(exp::config_hash(set) == exp::config_hash(file));
  // The last of two overrides of one key wins; a quoted string is a string too.
  const exp::Config twice =
      exp::parse_config("", "e.toml", {"experiment.population=3", "experiment.population=5", "experiment.mutation=\"add-remove-segment\""});
  CHECK(twice.experiment.population == 5);
}

TEST_CASE("bad overrides are refused naming the override", "[exp][config][set]") {
  CHECK(override_error({"experiment.population=abc"}) ==
        "--set experiment.population=abc: config key experiment.population must be an integer");
  CHECK(override_error({"experiment.nope=1"}) == "--set experiment.nope=1: unknown config key experiment.nope");
  CHECK_THAT(override_error({"nosection.key=1"}), Contains("--set nosection.key=1: unknown config section or key 'nosection'"));
  CHECK_THAT(override_error({"population=3"}), Contains("--set population=3: an override reads --set SECTION.KEY=VALUE"));
  CHECK_THAT(override_error({"experiment.population"}), Contains("an override reads --set SECTION.KEY=VALUE"));
  CHECK_THAT(override_error({"experiment.population=0"}), Contains("experiment.population: must be in [1, 10000]"));
  CHECK_THAT(override_error({"experiment.method=\"evolve\""}), Contains("--set experiment.method=\"evolve\": config key experiment.method must be"));
}
