#pragma once
// |u_t|^2, the torque cost's sum: every motor's torque squared, summed in actuator order in float.
// The built-in rewards share it; the order and precision are part of every golden's bits.
#include "sim/world.h"

namespace erl2d::env {

// Sum over motors m = 0, 1, ... of world.motor_torque(m)^2, (N m)^2, accumulated in float.
inline float squared_torque(const sim::World& world) {
  const int motors = static_cast<int>(world.model().motors.size());
  float torque2 = 0.0f;
  for (int m = 0; m < motors; ++m) {
    const float u = world.motor_torque(m);
    torque2 += u * u;
  }
  return torque2;
}

}  // namespace erl2d::env
