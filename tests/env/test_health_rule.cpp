#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "env/gait_meter.h"
#include "env/walker_env.h"
#include "morph/mjcf_reader.h"
#include "sim/model.h"
#include "support/bodies.h"

using namespace erl2d;

namespace {
using erl2d::test::kAntWalker;
constexpr float kInf = std::numeric_limits<float>::infinity();

// Steps `env` with constant actions `a` until it terminates or `steps` pass; the step count.
int steps_until_terminated(env::WalkerEnv& env, float a, int steps, env::StepResult* last = nullptr) {
  const std::vector<float> action(env.act_dim(), a);
  for (int t = 1; t <= steps; ++t) {
    const env::StepResult r = env.Step(action);
    if (last) *last = r;
    if (r.terminated) return t;
  }
  return steps;
}
}  // namespace

TEST_CASE("without a health rule every step is healthy and nothing terminates or is added", "[env][health]") {
  const sim::Model model = sim::compile(morph::read_morphology(kAntWalker), sim::SimParams{});
  env::EnvParams p;
  p.episode_steps = 300;
  CHECK_FALSE(p.has_health_rule());
  env::WalkerEnv a(model, p), b(model, p);
  Stream ra(4, Purpose::kEnvReset), rb(4, Purpose::kEnvReset);
  a.Reset(ra);
  b.Reset(rb);
  const std::vector<float> act(a.act_dim(), 1.0f);
  p.healthy_reward = 0;  // explicit default
  for (int t = 0; t < 300; ++t) {
    const env::StepResult r = a.Step(act);
    CHECK(r.healthy);
    CHECK_FALSE(r.terminated);
    CHECK(r.reward == b.Step(act).reward);
  }
}

TEST_CASE("the health rule ends an episode on the first unhealthy step", "[env][health]") {
  const sim::Model model = sim::compile(morph::read_morphology(kAntWalker), sim::SimParams{});
  env::EnvParams p;
  p.episode_steps = 3000;
  p.terminate_when_unhealthy = true;
  SECTION("a height the resting body is below: the first step") {
    p.healthy_z_range = ValueRange{5.0f, kInf};
    env::WalkerEnv env(model, p);
    Stream rng(1, Purpose::kEnvReset);
    env.Reset(rng);
    env::StepResult r;
    CHECK(steps_until_terminated(env, 0.0f, 10, &r) == 1);
    CHECK_FALSE(r.healthy);
    CHECK_FALSE(r.truncated);
  }
  SECTION("a tilt range: the step where the torso's tilt leaves it") {
    p.healthy_angle_range = ValueRange{-0.05f, 0.05f};
    env::WalkerEnv env(model, p);
    Stream rng(2, Purpose::kEnvReset);
    env.Reset(rng);
    const std::vector<float> action(env.act_dim(), 1.0f);
    int t = 0;
    env::StepResult r;
    do {
      r = env.Step(action);
      ++t;
      if (!r.terminated) CHECK(std::abs(env.torso_tilt()) <= 0.05f);
    } while (!r.terminated && t < 3000);
    REQUIRE(r.terminated);
    CHECK(std::abs(env.torso_tilt()) > 0.05f);
    CHECK_FALSE(env.upright());  // the angle range is the upright rule when bounded
  }
  SECTION("a state range: a joint speed over the bound") {
    p.healthy_state_range = ValueRange{-0.5f, 0.5f};
    env::WalkerEnv env(model, p);
    Stream rng(3, Purpose::kEnvReset);
    env.Reset(rng);
    CHECK(steps_until_terminated(env, 1.0f, 200) < 200);
  }
  SECTION("without terminate_when_unhealthy the same rule only reports") {
    p.terminate_when_unhealthy = false;
    p.healthy_z_range = ValueRange{5.0f, kInf};
    env::WalkerEnv env(model, p);
    Stream rng(1, Purpose::kEnvReset);
    env.Reset(rng);
    env::StepResult r;
    CHECK(steps_until_terminated(env, 0.0f, 10, &r) == 10);
    CHECK_FALSE(r.healthy);
  }
}

TEST_CASE("healthy_reward is added on healthy steps only", "[env][health]") {
  const sim::Model model = sim::compile(morph::read_morphology(kAntWalker), sim::SimParams{});
  env::EnvParams base;
  env::EnvParams paid = base;
  paid.healthy_reward = 1.0f;
  paid.healthy_z_range = ValueRange{0.5f, kInf};
  env::EnvParams unpaid = paid;
  unpaid.healthy_z_range = ValueRange{5.0f, kInf};  // never healthy
  env::WalkerEnv a(model, base), b(model, paid), c(model, unpaid);
  Stream ra(9, Purpose::kEnvReset), rb(9, Purpose::kEnvReset), rc(9, Purpose::kEnvReset);
  a.Reset(ra);
  b.Reset(rb);
  c.Reset(rc);
  const std::vector<float> act(a.act_dim(), 0.0f);
  for (int t = 0; t < 20; ++t) {
    const float r0 = a.Step(act).reward;
    const env::StepResult r1 = b.Step(act);
    REQUIRE(r1.healthy);
    CHECK(r1.reward == r0 + 1.0f);
    CHECK(c.Step(act).reward == r0);
  }
}

TEST_CASE("the gait meter measures a standing and a fallen torso", "[env][gait]") {
  const sim::Model model = sim::compile(morph::read_morphology(kAntWalker), sim::SimParams{});
  env::EnvParams p;
  p.reset_noise = 0;
  env::WalkerEnv env(model, p);
  Stream rng(1, Purpose::kEnvReset);
  env.Reset(rng);
  env::GaitMeter meter;
  meter.start_episode(env);
  CHECK(std::isnan(meter.measures().torso_height));  // before any step: no steps to average
  CHECK(std::isnan(meter.measures().upright));
  CHECK(meter.measures().falls == 0);
  const std::vector<float> still(env.act_dim(), 0.0f);
  double height_sum = 0;
  for (int t = 0; t < 100; ++t) {
    meter.step(env, env.Step(still));
    height_sum += env.world().root_height();
  }
  const env::GaitMeasures m = meter.measures();
  // The AntWalker at rest stands on its legs: torso about 0.7 m up, never touching, upright.
  CHECK(m.torso_height == height_sum / 100);
  CHECK(m.torso_height > 0.6);
  CHECK(m.torso_contact == 0);
  CHECK(m.upright == 1);
  CHECK(m.falls == 0);
  CHECK(m.terminations == 0);
}

TEST_CASE("a fall is counted once per upright to not-upright transition", "[env][gait]") {
  const sim::Model model = sim::compile(morph::read_morphology(kAntWalker), sim::SimParams{});
  env::EnvParams p;
  p.healthy_angle_range = ValueRange{-0.02f, 0.02f};  // a strict upright rule, so the body "falls" soon
  env::WalkerEnv env(model, p);
  Stream rng(5, Purpose::kEnvReset);
  env.Reset(rng);
  env::GaitMeter meter;
  meter.start_episode(env);
  const std::vector<float> push(env.act_dim(), 1.0f);
  int transitions = 0, upright_steps = 0;
  bool was = env.upright();
  for (int t = 0; t < 400; ++t) {
    meter.step(env, env.Step(push));
    const bool now = env.upright();
    transitions += was && !now;
    upright_steps += now;
    was = now;
  }
  const env::GaitMeasures m = meter.measures();
  CHECK(transitions >= 1);
  CHECK(m.falls == transitions);
  CHECK(m.upright == static_cast<double>(upright_steps) / 400);
  CHECK(m.upright < 1);
}
