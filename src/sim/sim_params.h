#pragma once
// Physics settings: config section [sim]. Defaults are the thesis-scale settings.
#include <concepts>
#include <type_traits>

#include "core/config_field.h"

namespace erl2d::sim {

// The ground the bodies walk on (sim.terrain), built by sim/terrain.cpp.
// Every terrain but flat is level at height 0 behind x = terrain_start (where the bodies start),
// shaped over [terrain_start, terrain_start + terrain_length], and level again after it.
enum class Terrain {
  kFlat,   // "flat": a two-sided edge at height 0 over x in [-ground_half_length, ground_half_length]
  kSlope,  // "slope": rises (falls, for a negative angle) at slope_angle degrees
  kSteps,  // "steps": a step of step_height every step_spacing
  kRough,  // "rough": a smooth random profile (rough_amplitude, rough_wavelength) from the trial's seed
};

}  // namespace erl2d::sim

template <>
struct erl2d::ConfigNames<erl2d::sim::Terrain> {
  static constexpr std::array<std::pair<sim::Terrain, const char*>, 4> values{{{sim::Terrain::kFlat, "flat"},
                                                                               {sim::Terrain::kSlope, "slope"},
                                                                               {sim::Terrain::kSteps, "steps"},
                                                                               {sim::Terrain::kRough, "rough"}}};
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
  // The shape of a non-flat terrain (ignored by flat). Added after configs were published: a
  // resolved config states each only when it differs from its default.
  float terrain_start = 1.0f;       // level ground behind this x, m (sim.terrain_start)
  float terrain_length = 100.0f;    // length of the shaped part, m; level after it (sim.terrain_length)
  float slope_angle = 5.0f;         // degrees, positive uphill (sim.slope_angle)
  float step_height = 0.05f;        // m per step, negative for steps down (sim.step_height)
  float step_spacing = 1.0f;        // m between steps (sim.step_spacing)
  float rough_amplitude = 0.05f;    // m: knot heights are uniform in [-a, a] (sim.rough_amplitude)
  float rough_wavelength = 1.0f;    // m: knots every half wavelength (sim.rough_wavelength)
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
  v(FieldInfo{"terrain_start", "m", true}, p.terrain_start);
  v(FieldInfo{"terrain_length", "m", true}, p.terrain_length);
  v(FieldInfo{"slope_angle", "deg", true}, p.slope_angle);
  v(FieldInfo{"step_height", "m", true}, p.step_height);
  v(FieldInfo{"step_spacing", "m", true}, p.step_spacing);
  v(FieldInfo{"rough_amplitude", "m", true}, p.rough_amplitude);
  v(FieldInfo{"rough_wavelength", "m", true}, p.rough_wavelength);
}

// Throws InputError naming the config key of the first value out of range.
void validate(const SimParams& p);

}  // namespace erl2d::sim
