#include <catch2/catch.hpp>

#include <thread>

#include "env/walker_env.h"
#include "exp/scripted_run.h"
#include "morph/mjcf_reader.h"
#include "sim/model.h"
#include "sim/world.h"
#include "support/bodies.h"

using namespace erl2d;

namespace {
using erl2d::test::kAntWalker;

sim::Model ant_model() { return sim::compile(morph::read_morphology(kAntWalker), sim::SimParams{}); }
}  // namespace

TEST_CASE("the baseline stands on its four feet", "[sim][world]") {
  const sim::Model model = ant_model();
  sim::World w(model);
  for (int t = 0; t < 600; ++t) w.step();  // 10 s with motors holding still
  INFO("torso height after 10 s: " << w.root_height() << " m, x " << w.root_x());
  CHECK(w.root_height() > 0.5f);
  CHECK(std::abs(w.root_x()) < 0.05f);
  CHECK(w.ground_contacts() >= 4);
  for (int j = 0; j < 8; ++j) CHECK(std::abs(w.joint_angle(j)) < 0.2f);
}

TEST_CASE("a motor drives its joint at the target speed within its limits", "[sim][world]") {
  const sim::Model model = ant_model();
  sim::World w(model);
  for (int t = 0; t < 60; ++t) w.step();
  w.set_motor_speed(0, 0.5f);
  const float before = w.joint_angle(0);
  for (int t = 0; t < 30; ++t) w.step();  // 0.5 s at 0.5 rad/s
  CHECK(w.joint_angle(0) - before == Approx(0.25f).margin(0.05f));
  CHECK(std::abs(w.motor_torque(0)) <= model.motors[0].max_torque * 1.0001f);
  w.set_motor_speed(0, 3.0f);
  for (int t = 0; t < 120; ++t) w.step();
  CHECK(w.joint_angle(0) <= model.joints[0].upper + 0.05f);
}

TEST_CASE("a scripted sine gait moves the baseline forward", "[sim][world]") {
  const sim::Model model = ant_model();
  env::WalkerEnv env(model, env::EnvParams{});
  const exp::ScriptedResult sine = exp::run_scripted(env, exp::ScriptedActions::kSine, 1, 3000);
  const exp::ScriptedResult zero = exp::run_scripted(env, exp::ScriptedActions::kZero, 1, 3000);
  INFO("sine final x " << sine.final_x << ", zero final x " << zero.final_x);
  CHECK(sine.final_x > 10.0f);  // measured 22.33 m (seed 1)
  CHECK(std::abs(zero.final_x) < 0.2f);
}

TEST_CASE("repeated runs and concurrent threads give identical trajectories", "[sim][world][determinism]") {
  const sim::Model model = ant_model();
  auto run = [&](std::uint64_t seed) {
    env::WalkerEnv env(model, env::EnvParams{});
    return exp::run_scripted(env, exp::ScriptedActions::kRandom, seed, 1000);
  };
  const exp::ScriptedResult a = run(7), b = run(7), c = run(8);
  CHECK(a.hash == b.hash);
  CHECK(a.final_x == b.final_x);
  CHECK(a.hash != c.hash);
  exp::ScriptedResult t1, t2;
  std::thread th1([&] { t1 = run(7); }), th2([&] { t2 = run(7); });
  th1.join();
  th2.join();
  CHECK(t1.hash == a.hash);
  CHECK(t2.hash == a.hash);
}
