#pragma once
// Layer golden "ppo_update": PpoLearner (src/rl/ppo_learner.h) with the default [ppo] params on a
// fixed synthetic batch (observations and rewards from a kTest stream, 256 steps, obs 6, act 2),
// two updates in a row: the update statistics (losses, KL, clip fraction, gradient norm), the
// learner hash, the first sampled actions and a few parameters after each update.
#include "golden/table.h"

namespace erl2d::golden {

GoldenFile make_ppo_update_golden();

}  // namespace erl2d::golden
