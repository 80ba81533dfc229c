#include "exp/env_benchmark.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace erl2d::exp {

EnvBenchmark benchmark_env(const sim::Model& model, const env::EnvParams& params, int steps, int repetitions) {
  using Clock = std::chrono::steady_clock;
  env::WalkerEnv env(model, params);
  const int na = env.act_dim();
  std::vector<float> actions(static_cast<std::size_t>(steps) * na);
  Stream rng(1, Purpose::kSimActions);
  for (float& a : actions) a = static_cast<float>(rng.uniform(-1.0, 1.0));
  const float max_speed = model.params.max_motor_speed;
  const sim::SimParams& p = model.params;

  EnvBenchmark b;
  b.steps = steps;
  b.repetitions = repetitions;
  double best_raw = 1e300, best_env = 1e300;
  for (int rep = 0; rep < repetitions; ++rep) {
    {
      Stream reset(1, Purpose::kEnvReset, {0});
      env.Reset(reset);
      b2World& w = env.world().box2d();
      const auto t0 = Clock::now();
      for (int t = 0; t < steps; ++t) {
        const float* a = &actions[static_cast<std::size_t>(t) * na];
        for (int m = 0; m < na; ++m) env.world().set_motor_speed(m, a[m] * max_speed);
        w.Step(p.dt, p.velocity_iterations, p.position_iterations);
      }
      best_raw = std::min(best_raw, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    {
      Stream reset(1, Purpose::kEnvReset, {0});
      env.Reset(reset);
      const auto t0 = Clock::now();
      for (int t = 0; t < steps; ++t)
        env.Step(std::span<const float>(&actions[static_cast<std::size_t>(t) * na], na));
      best_env = std::min(best_env, std::chrono::duration<double>(Clock::now() - t0).count());
      b.ground_contacts = env.world().ground_contacts();
    }
  }
  b.raw_step_us = best_raw / steps * 1e6;
  b.env_step_us = best_env / steps * 1e6;
  b.env_to_raw_ratio = b.env_step_us / b.raw_step_us;
  return b;
}

}  // namespace erl2d::exp
