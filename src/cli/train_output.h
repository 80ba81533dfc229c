#pragma once
// What `erl2d train --out DIR` and `erl2d.train(..., out=DIR)` keep, rewritten after every episode
// (a crash loses at most one): DIR/train.csv, a row per episode (return, final x, learner hash,
// the update's losses), and DIR/policy.bin, the learner as it stands, with its body and config
// (io/policy_file.h: erl2d.Policy.load_file reads it, to act with the trained controller).
#include <string>

#include "cli/body_loading.h"
#include "exp/episode_runner.h"

namespace erl2d::cli {

// Training (erl2d train, erl2d.train) keeps its body as it is: InputError naming the config when
// it asks for design learning, which only a trial's evaluations run (an evaluation's episodes
// sample bodies, its last runs on the mean).
void require_fixed_body(const LoadedBody& body, const std::string& config_path, const std::string& morph_path);

class TrainOutput {
 public:
  // Creates DIR (RuntimeError when it cannot be). `command` says how the training was started.
  TrainOutput(std::string dir, std::string command);
  void after_episode(const exp::EpisodeRecord& r, const LoadedBody& body, const exp::EpisodeRunner& runner,
                     std::uint64_t seed);
  std::string csv_path() const;
  std::string policy_path() const;

 private:
  std::string dir_, command_, csv_;
};

}  // namespace erl2d::cli
