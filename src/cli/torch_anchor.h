#pragma once
// Runs the PyTorch PPO anchor (../shared/anchors/torch_ppo_anchor.py) as a child process with
// the same shapes, so erl2d's speed is quoted as a ratio measured in the same run.
#include <optional>
#include <string>

namespace erl2d::cli {

struct TorchAnchor {
  std::string torch_version;
  double update_samples_per_s = 0;
  double infer_steps_per_s = 0;
};

// The anchor's default location: $ERL2D_TORCH_ANCHOR, else beside the project's checkout when the
// file exists there, else "" (an installed erl2d: `bench --anchor FILE`).
std::string default_anchor_path();

// nullopt (with `why` set) when the script is missing, /usr/bin/python3 lacks torch, or it fails.
std::optional<TorchAnchor> run_torch_anchor(const std::string& script, int obs_dim, int act_dim, int hidden,
                                            int steps, int epochs, int minibatch, std::string& why);

}  // namespace erl2d::cli
