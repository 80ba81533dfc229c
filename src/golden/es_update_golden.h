#pragma once
// Layer golden "es_update": EsLearner (src/rl/es_learner.h) with the default [es] params (2
// antithetic pairs and the mean's rollout per iteration) on fixed synthetic rollouts
// (observations and rewards from a kTest stream, 64 steps each, obs 6, act 2), two iterations in
// a row: per rollout its return and first action, per update the gradient norm and the learner
// hash, and a few parameters after each update.
#include "golden/table.h"

namespace erl2d::golden {

GoldenFile make_es_update_golden();

}  // namespace erl2d::golden
