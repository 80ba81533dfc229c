#pragma once
// The locomotion task of the thesis on any compiled morphology (EnvPool style: specs, Reset,
// Step; the RNG is passed in).
//
//   observation O_t = [q (joint angles, rad), dq/dt (rad/s), A_{t-1} (previous action)]
//                     and, with env.observe_torso, [height, sin angle, cos angle, vx, vz, omega]
//   action      a_i in [-1, 1] per motor (clipped), target speed a_i * sim.max_motor_speed
//   reward      r_t = v_x - torque_cost * |u_t|^2 + p_z   (weights configurable; env.reward picks another)
//   episode     env.episode_steps steps, never terminated early (time-limit truncation)
//   fitness     torso x at the end of the episode
#include <memory>
#include <span>
#include <vector>

#include "core/rng.h"
#include "env/env_params.h"
#include "env/reward.h"
#include "sim/model.h"
#include "sim/world.h"

namespace erl2d::env {

struct StepResult {
  float reward = 0;        // r_t
  bool truncated = false;  // true on the last step of the episode
};

class WalkerEnv {
 public:
  WalkerEnv(const sim::Model& model, const EnvParams& params);

  int obs_dim() const { return obs_dim_; }   // 2 * hinges + motors (+ 6 with env.observe_torso)
  int act_dim() const { return act_dim_; }   // motors

  // Rebuilds the world at rest, applies reset noise from `rng`, returns the first observation.
  std::span<const float> Reset(Stream& rng);
  // Applies `action` (act_dim values), steps the physics once, updates the observation.
  StepResult Step(std::span<const float> action);

  std::span<const float> observation() const { return obs_; }
  int steps() const { return steps_; }
  float fitness() const { return world_->root_x(); }   // torso x, m
  const sim::World& world() const { return *world_; }
  sim::World& world() { return *world_; }
  const sim::Model& model() const { return model_; }

 private:
  void observe();
  const sim::Model& model_;
  EnvParams params_;
  std::unique_ptr<const Reward> reward_;  // made from params_.reward
  int act_dim_, obs_dim_;
  std::unique_ptr<sim::World> world_;
  std::vector<float> obs_;
  std::vector<float> prev_action_;
  int steps_ = 0;
};

}  // namespace erl2d::env
