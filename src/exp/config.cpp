#include "exp/config.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "core/error.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "evo/registry.h"
#include "io/snapshot_limits.h"

namespace erl2d::exp {
namespace {

constexpr std::size_t kMaxConfigBytes = 1u << 20;  // a config is a few hundred bytes
constexpr std::size_t kMaxMorphologyFileBytes = 256u << 20;  // largest morph.max_file_bytes: far above any body

// Reads the keys of one TOML table into struct fields and refuses keys nobody read.
class Section {
 public:
  Section(const toml::table& root, std::string name, const std::string& source)
      : name_(std::move(name)), source_(source) {
    const toml::node* n = root.get(name_);
    if (!n) return;
    table_ = n->as_table();
    if (!table_) throw InputError(at(*n, fmt::format("'{}' must be a table ([{}])", name_, name_)));
  }

  void read(const char* key, float& out) {
    double d = out;
    read(key, d);
    out = static_cast<float>(d);
  }
  void read(const char* key, double& out) {
    if (const toml::node* n = find(key)) {
      if (auto v = n->value<double>()) out = *v;  // integers convert too
      else throw InputError(at(*n, fmt::format("config key {}.{} must be a number", name_, key)));
    }
  }
  void read(const char* key, int& out) {
    if (const toml::node* n = find(key)) {
      const auto* v = n->as_integer();
      if (!v || v->get() < INT32_MIN || v->get() > INT32_MAX)
        throw InputError(at(*n, fmt::format("config key {}.{} must be an integer", name_, key)));
      out = static_cast<int>(v->get());
    }
  }
  void read(const char* key, std::string& out) {
    if (const toml::node* n = find(key)) {
      if (auto v = n->value_exact<std::string>()) out = *v;
      else throw InputError(at(*n, fmt::format("config key {}.{} must be a string", name_, key)));
    }
  }
  void read(const char* key, bool& out) {
    if (const toml::node* n = find(key)) {
      if (auto v = n->value_exact<bool>()) out = *v;
      else throw InputError(at(*n, fmt::format("config key {}.{} must be true or false", name_, key)));
    }
  }
  void read(const char* key, std::vector<int>& out) {
    if (const toml::node* n = find(key)) {
      const toml::array* a = n->as_array();
      if (!a) throw InputError(at(*n, fmt::format("config key {}.{} must be an array of integers", name_, key)));
      std::vector<int> v;
      for (const toml::node& e : *a) {
        const auto* i = e.as_integer();
        if (!i || i->get() < INT32_MIN || i->get() > INT32_MAX)
          throw InputError(at(e, fmt::format("config key {}.{} must be an array of integers", name_, key)));
        v.push_back(static_cast<int>(i->get()));
      }
      out = std::move(v);
    }
  }
  void read(const char* key, std::size_t& out) {
    int v = static_cast<int>(out);
    read(key, v);
    if (v < 0) throw InputError(at(*find(key), fmt::format("config key {}.{} must be >= 0", name_, key)));
    out = static_cast<std::size_t>(v);
  }
  // Every key of the table must have been read.
  void finish() const {
    if (!table_) return;
    for (const auto& [k, v] : *table_)
      if (!read_.count(std::string(k.str())))
        throw InputError(at(v, fmt::format("unknown config key {}.{}", name_, k.str())));
  }

