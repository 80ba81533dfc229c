#pragma once
// The run configuration: one TOML file, sections [experiment], [sim], [env], [ppo], [morph], [snapshots]. Every key has a
// default (the struct initialisers), so an empty file is a valid config; an unknown key, a
// wrong type or an out-of-range value is refused with FILE:LINE and the key's name.
#include <string>
#include <string_view>

#include "env/env_params.h"
#include "exp/experiment_params.h"
#include "exp/snapshot_params.h"
#include "morph/morphology.h"
#include "rl/ppo_params.h"
#include "sim/sim_params.h"

namespace erl2d::exp {

struct Config {
  ExperimentParams experiment;  // [experiment]
  sim::SimParams sim;        // [sim]
  env::EnvParams env;        // [env]
  rl::PpoParams ppo;         // [ppo]
  morph::MorphLimits morph;  // [morph]
  SnapshotParams snapshots;  // [snapshots] (not in config_hash: it never changes results)
};

// Reads and validates a config file; throws InputError.
Config load_config(const std::string& path);
// Same, from text; `source` names it in messages.
Config parse_config(std::string_view text, const std::string& source);
// The resolved config as TOML text with every key (env.reward only when it is not the default,
// so configs older than that key keep their hash), in a fixed order (for run folders). Paths
// are written as the file states them, so the text (and config_hash) is the same on every
// machine and in every checkout folder.
std::string to_toml(const Config& c);
// Hash of to_toml(c) without its [snapshots] section (which never changes results): identifies a
// config in manifests, snapshots and goldens.
std::uint64_t config_hash(const Config& c);

}  // namespace erl2d::exp
