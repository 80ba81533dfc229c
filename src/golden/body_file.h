#pragma once
// The baseline body the layer goldens simulate, compiled under the default config.
#include <memory>
#include <string>

#include "exp/config.h"
#include "morph/morphology.h"
#include "sim/model.h"

namespace erl2d::golden {

// The body file the layer goldens use, relative to the source tree.
inline constexpr const char* kBaselineBody = "morphologies/antwalker.xml";

struct GoldenBody {
  exp::Config config;            // defaults: layer goldens pin the default config (its hash is recorded)
  morph::Morphology morphology;  // morphologies/antwalker.xml
  sim::Model model;              // compiled with config.sim
};

// Reads ROOT/morphologies/antwalker.xml (ROOT: the source tree); InputError when it is missing.
std::unique_ptr<GoldenBody> load_baseline(const std::string& root);

}  // namespace erl2d::golden
