#pragma once
// The reward interface: r_t from the world's state after a physics step.
//
// Rewards are looked up by name (env/reward_registry.h, config key env.reward); see
// docs/course/extending.md for how to add one. A reward reads the world and the task's
// weights and returns a float; it must not change the world.
#include <string_view>

#include "env/env_params.h"
#include "sim/world.h"

namespace erl2d::env {

class Reward {
 public:
  virtual ~Reward() = default;
  // The name it is registered under (the value of env.reward).
  virtual std::string_view name() const = 0;
  // r_t after the step that just ran. Deterministic: only + - * / and core/det_math.h.
  virtual float reward(const sim::World& world, const EnvParams& params) const = 0;
};

}  // namespace erl2d::env
