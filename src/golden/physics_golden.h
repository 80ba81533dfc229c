#pragma once
// Layer golden "physics": morphologies/antwalker.xml under scripted actions (random seed 7 and
// the sine gait seed 1, 3000 steps, default config): the torso's x, height and angle, four hinge
// angles and the return so far at step 1 and every 100th step, and each run's final x, return
// and trajectory hash (the hash `erl2d simulate` prints).
#include <string>

#include "golden/table.h"

namespace erl2d::golden {

// ROOT: the source tree (it holds morphologies/).
GoldenFile make_physics_golden(const std::string& root);

}  // namespace erl2d::golden
