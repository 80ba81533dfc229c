#pragma once
// Layer golden "train": what `erl2d train morphologies/antwalker.xml --episodes 3 --seed 1`
// computes (default config, 3000-step episodes): per episode the return, final x, learner hash
// and the update's statistics, and the final learner hash.
#include <string>

#include "golden/table.h"

namespace erl2d::golden {

// ROOT: the source tree (it holds morphologies/).
GoldenFile make_train_golden(const std::string& root);

}  // namespace erl2d::golden
