#include "exp/experiment_params.h"

#include <filesystem>

#include "core/error.h"

namespace erl2d::exp {
namespace {

std::string resolve(const std::string& base, const std::string& p) {
  const std::filesystem::path path(p);
  if (path.is_absolute() || base.empty()) return path.lexically_normal().string();
  return (std::filesystem::path(base) / path).lexically_normal().string();
}

}  // namespace

std::string ExperimentParams::morphology_path() const { return resolve(base_dir, morphology); }
std::string ExperimentParams::seeds_path() const { return resolve(base_dir, seeds); }

void validate(const ExperimentParams& p) {
  require_config(p.generations >= 1 && p.generations <= 100000, "experiment.generations", "must be in [1, 100000]; thesis 50");
  require_config(p.population >= 1 && p.population <= 10000, "experiment.population", "must be in [1, 10000]; thesis 10");
  require_config(p.episodes_per_generation >= 1 && p.episodes_per_generation <= 100000,
                 "experiment.episodes_per_generation", "must be in [1, 100000]; thesis 10");
  require_config(p.controllers_per_body >= 1 && p.controllers_per_body <= 16, "experiment.controllers_per_body",
                 "must be in [1, 16]; 1 (the default) is the thesis' one controller per body");
  require_config(p.inheritance == Inheritance::kDarwinian || p.method == Method::kErl, "experiment.inheritance",
                 "\"lamarckian\" needs experiment.method = \"erl\" (an rl-only trial makes no mutants)");
  require_config(p.design_learning == DesignLearning::kNone || p.episodes_per_generation >= 2,
                 "experiment.design_learning", "needs experiment.episodes_per_generation >= 2 (an evaluation's last "
                 "episode runs on the learned mean body and teaches nothing; the others sample bodies)");
  require_config(!p.morphology.empty(), "experiment.morphology", "must name a morphology file");
  require_config(!p.seeds.empty(), "experiment.seeds", "must name a seed list file");
}

}  // namespace erl2d::exp
