#pragma once
// Physics settings: config section [sim]. Defaults are the thesis-scale settings.
#include <concepts>
#include <type_traits>

#include "core/config_field.h"

namespace erl2d::sim {

// The ground the bodies walk on (sim.terrain), built by sim/terrain.cpp.
enum class Terrain {
  kFlat,  // "flat": a two-sided edge at height 0 over x in [-ground_half_length, ground_half_length]
};

}  // namespace erl2d::sim

template <>
struct erl2d::ConfigNames<erl2d::sim::Terrain> {
  static constexpr std::array<std::pair<sim::Terrain, const char*>, 1> values{{{sim::Terrain::kFlat, "flat"}}};
};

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
  Terrain terrain = Terrain::kFlat; // the ground (sim.terrain); flat is the thesis' ground
};

// The keys of [sim], in file order (core/config_field.h).
template <class P, class V>
  requires std::same_as<std::remove_const_t<P>, SimParams>
void visit_fields(P& p, V&& v) {
  v(FieldInfo{"dt", "s"}, p.dt);
  v(FieldInfo{"velocity_iterations"}, p.velocity_iterations);
  v(FieldInfo{"position_iterations"}, p.position_iterations);
  v(FieldInfo{"gravity", "m/s^2"}, p.gravity);
  v(FieldInfo{"planar_depth", "m"}, p.planar_depth);
  v(FieldInfo{"ground_friction"}, p.ground_friction);
  v(FieldInfo{"ground_half_length", "m"}, p.ground_half_length);
  v(FieldInfo{"max_motor_speed", "rad/s"}, p.max_motor_speed);
  v(FieldInfo{"terrain", "", true}, p.terrain);  // came after published configs: written when not flat
}

// Throws InputError naming the config key of the first value out of range.
void validate(const SimParams& p);

}  // namespace erl2d::sim
