#include "cli/torch_anchor.h"

#include <fmt/format.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>

namespace erl2d::cli {
namespace {

// The number after "key": in the anchor's one-line JSON.
std::optional<double> json_number(const std::string& s, const std::string& key) {
  const auto at = s.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::nullopt;
  try {
    return std::stod(s.substr(at + key.size() + 4));
  } catch (...) {
    return std::nullopt;
  }
}

}  // namespace

std::string default_anchor_path() { return ERL2D_SOURCE_DIR "/../shared/anchors/torch_ppo_anchor.py"; }

std::optional<TorchAnchor> run_torch_anchor(const std::string& script, int obs_dim, int act_dim, int hidden,
                                            int steps, int epochs, int minibatch, std::string& why) {
  if (!std::filesystem::exists(script)) {
    why = script + " not found";
    return std::nullopt;
  }
  if (std::system("/usr/bin/python3 -c 'import torch' >/dev/null 2>&1") != 0) {
    why = "/usr/bin/python3 has no torch (Debian: apt-get install python3-torch)";
    return std::nullopt;
  }
  const std::string cmd =
      fmt::format("/usr/bin/python3 '{}' --json --obs {} --act {} --hidden {} --steps {} --epochs {} --minibatch {} 2>&1",
                  script, obs_dim, act_dim, hidden, steps, epochs, minibatch);
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    why = "cannot start /usr/bin/python3";
    return std::nullopt;
  }
  std::string out;
  std::array<char, 1024> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = pclose(p);
  const auto upd = json_number(out, "update_samples_per_s"), inf = json_number(out, "infer_steps_per_s");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !upd || !inf) {
    why = "the anchor failed: " + out;
    return std::nullopt;
  }
  TorchAnchor a;
  a.update_samples_per_s = *upd;
  a.infer_steps_per_s = *inf;
  const auto v = out.find("\"torch\": \"");
  if (v != std::string::npos) a.torch_version = out.substr(v + 10, out.find('"', v + 10) - v - 10);
  return a;
}

}  // namespace erl2d::cli
