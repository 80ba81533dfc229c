#pragma once
// Runs a PyTorch anchor as a child process with the same shapes, so erl2d's speed is quoted as a
// ratio measured in the same run: the PPO anchor (../shared/anchors/torch_ppo_anchor.py, the
// team's published baseline) and the OpenAI-ES anchor (tools/anchors/torch_es_anchor.py).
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

struct TorchEsAnchor {
  std::string torch_version;
  double updates_per_s = 0;      // ES updates (noise, ranks, weighted sum, Adam) per second
  double infer_steps_per_s = 0;  // one observation through the policy, normalised first
};

// $ERL2D_TORCH_ES_ANCHOR, else tools/anchors/torch_es_anchor.py of the checkout when it exists.
std::string default_es_anchor_path();

std::optional<TorchEsAnchor> run_torch_es_anchor(const std::string& script, int obs_dim, int act_dim, int hidden,
                                                 int pairs, std::string& why);

}  // namespace erl2d::cli