 private:
  const toml::node* find(const char* key) {
    if (!table_) return nullptr;
    read_.insert(key);
    return table_->get(key);
  }
  std::string at(const toml::node& n, const std::string& msg) const {
    return located(source_, static_cast<int>(n.source().begin.line), msg);
  }
  std::string name_;
  const std::string& source_;
  const toml::table* table_ = nullptr;
  std::set<std::string> read_;
};

// A run whose snapshot could not be written fails after its first generation; refuse it before.
// Every individual's learner keeps actor and critic, each with at least the weights and biases
// between its hidden layers, and Adam's two moments of them, all floats: a lower bound of what a
// snapshot holds.
void check_snapshot_fits(const Config& c) {
  const std::vector<int>& h = c.ppo.hidden;
  std::uint64_t hidden = 0;  // parameters between hidden layers, of one network
  for (std::size_t i = 1; i < h.size(); ++i)
    hidden += static_cast<std::uint64_t>(h[i - 1]) * static_cast<std::uint64_t>(h[i]) + static_cast<std::uint64_t>(h[i]);
  const std::uint64_t bytes = static_cast<std::uint64_t>(c.experiment.population) * hidden * 2 * 3 * sizeof(float);
  require_config(bytes <= io::kMaxSnapshotFileBytes, "ppo.hidden",
                 fmt::format("with experiment.population = {} the hidden layers [{}] need at least {} MiB of snapshot, "
                             "over the fixed limit of {} MiB a snapshot may have; use narrower or fewer hidden layers "
                             "or a smaller population",
                             c.experiment.population, fmt::join(h, ", "), bytes >> 20, io::kMaxSnapshotFileBytes >> 20));
}

// Value-range errors from the modules name the key but not the line; add the file.
template <class F>
void with_source(const std::string& source, F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

}  // namespace

Config parse_config(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(located(source, static_cast<int>(e.source().begin.line), std::string(e.description())));
  }
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (key != "experiment" && key != "sim" && key != "env" && key != "ppo" && key != "morph" &&
        key != "snapshots")
      throw InputError(located(
          source, static_cast<int>(v.source().begin.line),
          fmt::format("unknown config section or key '{}' (known: experiment, sim, env, ppo, morph, snapshots)", key)));
  }
  Config c;
  c.experiment.base_dir = std::filesystem::path(source).parent_path().string();
  Section ex(root, "experiment", source);
  ex.read("method", c.experiment.method);
  ex.read("generations", c.experiment.generations);
  ex.read("population", c.experiment.population);
  ex.read("episodes_per_generation", c.experiment.episodes_per_generation);
  ex.read("morphology", c.experiment.morphology);
  ex.read("seeds", c.experiment.seeds);
  ex.read("selection", c.experiment.selection);
  ex.read("mutation", c.experiment.mutation);
  ex.finish();
  Section sim(root, "sim", source);
  sim.read("dt", c.sim.dt);
  sim.read("velocity_iterations", c.sim.velocity_iterations);
  sim.read("position_iterations", c.sim.position_iterations);
  sim.read("gravity", c.sim.gravity);
  sim.read("planar_depth", c.sim.planar_depth);
  sim.read("ground_friction", c.sim.ground_friction);
  sim.read("ground_half_length", c.sim.ground_half_length);
  sim.read("max_motor_speed", c.sim.max_motor_speed);
  sim.finish();
  Section env(root, "env", source);
  env.read("episode_steps", c.env.episode_steps);
  env.read("torque_cost", c.env.torque_cost);
  env.read("velocity_weight", c.env.velocity_weight);
  env.read("height_weight", c.env.height_weight);
  env.read("reset_noise", c.env.reset_noise);
  env.read("observe_torso", c.env.observe_torso);
  env.read("reward", c.env.reward);
  env.finish();
  Section ppo(root, "ppo", source);
  ppo.read("hidden", c.ppo.hidden);
  ppo.read("gamma", c.ppo.gamma);
  ppo.read("gae_lambda", c.ppo.gae_lambda);
  ppo.read("epochs", c.ppo.epochs);
  ppo.read("minibatch", c.ppo.minibatch);
  ppo.read("clip", c.ppo.clip);
  ppo.read("value_coef", c.ppo.value_coef);
  ppo.read("entropy_coef", c.ppo.entropy_coef);
  ppo.read("max_grad_norm", c.ppo.max_grad_norm);
  ppo.read("learning_rate", c.ppo.learning_rate);
  ppo.read("adam_eps", c.ppo.adam_eps);
  ppo.read("normalize_advantage", c.ppo.normalize_advantage);
  ppo.read("normalize_observation", c.ppo.normalize_observation);
  ppo.read("normalize_reward", c.ppo.normalize_reward);
  ppo.read("obs_clip", c.ppo.obs_clip);
  ppo.read("reward_clip", c.ppo.reward_clip);
  ppo.read("init_log_std", c.ppo.init_log_std);
  ppo.finish();
  Section morph(root, "morph", source);
  morph.read("max_segments", c.morph.max_segments);
  morph.read("max_file_bytes", c.morph.max_file_bytes);
  morph.finish();
  Section snapshots(root, "snapshots", source);
  snapshots.read("every_episodes", c.snapshots.every_episodes);
  snapshots.read("keep", c.snapshots.keep);
  snapshots.finish();
  with_source(source, [&] {
    validate(c.experiment);
    // Operator names are checked here too, so the message names the file and no trial folder
    // is made for a config that cannot run.
    evo::make_selection(c.experiment.selection);
    evo::make_mutation(c.experiment.mutation);
    sim::validate(c.sim);
    env::validate(c.env);
    rl::validate(c.ppo);
    validate(c.snapshots);
    // The policy's Gaussian handles up to 256 action dimensions; a body has fewer motors than segments.
    require_config(c.morph.max_segments >= 1 && c.morph.max_segments <= 256, "morph.max_segments",
                   "must be in [1, 256]; default 64");
    require_config(c.morph.max_file_bytes >= 1 && c.morph.max_file_bytes <= kMaxMorphologyFileBytes,
                   "morph.max_file_bytes", fmt::format("must be in [1, {}] bytes; default 4194304", kMaxMorphologyFileBytes));
    check_snapshot_fits(c);
  });
  return c;
}

