#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "env/walker_env.h"
#include "morph/mjcf_reader.h"
#include "sim/model.h"
#include "support/bodies.h"

using namespace erl2d;

namespace {
using erl2d::test::kAntWalker;
}

TEST_CASE("observation is [joint angles, joint speeds, previous action]", "[env]") {
  const sim::Model model = sim::compile(morph::read_morphology(kAntWalker), sim::SimParams{});
  env::EnvParams p;
  p.reset_noise = 0;
  env::WalkerEnv env(model, p);
  CHECK(env.obs_dim() == 24);
  CHECK(env.act_dim() == 8);
  Stream rng(1, Purpose::kEnvReset);
  auto obs = env.Reset(rng);
  for (float v : obs) CHECK(v == 0.0f);  // rest pose, no noise
  std::vector<float> a = {0.5f, -0.5f, 2.0f, -3.0f, 0, 0, std::numeric_limits<float>::quiet_NaN(), 1};
  const env::StepResult r = env.Step(a);
  obs = env.observation();
  CHECK(obs[16] == 0.5f);
  CHECK(obs[17] == -0.5f);
  CHECK(obs[18] == 1.0f);   // clipped
  CHECK(obs[19] == -1.0f);  // clipped
  CHECK(obs[22] == 0.0f);   // NaN becomes 0
  for (int j = 0; j < 8; ++j) {
    CHECK(obs[j] == env.world().joint_angle(j));
    CHECK(obs[8 + j] == env.world().joint_speed(j));
  }
  CHECK(std::isfinite(r.reward));
  CHECK_FALSE(r.truncated);
}

TEST_CASE("reward is v_x - 1e-6 |u|^2 + p_z and the episode truncates", "[env]") {
  const sim::Model model = sim::compile(morph::read_morphology(kAntWalker), sim::SimParams{});
  env::EnvParams p;
  p.episode_steps = 50;
  env::WalkerEnv env(model, p);
  Stream rng(2, Purpose::kEnvReset);
  env.Reset(rng);
  std::vector<float> a(8, 0.7f);
  env::StepResult r;
  for (int t = 0; t < 50; ++t) {
    r = env.Step(a);
    float u2 = 0;
    for (int m = 0; m < 8; ++m) u2 += env.world().motor_torque(m) * env.world().motor_torque(m);
    const float expected = env.world().root_vx() - 1e-6f * u2 + env.world().root_height();
    REQUIRE(r.reward == expected);
    REQUIRE(r.truncated == (t == 49));
  }
  CHECK(env.fitness() == env.world().root_x());
}

TEST_CASE("reset noise comes from the passed stream", "[env]") {
  const sim::Model model = sim::compile(morph::read_morphology(kAntWalker), sim::SimParams{});
  env::WalkerEnv env(model, env::EnvParams{});
  Stream r1(5, Purpose::kEnvReset), r2(5, Purpose::kEnvReset), r3(6, Purpose::kEnvReset);
  std::vector<float> a(8, 0.0f);
  env.Reset(r1);
  env.Step(a);
  const std::vector<float> o1(env.observation().begin(), env.observation().end());
  env.Reset(r2);
  env.Step(a);
  const std::vector<float> o2(env.observation().begin(), env.observation().end());
  env.Reset(r3);
  env.Step(a);
  const std::vector<float> o3(env.observation().begin(), env.observation().end());
  CHECK(o1 == o2);
  CHECK(o1 != o3);
}
