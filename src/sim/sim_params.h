#pragma once
// Physics settings: config section [sim]. Defaults are the thesis-scale settings.

namespace erl2d::sim {

struct SimParams {
  float dt = 1.0f / 60.0f;          // physics step, s (config sim.dt); 3000 steps = 50 s
  int velocity_iterations = 8;      // Box2D velocity solver iterations (sim.velocity_iterations)
  int position_iterations = 3;      // Box2D position solver iterations (sim.position_iterations)
  float gravity = -9.81f;           // acceleration along z, m/s^2 (sim.gravity)
  float planar_depth = 0.05f;       // m: 2D mass = MJCF density (kg/m^3) * area * depth (sim.planar_depth)
  float ground_friction = 1.0f;     // friction of the ground; Box2D mixes sqrt(a*b) (sim.ground_friction)
  float ground_half_length = 5000;  // ground spans x in [-L, L], m (sim.ground_half_length)
  float max_motor_speed = 6.0f;     // joint speed at action 1.0, rad/s (sim.max_motor_speed)
};

// Throws InputError naming the config key of the first value out of range.
void validate(const SimParams& p);

}  // namespace erl2d::sim
