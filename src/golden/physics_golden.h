#pragma once
// Layer golden "physics": morphologies/antwalker.xml under scripted actions (random seed 7 and
// the sine gait seed 1, 3000 steps, default config): the torso's x, height and angle, four hinge
// angles and the return so far at step 1 and every 100th step, and each run's final x, return
// and trajectory hash (the hash `erl2d simulate` prints).
#include <string>

#include "golden/table.h"
#include "sim/sim_params.h"

namespace erl2d::golden {

// ROOT: the source tree (it holds morphologies/).
GoldenFile make_physics_golden(const std::string& root);

// Layer goldens "terrain-slope", "terrain-steps", "terrain-rough": the same scripts on that
// terrain with its default parameters (golden/terrain-NAME.csv). The torso's z is its world y;
// the return's height term is above the ground under it. Rough ground is keyed by each
// script's seed (7 and 1), as `erl2d simulate --seed S` keys it.
GoldenFile make_terrain_golden(const std::string& root, sim::Terrain terrain);

}  // namespace erl2d::golden
