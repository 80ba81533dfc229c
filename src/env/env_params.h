#pragma once
// Task settings: config section [env]. Defaults follow the thesis (chapter 2.2.1).
#include <concepts>
#include <string>
#include <type_traits>

#include "core/config_field.h"
#include "core/value_range.h"

namespace erl2d::env {

struct EnvParams {
  int episode_steps = 3000;     // steps per episode, then truncation (env.episode_steps)
  float torque_cost = 1e-6f;    // weight of |u|^2 in the reward, per (N m)^2 (env.torque_cost)
  float velocity_weight = 1.0f; // weight of the torso x velocity in the reward (env.velocity_weight)
  float height_weight = 1.0f;   // weight of the torso height in the reward (env.height_weight)
  float reset_noise = 0.1f;     // initial link angular velocities ~ U(-n, n), rad/s (env.reset_noise)
  bool observe_torso = false;   // append torso [height, sin a, cos a, vx, vz, omega] to O_t (env.observe_torso);
                                // off = the thesis observation exactly
  std::string reward = "forward-velocity";  // reward by name (env.reward; env/reward_registry.h);
                                            // the default is the thesis' r_t = v_x - c |u|^2 + p_z
  // Health rules as Gymnasium's Hopper and Walker2d have them (docs/ppo.md, "Health rules"). The
  // torso is healthy after a step when every bounded range below holds; the defaults bound
  // nothing, the thesis' task: no episode ends early and nothing is added to the reward.
  bool terminate_when_unhealthy = false;  // an unhealthy step ends the episode, terminated (env.terminate_when_unhealthy)
  ValueRange healthy_z_range;      // torso height above the ground under it, m; Hopper [0.7, inf] (env.healthy_z_range)
  ValueRange healthy_angle_range;  // torso tilt from its start pose, rad; Hopper [-0.2, 0.2] (env.healthy_angle_range)
  ValueRange healthy_state_range;  // every state coordinate: tilt, joint angles, torso vx, vz, omega,
                                   // joint speeds (m, rad, m/s, rad/s); Hopper [-100, 100] (env.healthy_state_range)
  float healthy_reward = 0.0f;     // added to r_t on every step that ends healthy; Gymnasium 1 (env.healthy_reward)

  // Whether any healthy range is bounded: a health rule exists.
  bool has_health_rule() const {
    return !healthy_z_range.unbounded() || !healthy_angle_range.unbounded() || !healthy_state_range.unbounded();
  }
};

// The keys of [env], in file order (core/config_field.h). `reward` came after configs were
// published: it is written only when it is not the default, and so are the health rule's keys after it.
template <class P, class V>
  requires std::same_as<std::remove_const_t<P>, EnvParams>
void visit_fields(P& p, V&& v) {
  v(FieldInfo{"episode_steps", "steps"}, p.episode_steps);
  v(FieldInfo{"torque_cost", "1/(N m)^2"}, p.torque_cost);
  v(FieldInfo{"velocity_weight"}, p.velocity_weight);
  v(FieldInfo{"height_weight"}, p.height_weight);
  v(FieldInfo{"reset_noise", "rad/s"}, p.reset_noise);
  v(FieldInfo{"observe_torso"}, p.observe_torso);
  v(FieldInfo{"reward", "", true}, p.reward);
  v(FieldInfo{"terminate_when_unhealthy", "", true}, p.terminate_when_unhealthy);
  v(FieldInfo{"healthy_z_range", "m", true}, p.healthy_z_range);
  v(FieldInfo{"healthy_angle_range", "rad", true}, p.healthy_angle_range);
  v(FieldInfo{"healthy_state_range", "", true}, p.healthy_state_range);
  v(FieldInfo{"healthy_reward", "", true}, p.healthy_reward);
}

// Throws InputError naming the config key of the first value out of range.
void validate(const EnvParams& p);

}  // namespace erl2d::env
