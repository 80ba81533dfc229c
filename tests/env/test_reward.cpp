// Rewards by name: the default is the thesis' formula with the arithmetic it always had; the
// plug-in "velocity-only" drops the height term.
#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "env/reward_registry.h"
#include "env/walker_env.h"
#include "exp/config.h"
#include "morph/mjcf_reader.h"
#include "sim/model.h"

using namespace erl2d;
using Catch::Matchers::Contains;

namespace {

const sim::Model& antwalker_model() {
  static const sim::Model m =
      sim::compile(morph::read_morphology(std::string(ERL2D_SOURCE_DIR) + "/morphologies/antwalker.xml"), {});
  return m;
}

// The reward WalkerEnv computed before rewards were plug-ins, written out here.
float thesis_reward(const sim::World& w, const env::EnvParams& p) {
  float torque2 = 0.0f;
  for (int m = 0; m < static_cast<int>(w.model().motors.size()); ++m) {
    const float u = w.motor_torque(m);
    torque2 += u * u;
  }
  return p.velocity_weight * w.root_vx() - p.torque_cost * torque2 + p.height_weight * w.root_height();
}

}  // namespace

TEST_CASE("rewards are registered by name", "[env][reward]") {
  CHECK(env::reward_names() == std::vector<std::string>{"forward-velocity", "velocity-only"});
  for (const std::string& n : env::reward_names()) CHECK(env::make_reward(n)->name() == n);
  CHECK(env::EnvParams{}.reward == "forward-velocity");
  CHECK_THROWS_WITH(env::make_reward("distance"),
                    Contains("env.reward") && Contains("'distance'") && Contains("forward-velocity"));
}

TEST_CASE("forward-velocity gives the thesis reward bit for bit; velocity-only drops the height", "[env][reward]") {
  env::EnvParams p;
  p.episode_steps = 300;
  p.torque_cost = 1e-3f;  // large enough to matter in the sum
  env::EnvParams q = p;
  q.reward = "velocity-only";
  env::WalkerEnv a(antwalker_model(), p), b(antwalker_model(), q);
  Stream ra(5, Purpose::kTest), rb(5, Purpose::kTest), act(6, Purpose::kTest);
  a.Reset(ra);
  b.Reset(rb);
  std::vector<float> action(static_cast<std::size_t>(a.act_dim()));
  for (int t = 0; t < p.episode_steps; ++t) {
    for (float& x : action) x = static_cast<float>(act.uniform(-1, 1));
    const float r = a.Step(action).reward, s = b.Step(action).reward;
    REQUIRE(std::bit_cast<std::uint32_t>(r) == std::bit_cast<std::uint32_t>(thesis_reward(a.world(), p)));
    // Same actions, same physics (the reward does not act on the world): only the height term differs.
    REQUIRE(a.world().root_x() == b.world().root_x());
    env::EnvParams no_height = q;
    no_height.height_weight = 0;  // + 0 * p_z adds exactly nothing
    REQUIRE(s == thesis_reward(b.world(), no_height));
  }
}

TEST_CASE("env.reward is read from the config and written only when not the default", "[env][reward][config]") {
  const exp::Config d = exp::parse_config("", "empty.toml");
  CHECK(exp::to_toml(d).find("\nreward = ") == std::string::npos);  // configs from before the key keep their hash
  const exp::Config v = exp::parse_config("[env]\nreward = \"velocity-only\"\n", "v.toml");
  CHECK(v.env.reward == "velocity-only");
  CHECK(exp::to_toml(v).find("reward = \"velocity-only\"") != std::string::npos);
  CHECK(exp::parse_config(exp::to_toml(v), "again.toml").env.reward == "velocity-only");
  CHECK(exp::config_hash(v) != exp::config_hash(d));
  CHECK_THROWS_WITH(exp::parse_config("[env]\nreward = \"nope\"\n", "bad.toml"),
                    Contains("bad.toml") && Contains("env.reward") && Contains("velocity-only"));
}
