#pragma once
// The ground of a world, from SimParams' terrain definition. Kept apart from the world so a new
// terrain is this file and one ConfigNames entry (sim_params.h), and the robot's construction
// never changes with it.
//
// A terrain is a profile: a polyline of ground vertices in increasing x (non-decreasing for the
// risers of steps) from -ground_half_length to ground_half_length, computed once when a model is
// compiled (Model::ground) so that the world, the height term of the reward and the pictures
// all use the same vertices.
//   flat   two vertices at height 0: the world builds the two-sided edge it always built.
//   slope  level at 0 until terrain_start, then a straight rise at slope_angle degrees over
//          terrain_length, then level.
//   steps  level until terrain_start + step_spacing, then a vertical riser of step_height every
//          step_spacing while within terrain_length, then level.
//   rough  knots every rough_wavelength / 2 from terrain_start over terrain_length, the first at
//          height 0, the others uniform in [-rough_amplitude, rough_amplitude] from the stream
//          Stream(terrain_seed, Purpose::kTerrain) (the trial's seed: one ground per trial, the
//          same for every individual and episode, on every machine), joined by smoothstep
//          (3t^2 - 2t^3) curves sampled every rough_wavelength / 4; then level.
// Non-flat grounds are one Box2D chain (one-sided, normal up, smooth over its vertices).
#include <cstdint>
#include <string>
#include <vector>

#include "sim/sim_params.h"

class b2World;

namespace erl2d::sim {

struct Ground {
  Terrain terrain = Terrain::kFlat;
  std::vector<float> x, y;  // vertices, m, in increasing x (equal x at a riser)

  // Ground height under x, m (0 on flat; the profile's height, linear between vertices; at a
  // riser the height after it; the end heights beyond the ends).
  float height_at(float x) const;
};

// The most vertices a ground may have (sim.terrain_length over the feature size).
inline constexpr int kMaxGroundVertices = 100000;

// The profile of `p.terrain`; `terrain_seed` keys rough terrain's stream (ignored otherwise).
// p must be valid (validate(p)).
Ground make_ground(const SimParams& p, std::uint64_t terrain_seed);

// Creates the static ground body of `ground` in `world`, with p.ground_friction.
void build_terrain(b2World& world, const SimParams& p, const Ground& ground);

// One line naming the terrain and its parameters, as the manifest and pictures give it:
// "flat", "slope 5 deg from x = 1 m over 100 m", ...
std::string describe_terrain(const SimParams& p);

}  // namespace erl2d::sim
