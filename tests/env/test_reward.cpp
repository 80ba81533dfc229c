// Rewards by name: the default is the thesis' formula with the arithmetic it always had;
// "standing-height" measures its height term in the body's own standing height; the plug-in
// "velocity-only" drops the height term.
#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "env/reward_registry.h"
#include "env/standing_height_reward.h"
#include "evo/segment_geometry.h"
#include "env/walker_env.h"
#include "exp/config.h"
#include "morph/mjcf_reader.h"
#include "morph/standing_height.h"
#include "sim/model.h"
#include "support/bodies.h"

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

// standing-height written out: the thesis' arithmetic with p_z / h_stand.
float standing_reward(const sim::World& w, const env::EnvParams& p) {
  float torque2 = 0.0f;
  for (int m = 0; m < static_cast<int>(w.model().motors.size()); ++m) {
    const float u = w.motor_torque(m);
    torque2 += u * u;
  }
  return p.velocity_weight * w.root_vx() - p.torque_cost * torque2 +
         p.height_weight * (w.root_height() / w.model().stand_height);
}

using erl2d::test::shipped_body;

}  // namespace

TEST_CASE("rewards are registered by name", "[env][reward]") {
  CHECK(env::reward_names() == std::vector<std::string>{"forward-velocity", "standing-height", "velocity-only"});
  for (const std::string& n : env::reward_names()) CHECK(env::make_reward(n)->name() == n);
  CHECK(env::EnvParams{}.reward == "forward-velocity");
  CHECK_THROWS_WITH(env::make_reward("distance"),
                    Contains("env.reward") && Contains("'distance'") && Contains("forward-velocity"));
}

TEST_CASE("forward-velocity gives the thesis reward bit for bit, velocity-only drops the height", "[env][reward]") {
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

TEST_CASE("standing-height: a body standing at its start pose earns height_weight from the height term",
          "[env][reward][standing]") {
  const auto standing = env::make_reward("standing-height");
  for (const char* file : {"hopper.xml", "walker2d.xml", "half_cheetah.xml", "antwalker.xml"}) {
    INFO(file);
    morph::Morphology m = shipped_body(file);
    evo::rest_on_ground(m, 0.0);  // its lowest point on the ground: the torso at h_stand exactly
    const sim::Model model = sim::compile(m, {});
    CHECK(model.stand_height == static_cast<float>(morph::standing_height(m)));
    // Before any step: no velocity, no motor torque; the torso is where the start pose puts it.
    const sim::World w(model);
    REQUIRE(w.root_vx() == 0.0f);
    REQUIRE(w.root_height() == model.stand_height);
    env::EnvParams p;
    p.reward = "standing-height";
    CHECK(standing->reward(w, p) == 1.0f);
    p.height_weight = 0.75f;
    CHECK(standing->reward(w, p) == 0.75f);
    // forward-velocity pays the torso's height in metres instead.
    CHECK(env::make_reward("forward-velocity")->reward(w, p) == 0.75f * model.stand_height);
  }
  // The file's own pose: Hopper's foot starts 4 cm above the ground, so 1.25 m / 1.21 m.
  const sim::Model hopper = sim::compile(shipped_body("hopper.xml"), {});
  CHECK(hopper.stand_height == Approx(1.21f));
  const sim::World w(hopper);
  CHECK(standing->reward(w, env::EnvParams{}) == 1.25f / hopper.stand_height);
}

TEST_CASE("standing-height is the thesis reward with p_z in standing heights, bit for bit", "[env][reward][standing]") {
  const sim::Model hopper = sim::compile(shipped_body("hopper.xml"), {});
  for (const sim::Model* model : {&hopper, &antwalker_model()}) {
    env::EnvParams p;
    p.episode_steps = 300;
    p.torque_cost = 1e-3f;
    p.height_weight = 0.5f;
    p.reward = "standing-height";
    env::EnvParams q = p;
    q.reward = "forward-velocity";
    env::WalkerEnv a(*model, p), b(*model, q);
    Stream ra(5, Purpose::kTest), rb(5, Purpose::kTest), act(6, Purpose::kTest);
    a.Reset(ra);
    b.Reset(rb);
    std::vector<float> action(static_cast<std::size_t>(a.act_dim()));
    for (int t = 0; t < p.episode_steps; ++t) {
      for (float& x : action) x = static_cast<float>(act.uniform(-1, 1));
      const float r = a.Step(action).reward, s = b.Step(action).reward;
      REQUIRE(std::bit_cast<std::uint32_t>(r) == std::bit_cast<std::uint32_t>(standing_reward(a.world(), p)));
      // The reward does not act on the world: the same physics as under forward-velocity.
      REQUIRE(a.world().root_x() == b.world().root_x());
      REQUIRE(s == thesis_reward(b.world(), q));
    }
  }
}

TEST_CASE("standing-height's h_stand is floored for a body whose geoms all lie above the torso origin",
          "[env][reward][standing]") {
  const morph::Morphology m = morph::parse_morphology(R"(<mujoco model="up">
  <worldbody>
    <body name="torso" pos="0 0 1">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false"/>
      <geom type="sphere" size="0.1" pos="0 0 0.3"/>
      <body name="arm" pos="0 0 0.3">
        <joint name="hip" axis="0 -1 0" range="-30 30"/>
        <geom type="capsule" size="0.05" fromto="0 0 0 0.3 0 0.3"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor joint="hip" gear="10"/></actuator>
</mujoco>
)", "up.xml");
  const sim::Model model = sim::compile(m, {});
  CHECK(model.stand_height == Approx(-0.2f));
  const sim::World w(model);
  CHECK(env::make_reward("standing-height")->reward(w, env::EnvParams{}) == 1.0f / env::kMinStandHeight);
}