Config load_config(const std::string& path) {
  return parse_config(read_file(path, kMaxConfigBytes, "config file", "the limit is fixed (a config is a few hundred bytes)"), path);
}

namespace {

// A TOML basic string: quotes and backslashes escaped (paths and names are the only strings),
// and control characters as \uXXXX, which TOML does not allow raw (resume reads this text back).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7F) {
      out += fmt::format("\\u{:04X}", u);
      continue;
    }
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

// A float or double as TOML: fmt's shortest text that reads back to the same bits. Only -0 needs
// more: "-0" is the TOML integer 0, which reads back as +0.
template <class T>
std::string num(T v) {
  return v == 0 && std::signbit(v) ? std::string("-0.0") : fmt::format("{}", v);
}

}  // namespace

namespace {

// Everything but [snapshots]: what config_hash covers.
std::string result_sections_toml(const Config& c) {
  // Numbers through num(): the shortest text that reads back to the same bits.
  const rl::PpoParams& p = c.ppo;
  const std::string ppo = fmt::format(
      "[ppo]\nhidden = [{}]\ngamma = {}\ngae_lambda = {}\nepochs = {}\nminibatch = {}\nclip = {}\nvalue_coef = {}\n"
      "entropy_coef = {}\nmax_grad_norm = {}\nlearning_rate = {}\nadam_eps = {}\nnormalize_advantage = {}\n"
      "normalize_observation = {}\nnormalize_reward = {}\nobs_clip = {}\nreward_clip = {}\ninit_log_std = {}\n\n",
      fmt::join(p.hidden, ", "), num(p.gamma), num(p.gae_lambda), p.epochs, p.minibatch, num(p.clip), num(p.value_coef), num(p.entropy_coef),
      num(p.max_grad_norm), num(p.learning_rate), num(p.adam_eps), p.normalize_advantage, p.normalize_observation, p.normalize_reward,
      num(p.obs_clip), num(p.reward_clip), num(p.init_log_std));
  // env.reward is written only when it is not the default: a config from before the key existed
  // keeps its text and config_hash, so its snapshots still resume and its goldens still match.
  const std::string reward =
      c.env.reward == env::EnvParams{}.reward ? std::string() : fmt::format("reward = {}\n", quoted(c.env.reward));
  const ExperimentParams& e = c.experiment;
  const std::string experiment = fmt::format(
      "[experiment]\nmethod = {}\ngenerations = {}\npopulation = {}\nepisodes_per_generation = {}\n"
      "morphology = {}\nseeds = {}\nselection = {}\nmutation = {}\n\n",
      quoted(e.method), e.generations, e.population, e.episodes_per_generation, quoted(e.morphology),
      quoted(e.seeds), quoted(e.selection), quoted(e.mutation));
  return experiment + fmt::format(
      "[sim]\ndt = {}\nvelocity_iterations = {}\nposition_iterations = {}\ngravity = {}\nplanar_depth = {}\n"
      "ground_friction = {}\nground_half_length = {}\nmax_motor_speed = {}\n\n"
      "[env]\nepisode_steps = {}\ntorque_cost = {}\nvelocity_weight = {}\nheight_weight = {}\nreset_noise = {}\nobserve_torso = {}\n{}\n"
      "{}[morph]\nmax_segments = {}\nmax_file_bytes = {}\n",
      num(c.sim.dt), c.sim.velocity_iterations, c.sim.position_iterations, num(c.sim.gravity), num(c.sim.planar_depth),
      num(c.sim.ground_friction), num(c.sim.ground_half_length), num(c.sim.max_motor_speed), c.env.episode_steps,
      num(c.env.torque_cost), num(c.env.velocity_weight), num(c.env.height_weight), num(c.env.reset_noise), c.env.observe_torso, reward, ppo, c.morph.max_segments,
      c.morph.max_file_bytes);
}

}  // namespace

std::string to_toml(const Config& c) {
  return result_sections_toml(c) + fmt::format("\n[snapshots]\nevery_episodes = {}\nkeep = {}\n",
                                               c.snapshots.every_episodes, quoted(c.snapshots.keep));
}

std::uint64_t config_hash(const Config& c) {
  Hasher h;
  h.str(result_sections_toml(c));
  return h.value();
}

}  // namespace erl2d::exp
