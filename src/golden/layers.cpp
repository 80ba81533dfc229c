#include "golden/layers.h"

#include <filesystem>

#include "core/error.h"
#include "golden/build_stamp.h"
#include "golden/det_math_golden.h"
#include "golden/golden_text.h"
#include "golden/physics_golden.h"
#include "golden/es_update_golden.h"
#include "golden/ppo_update_golden.h"
#include "golden/rng_golden.h"
#include "golden/train_golden.h"

namespace erl2d::golden {

const std::vector<Layer>& layers() {
  static const std::vector<Layer> l = {
      {"det_math", "det:: functions on a grid of inputs, float and double",
       [](const std::string&) { return make_det_math_golden(); }},
      {"rng", "Philox streams: words, uniform, normal, below, split", [](const std::string&) { return make_rng_golden(); }},
      {"physics", "antwalker under random (seed 7) and sine actions, 3000 steps", make_physics_golden},
      {"terrain-slope", "the physics scripts on a 5 degree slope",
       [](const std::string& root) { return make_terrain_golden(root, sim::Terrain::kSlope); }},
      {"terrain-steps", "the physics scripts on 5 cm steps every metre",
       [](const std::string& root) { return make_terrain_golden(root, sim::Terrain::kSteps); }},
      {"terrain-rough", "the physics scripts on rough ground (amplitude 5 cm, wavelength 1 m)",
       [](const std::string& root) { return make_terrain_golden(root, sim::Terrain::kRough); }},
      {"ppo_update", "two PPO updates on a fixed synthetic batch", [](const std::string&) { return make_ppo_update_golden(); }},
      {"train", "erl2d train antwalker --episodes 3 --seed 1", make_train_golden},
      {"es_update", "two OpenAI-ES iterations on fixed synthetic rollouts", [](const std::string&) { return make_es_update_golden(); }},
  };
  return l;
}

const Layer& find_layer(const std::string& name) {
  std::string names;
  for (const Layer& l : layers()) {
    if (name == l.name) return l;
    names += (names.empty() ? "" : ", ") + std::string(l.name);
  }
  throw InputError("no layer golden '" + name + "' (there are " + names + ")");
}

std::string layer_file(const std::string& golden_dir, const Layer& layer) {
  return (std::filesystem::path(golden_dir) / (std::string(layer.name) + ".csv")).string();
}

LayerCheck check_layer(const Layer& layer, const std::string& root, const std::string& golden_dir) {
  LayerCheck c;
  c.file = layer_file(golden_dir, layer);
  const GoldenFile now = layer.make(root);
  const GoldenFile golden = read_golden(c.file, now);
  c.notes = meta_notes(golden, now, c.file);
  c.divergence = first_divergence(golden, now);
  return c;
}

}  // namespace erl2d::golden
