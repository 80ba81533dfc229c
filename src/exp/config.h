#pragma once
// The run configuration: one TOML file, sections [experiment], [sim], [env], [ppo], [morph], [mutation], [snapshots]. Every key has a
// default (the struct initialisers), so an empty file is a valid config; an unknown key, a
// wrong type or an out-of-range value is refused with FILE:LINE and the key's name.
#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "env/env_params.h"
#include "evo/mutation_params.h"
#include "exp/experiment_params.h"
#include "exp/design_params.h"
#include "exp/snapshot_params.h"
#include "morph/morphology.h"
#include "rl/es_params.h"
#include "rl/ppo_params.h"
#include "sim/sim_params.h"

namespace erl2d::exp {

struct Config {
  ExperimentParams experiment;  // [experiment]
  sim::SimParams sim;        // [sim]
  env::EnvParams env;        // [env]
  rl::PpoParams ppo;         // [ppo]
  rl::EsParams es;           // [es] (experiment.learner = "es"; left out of the text while all default)
  DesignParams design;       // [design] (experiment.design_learning; left out of the text while all default)
  morph::MorphLimits morph;  // [morph]
  evo::MutationParams mutation;  // [mutation] (the shape operators' settings; left out of the text while all default)
  SnapshotParams snapshots;  // [snapshots] (not in config_hash: it never changes results)
};

// The sections in file order: v(name, params) for each. The config hash covers all but
// [snapshots], which is last.
template <class C, class V>
  requires std::same_as<std::remove_const_t<C>, Config>
void visit_sections(C& c, V&& v) {
  v("experiment", c.experiment);
  v("sim", c.sim);
  v("env", c.env);
  v("ppo", c.ppo);
  v("es", c.es);
  v("design", c.design);
  v("morph", c.morph);
  v("mutation", c.mutation);
  v("snapshots", c.snapshots);
}

// A value as the resolved config writes it (TOML): numbers in the shortest text that reads back
// to the same bits, strings quoted, integer lists as [a, b].
std::string toml_value(int v);
std::string toml_value(std::size_t v);
std::string toml_value(float v);
std::string toml_value(double v);
std::string toml_value(bool v);
std::string toml_value(const std::string& v);
std::string toml_value(const std::vector<int>& v);
std::string toml_value(const ValueRange& v);  // [lo, hi], inf as inf
template <class E>
  requires std::is_enum_v<E>
std::string toml_value(E v) {
  return toml_value(std::string(config_name(v)));
}

// Reads and validates a config file; throws InputError. `overrides` ("SECTION.KEY=VALUE", as
// `erl2d run --set` takes them) replace what the file says, are checked like its keys (messages
// name the override instead of a line) and so enter the resolved config and its hash.
Config load_config(const std::string& path, const std::vector<std::string>& overrides = {});
// Same, from text; `source` names it in messages.
Config parse_config(std::string_view text, const std::string& source,
                    const std::vector<std::string>& overrides = {});
// The resolved config as TOML text with every key (those marked omit_when_default only when they
// differ from the default, so configs older than them keep their hash), in visit order (for run
// folders); a section that states no key ([mutation] at its defaults) is left out, header too. Paths
// are written as the file states them, so the text (and config_hash) is the same on every
// machine and in every checkout folder.
std::string to_toml(const Config& c);
// Hash of to_toml(c) without its [snapshots] section (which never changes results): identifies a
// config in manifests, snapshots and goldens.
std::uint64_t config_hash(const Config& c);

}  // namespace erl2d::exp
