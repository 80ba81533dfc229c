#include "golden/body_file.h"

#include <filesystem>

#include "morph/mjcf_reader.h"

namespace erl2d::golden {

std::unique_ptr<GoldenBody> load_baseline(const std::string& root) {
  auto b = std::make_unique<GoldenBody>();
  b->morphology = morph::read_morphology((std::filesystem::path(root) / kBaselineBody).string(), b->config.morph);
  b->model = sim::compile(b->morphology, b->config.sim);
  return b;
}

}  // namespace erl2d::golden
