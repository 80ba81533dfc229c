#pragma once
// What most subcommands start with: a config (defaults or --config FILE) and a compiled body.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "exp/config.h"
#include "morph/morphology.h"
#include "sim/model.h"

namespace erl2d::cli {

struct LoadedBody {
  exp::Config config;
  morph::Morphology morphology;
  sim::Model model;
  std::vector<std::string> warnings;  // attributes read but not modelled (see docs/morphology-format.md)
};

// Throws InputError (file and line) for a bad config or morphology. `terrain_seed` keys a rough
// terrain (sim/terrain.h): simulate and train pass their --seed, as a trial passes its seed.
std::unique_ptr<LoadedBody> load_body(const std::string& morph_path, const std::string& config_path,
                                      std::uint64_t terrain_seed = 0);

// Adds the --config option shared by the subcommands that simulate.
void add_config_option(CLI::App& sub, std::string& config_path);

}  // namespace erl2d::cli
