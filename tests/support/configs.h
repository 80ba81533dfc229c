#pragma once
// The shipped configs the tests run.
#include <string>

#include "exp/config.h"

namespace erl2d::test {

// configs/smoke.toml: the smallest real run (a few individuals, generations and episodes).
inline const std::string kSmokeConfig = ERL2D_SOURCE_DIR "/configs/smoke.toml";

inline exp::Config smoke_config() { return exp::load_config(kSmokeConfig); }

}  // namespace erl2d::test
