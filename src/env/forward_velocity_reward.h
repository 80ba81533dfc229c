#pragma once
// The thesis' reward, registered as "forward-velocity" (the default of env.reward):
//   r_t = velocity_weight * v_x - torque_cost * |u_t|^2 + height_weight * p_z
// v_x the torso's centre-of-mass x velocity (m/s), u_t the motor torques applied in the step
// (N m, summed as squares in motor order), p_z the torso origin's height (m).
#include <memory>

#include "env/reward.h"

namespace erl2d::env {

std::unique_ptr<Reward> make_forward_velocity_reward();

}  // namespace erl2d::env
