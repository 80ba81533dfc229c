#include "cli/body_loading.h"

#include <CLI/CLI.hpp>

#include "morph/mjcf_reader.h"

namespace erl2d::cli {

std::unique_ptr<LoadedBody> load_body(const std::string& morph_path, const std::string& config_path,
                                      std::uint64_t terrain_seed) {
  auto b = std::make_unique<LoadedBody>();
  if (!config_path.empty()) b->config = exp::load_config(config_path);
  b->morphology = morph::read_morphology(morph_path, b->config.morph, &b->warnings);
  b->model = sim::compile(b->morphology, b->config.sim, terrain_seed);
  return b;
}

void add_config_option(CLI::App& sub, std::string& config_path) {
  sub.add_option("--config", config_path, "TOML config file ([sim], [env], [morph]); defaults when omitted");
}

}  // namespace erl2d::cli
