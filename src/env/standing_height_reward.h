#pragma once
// The thesis' reward with the height term measured in the robot's own standing height,
// registered as "standing-height":
//   r_t = velocity_weight * v_x - torque_cost * |u_t|^2 + height_weight * p_z / h_stand
// v_x, u_t and p_z as in forward-velocity (env/forward_velocity_reward.h); h_stand the torso's
// height when the body's start pose rests on level ground (sim::Model::stand_height, from
// morph/standing_height.h), computed once per compiled body. A body standing at its start pose
// earns height_weight per step from the height term, whatever its size: 1.21 m for Gymnasium's
// Hopper and 0.75 m for the AntWalker both count as 1, so the comparison of the thesis runs on
// any robot with the same balance between walking and standing.
#include <memory>

#include "env/reward.h"

namespace erl2d::env {

// h_stand is floored at this, m: a body whose every geom lies above its torso's origin (height
// <= 0, never a starting body of configs/ or a mutant of one) gets a finite reward.
inline constexpr float kMinStandHeight = 0.01f;

std::unique_ptr<Reward> make_standing_height_reward();

}  // namespace erl2d::env
