#include "cli/torch_anchor.h"

#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/json.h"

namespace erl2d::cli {
namespace {

// The anchor's JSON: the last line of its output that parses as a JSON object (torch may print
// warnings before it); null when there is none.
Json anchor_json(const std::string& out) {
  std::vector<std::string_view> lines;
  for (std::size_t begin = 0; begin < out.size();) {
    const std::size_t end = std::min(out.find('\n', begin), out.size());
    lines.emplace_back(out.data() + begin, end - begin);
    begin = end + 1;
  }
  for (auto it = lines.rbegin(); it != lines.rend(); ++it) {
    if (it->empty() || it->front() != '{') continue;
    try {
      Json j = parse_json(*it, "the torch anchor's output").value;
      if (j.is_object()) return j;
    } catch (const InputError&) {
    }
  }
  return nullptr;
}

std::optional<double> number(const Json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return std::nullopt;
  return j[key].get<double>();
}

}  // namespace

std::string default_anchor_path() {
  // ERL2D_TORCH_ANCHOR first; then beside the checkout this erl2d was built from, when that file
  // exists. An installed erl2d (nothing assumes the checkout) has no default: --anchor names it.
  if (const char* env = std::getenv("ERL2D_TORCH_ANCHOR"); env != nullptr && *env != '\0') return env;
  const std::string beside_checkout = ERL2D_SOURCE_DIR "/../shared/anchors/torch_ppo_anchor.py";
  std::error_code ec;
  return std::filesystem::exists(beside_checkout, ec) ? beside_checkout : std::string();
}

namespace {

// Runs `script` under /usr/bin/python3 with `args` (and --json); its JSON object, or nullopt with
// `why` set when the script is missing, python3 lacks torch, or it fails.
// `how` says how a user names the script when there is none.
std::optional<Json> run_anchor_script(const std::string& script, const std::string& args, const char* how,
                                      std::string& why) {
  if (script.empty()) {
    why = fmt::format("no PyTorch anchor script ({})", how);
    return std::nullopt;
  }
  if (!std::filesystem::exists(script)) {
    why = script + " not found";
    return std::nullopt;
  }
  if (std::system("/usr/bin/python3 -c 'import torch' >/dev/null 2>&1") != 0) {
    why = "/usr/bin/python3 has no torch (Debian: apt-get install python3-torch)";
    return std::nullopt;
  }
  const std::string cmd = fmt::format("/usr/bin/python3 '{}' --json {} 2>&1", script, args);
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
  Json j = anchor_json(out);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !j.is_object()) {
    why = "the anchor failed: " + out;
    return std::nullopt;
  }
  return j;
}

std::string torch_version(const Json& j) {
  return j.contains("torch") && j["torch"].is_string() ? j["torch"].get<std::string>() : std::string();
}

}  // namespace

std::optional<TorchAnchor> run_torch_anchor(const std::string& script, int obs_dim, int act_dim, int hidden,
                                            int steps, int epochs, int minibatch, std::string& why) {
  const auto j = run_anchor_script(script,
                                   fmt::format("--obs {} --act {} --hidden {} --steps {} --epochs {} --minibatch {}",
                                               obs_dim, act_dim, hidden, steps, epochs, minibatch),
                                   "bench --anchor FILE, or ERL2D_TORCH_ANCHOR", why);
  if (!j) return std::nullopt;
  const auto upd = number(*j, "update_samples_per_s"), inf = number(*j, "infer_steps_per_s");
  if (!upd || !inf) {
    why = "the anchor printed no update_samples_per_s and infer_steps_per_s";
    return std::nullopt;
  }
  return TorchAnchor{torch_version(*j), *upd, *inf};
}

std::string default_es_anchor_path() {
  if (const char* env = std::getenv("ERL2D_TORCH_ES_ANCHOR"); env != nullptr && *env != '\0') return env;
  const std::string in_checkout = ERL2D_SOURCE_DIR "/tools/anchors/torch_es_anchor.py";
  std::error_code ec;
  return std::filesystem::exists(in_checkout, ec) ? in_checkout : std::string();
}

std::optional<TorchEsAnchor> run_torch_es_anchor(const std::string& script, int obs_dim, int act_dim, int hidden,
                                                 int pairs, std::string& why) {
  const auto j = run_anchor_script(
      script, fmt::format("--obs {} --act {} --hidden {} --pairs {}", obs_dim, act_dim, hidden, pairs),
      "bench --es-anchor FILE, or ERL2D_TORCH_ES_ANCHOR", why);
  if (!j) return std::nullopt;
  const auto upd = number(*j, "updates_per_s"), inf = number(*j, "infer_steps_per_s");
  if (!upd || !inf) {
    why = "the ES anchor printed no updates_per_s and infer_steps_per_s";
    return std::nullopt;
  }
  return TorchEsAnchor{torch_version(*j), *upd, *inf};
}

}  // namespace erl2d::cli
