#include "cli/train_output.h"

#include <fmt/format.h>

#include <filesystem>

#include "core/error.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "io/policy_file.h"

namespace erl2d::cli {

void require_fixed_body(const LoadedBody& body, const std::string& config_path, const std::string& morph_path) {
  if (body.config.experiment.design_learning != exp::DesignLearning::kNone)
    throw InputError(fmt::format("{}: experiment.design_learning is read by erl2d run (an evaluation's episodes sample "
                                 "bodies, its last runs on the mean); training keeps {} as it is",
                                 config_path, morph_path));
}

TrainOutput::TrainOutput(std::string dir, std::string command)
    : dir_(std::move(dir)),
      command_(std::move(command)),
      csv_("episode,return,final_x,learner_hash,policy_loss,value_loss,approx_kl,clip_fraction,entropy\n") {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw RuntimeError(fmt::format("{}: cannot create output folder: {}", dir_, ec.message()));
}

std::string TrainOutput::csv_path() const { return (std::filesystem::path(dir_) / "train.csv").string(); }
std::string TrainOutput::policy_path() const { return (std::filesystem::path(dir_) / "policy.bin").string(); }

void TrainOutput::after_episode(const exp::EpisodeRecord& r, const LoadedBody& body, const exp::EpisodeRunner& runner,
                                std::uint64_t seed) {
  csv_ += fmt::format("{},{},{},{},{},{},{},{},{}\n", r.episode, r.episode_return, r.final_x, hex64(r.learner_hash),
                      r.update.policy_loss, r.update.value_loss, r.update.approx_kl, r.update.clip_fraction,
                      r.update.entropy);
  write_file_atomically(csv_path(), csv_);
  io::PolicyFile p;
  p.config_toml = exp::to_toml(body.config);
  p.source = fmt::format("{}, after episode {}", command_, r.episode);
  p.trial_seed = seed;
  p.individual = 0;  // erl2d train trains individual 0 of "trial" seed
  p.body = body.morphology;
  p.learner = runner.learner().state();
  io::write_policy_file(policy_path(), p);
}

}  // namespace erl2d::cli
