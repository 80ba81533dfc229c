#pragma once
// The locomotion task of the thesis on any compiled morphology (EnvPool style: specs, Reset,
// Step; the RNG is passed in).
//
//   observation O_t = [q (joint angles, rad), dq/dt (rad/s), A_{t-1} (previous action)]
//                     and, with env.observe_torso, [height, sin angle, cos angle, vx, vz, omega]
//   action      a_i in [-1, 1] per motor (clipped), target speed a_i * sim.max_motor_speed
//   reward      r_t = v_x - torque_cost * |u_t|^2 + p_z   (weights configurable; env.reward picks another)
//   episode     env.episode_steps steps (time-limit truncation); with env.terminate_when_unhealthy,
//               it ends early (terminated) on the first step after which the torso is unhealthy
//   healthy     every bounded env.healthy_*_range holds after the step (Gymnasium's rule): torso
//               height above the ground, tilt from the start pose, every state coordinate;
//               env.healthy_reward is added to r_t on each healthy step
//   fitness     torso x at the end of the episode
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/rng.h"
#include "env/env_params.h"
#include "env/reward.h"
#include "sim/model.h"
#include "sim/world.h"

namespace erl2d::env {

struct StepResult {
  float reward = 0;         // r_t
  bool truncated = false;   // true on the step that reaches env.episode_steps (the time limit)
  bool terminated = false;  // true when the health rule ends the episode here (env.terminate_when_unhealthy)
  bool healthy = true;      // the torso is healthy after this step (always, without a health rule)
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
  // Torso angle minus its angle at the reset (the start pose), rad, counter-clockwise; not wrapped.
  float torso_tilt() const;
  // Whether the torso is upright now: its tilt inside env.healthy_angle_range when that is
  // bounded, else within 45 degrees of the start pose (the gait measures' rule).
  bool upright() const;
  const sim::World& world() const { return *world_; }
  sim::World& world() { return *world_; }
  const sim::Model& model() const { return model_; }
  const EnvParams& params() const { return params_; }

 private:
  void observe();
  bool healthy() const;  // the health rule after the last step
  const sim::Model& model_;
  EnvParams params_;
  std::unique_ptr<const Reward> reward_;  // made from params_.reward
  int act_dim_, obs_dim_;
  std::unique_ptr<sim::World> world_;
  std::vector<float> obs_;
  std::vector<float> prev_action_;
  int steps_ = 0;
  float start_angle_ = 0;  // the torso's angle at the reset
};

// What each entry of the observation and action vectors is, named by the body (the order
// WalkerEnv writes them): "q <hinge>", "dq <hinge>", "last action <motor>", then with
// env.observe_torso "torso height", "torso sin", "torso cos", "torso vx", "torso vz",
// "torso omega"; an action is "<motor>". A motor is named by its hinge ("on <hinge>", a second
// one on the same hinge "on <hinge> #2"), so it stays the same motor when its gear changes.
// Lamarckian inheritance moves weights by these names (exp/inheritance.h).
struct SignalNames {
  std::vector<std::string> observation;  // obs_dim names
  std::vector<std::string> action;       // act_dim names
};
SignalNames signal_names(const sim::Model& model, const EnvParams& params);

}  // namespace erl2d::env
