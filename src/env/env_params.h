#pragma once
// Task settings: config section [env]. Defaults follow the thesis (chapter 2.2.1).
#include <concepts>
#include <string>
#include <type_traits>

#include "core/config_field.h"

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
};

// The keys of [env], in file order (core/config_field.h). `reward` came after configs were
// published: it is written only when it is not the default.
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
}

// Throws InputError naming the config key of the first value out of range.
void validate(const EnvParams& p);

}  // namespace erl2d::env
