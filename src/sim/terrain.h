#pragma once
// The ground of a world, from SimParams' terrain definition. Kept apart from the world so a new
// terrain is this file and one ConfigNames entry (sim_params.h), and the robot's construction
// never changes with it.
#include "sim/sim_params.h"

class b2World;

namespace erl2d::sim {

// Creates the static ground body of `p.terrain` in `world`, with p.ground_friction.
void build_terrain(b2World& world, const SimParams& p);

}  // namespace erl2d::sim
