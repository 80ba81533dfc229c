#include "exp/config.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "core/closest_word.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "evo/registry.h"
#include "exp/learner_registry.h"
#include "io/snapshot_limits.h"

namespace erl2d::exp {
namespace {

constexpr std::size_t kMaxConfigBytes = 1u << 20;  // a config is a few hundred bytes
constexpr std::size_t kMaxMorphologyFileBytes = 256u << 20;  // largest morph.max_file_bytes: far above any body

constexpr std::string_view kOverridePrefix = "--set ";  // source path of a value given on the command line

// "FILE:LINE: msg" for a value of the file, "--set KEY=VALUE: msg" for one given on the command line.
std::string where(const toml::node& n, const std::string& source, const std::string& msg) {
  const auto& path = n.source().path;
  if (path && path->rfind(kOverridePrefix, 0) == 0) return *path + ": " + msg;
  return located(source, static_cast<int>(n.source().begin.line), msg);
}

// Puts each override SECTION.KEY=VALUE into the parsed file's tables, over what the file says.
// VALUE is a TOML value (5, 0.25, true, "afpo", [64, 64]); a bare word that is not one is taken
// as a string (--set experiment.selection=afpo).
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides,
                     const std::vector<std::string>& sections) {
  for (const std::string& o : overrides) {
    const std::string origin = std::string(kOverridePrefix) + o;
    const std::size_t eq = o.find('='), dot = o.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq)
      throw InputError(fmt::format("{}: an override reads --set SECTION.KEY=VALUE (e.g. --set experiment.population=20)",
                                   origin));
    const std::string section = o.substr(0, dot), key = o.substr(dot + 1, eq - dot - 1), value = o.substr(eq + 1);
    if (std::find(sections.begin(), sections.end(), section) == sections.end())
      throw InputError(fmt::format("{}: unknown config section or key '{}' (known: {})", origin, section,
                                   fmt::join(sections, ", ")));
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + value, origin);
    } catch (const toml::parse_error&) {
      std::string text;
      for (char ch : value) text += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
      try {
        parsed = toml::parse("v = \"" + text + "\"", origin);
      } catch (const toml::parse_error& e) {
        throw InputError(fmt::format("{}: not a TOML value: {}", origin, e.description()));
      }
    }
    // SECTION.TABLE.KEY: a key of a section's sub-table ([mutation.NAME], a plug-in's section).
    auto table_in = [&](toml::table& parent, const std::string& name, const std::string& what) {
      toml::node* existing = parent.get(name);
      if (!existing) existing = &parent.insert_or_assign(name, toml::table{}).first->second;
      toml::table* table = existing->as_table();
      if (!table) throw InputError(fmt::format("{}: '{}' is not a section", origin, what));
      return table;
    };
    toml::table* table = table_in(root, section, section);
    std::string leaf = key;
    if (const std::size_t sub_dot = key.find('.'); sub_dot != std::string::npos) {
      table = table_in(*table, key.substr(0, sub_dot), section + "." + key.substr(0, sub_dot));
      leaf = key.substr(sub_dot + 1);
    }
    table->insert_or_assign(leaf, std::move(*parsed.get("v")));
  }
}

// A float or double as TOML: fmt's shortest text that reads back to the same bits. Only -0 needs
// more: "-0" is the TOML integer 0, which reads back as +0.
template <class T>
std::string num(T v) {
  return v == 0 && std::signbit(v) ? std::string("-0.0") : fmt::format("{}", v);
}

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
  // [lo, hi]: two numbers (inf and -inf allowed), lo <= hi.
  void read(const char* key, ValueRange& out) {
    const toml::node* n = find(key);
    if (!n) return;
    const toml::array* a = n->as_array();
    const auto number = [](const toml::node& e) { return e.value<double>(); };
    if (!a || a->size() != 2 || !number((*a)[0]) || !number((*a)[1]))
      throw InputError(at(*n, fmt::format("config key {}.{} must be a range [lo, hi] of two numbers (inf allowed)",
                                          name_, key)));
    const double lo = *number((*a)[0]), hi = *number((*a)[1]);
    if (std::isnan(lo) || std::isnan(hi) || lo > hi)
      throw InputError(at(*n, fmt::format("config key {}.{} must be a range [lo, hi] with lo <= hi and no nan", name_,
                                          key)));
    // The range is kept in float: a finite end beyond float's range would silently become inf.
    constexpr double kMax = std::numeric_limits<float>::max();
    for (const double v : {lo, hi})
      if (std::isfinite(v) && std::fabs(v) > kMax)
        throw InputError(at(*n, fmt::format("config key {}.{}: {} is beyond a float's range (|x| <= {:g}); write inf "
                                            "for no bound",
                                            name_, key, v, kMax)));
    if (std::isinf(lo) && lo == hi)
      throw InputError(at(*n, fmt::format("config key {}.{} must be a range [lo, hi] that contains a number, not [{}, {}]",
                                          name_, key, lo, hi)));
    out = ValueRange{static_cast<float>(lo), static_cast<float>(hi)};
  }
  void read(const char* key, std::size_t& out) {
    int v = static_cast<int>(out);
    read(key, v);
    if (v < 0) throw InputError(at(*find(key), fmt::format("config key {}.{} must be >= 0", name_, key)));
    out = static_cast<std::size_t>(v);
  }
  // An enumerated key: one of the names ConfigNames<E> lists.
  template <class E>
    requires std::is_enum_v<E>
  void read(const char* key, E& out) {
    const toml::node* n = find(key);
    if (!n) return;
    std::string names;
    for (const auto& [v, name] : ConfigNames<E>::values) {
      if (n->value_exact<std::string>() == std::string(name)) {
        out = v;
        return;
      }
      names += fmt::format("{}\"{}\"", names.empty() ? "" : " or ", name);
    }
    throw InputError(at(*n, fmt::format("config key {}.{} must be {}", name_, key, names)));
  }
  // [mutation.NAME]: the section of experiment.mutation's plug-in, its keys checked against the
  // plug-in's list (evo/plugin_section.h). Any other sub-table is refused.
  void read_plugin_section(const std::string& mutation, std::map<std::string, double>& out) {
    if (!table_) return;
    for (const auto& [k, v] : *table_) {
      const toml::table* sub = v.as_table();
      if (!sub) continue;
      const std::string name(k.str());
      read_.insert(name);
      const std::span<const evo::PluginKey> keys = evo::mutation_section_keys(name);
      if (name != mutation)
        throw InputError(at(v, fmt::format("config section [{}.{}] is for mutation '{}', but experiment.mutation is "
                                           "'{}'; remove the section or choose that mutation",
                                           name_, name, name, mutation)));
      if (keys.empty())
        throw InputError(at(v, fmt::format("config section [{}.{}]: mutation '{}' has no config section of its own",
                                           name_, name, name)));
      for (const auto& [key, value] : *sub) {
        const std::string_view key_name = key.str();  // a structured binding cannot be captured (before clang 16)
        const auto declared = std::find_if(keys.begin(), keys.end(),
                                           [&](const evo::PluginKey& p) { return key_name == p.name; });
        const std::string full = fmt::format("{}.{}.{}", name_, name, key.str());
        if (declared == keys.end()) {
          std::string known;
          for (const evo::PluginKey& p : keys) known += fmt::format("{}{}", known.empty() ? "" : ", ", p.name);
          throw InputError(at(value, fmt::format("unknown config key {} (mutation '{}' reads: {})", full, name, known)));
        }
        const std::optional<double> d = value.value<double>();
        if (!d) throw InputError(at(value, fmt::format("config key {} must be a number", full)));
        if (!(*d >= declared->min && *d <= declared->max))
          throw InputError(at(value, fmt::format("config key {} must be in [{}, {}] ({}); default {}", full,
                                                 num(declared->min), num(declared->max), declared->meaning,
                                                 num(declared->fallback))));
        out[std::string(key.str())] = *d;
      }
    }
  }

  // Every key of the table must have been read.
  void finish() const {
    if (!table_) return;
    for (const auto& [k, v] : *table_)
      if (!read_.count(std::string(k.str()))) {
        const std::vector<std::string> known(read_.begin(), read_.end());
        const std::optional<std::string> close = closest_word(k.str(), known);
        throw InputError(at(v, fmt::format("unknown config key {}.{}{}", name_, k.str(),
                                           close ? fmt::format(" (did you mean {}.{}?)", name_, *close) : "")));
      }
  }

 private:
  const toml::node* find(const char* key) {
    if (!table_) return nullptr;
    read_.insert(key);
    return table_->get(key);
  }
  std::string at(const toml::node& n, const std::string& msg) const { return where(n, source_, msg); }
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
  const bool es = c.experiment.learner == "es";
  const std::vector<int>& h = es ? c.es.hidden : c.ppo.hidden;  // the learner's networks
  std::uint64_t hidden = 0;  // parameters between hidden layers, of one network
  for (std::size_t i = 1; i < h.size(); ++i)
    hidden += static_cast<std::uint64_t>(h[i - 1]) * static_cast<std::uint64_t>(h[i]) + static_cast<std::uint64_t>(h[i]);
  const std::uint64_t bytes = static_cast<std::uint64_t>(c.experiment.population) * hidden * 2 * 3 * sizeof(float);
  require_config(bytes <= io::kMaxSnapshotFileBytes, es ? "es.hidden" : "ppo.hidden",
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

Config parse_config(std::string_view text, const std::string& source, const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(located(source, static_cast<int>(e.source().begin.line), std::string(e.description())));
  }
  std::vector<std::string> sections;
  const Config defaults;
  visit_sections(defaults, [&](const char* name, const auto&) { sections.emplace_back(name); });
  apply_overrides(root, overrides, sections);
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (std::find(sections.begin(), sections.end(), key) == sections.end())
      throw InputError(where(v, source, fmt::format("unknown config section or key '{}' (known: {})", key,
                                                    fmt::join(sections, ", "))));
  }
  Config c;
  c.experiment.base_dir = std::filesystem::path(source).parent_path().string();
  visit_sections(c, [&](const char* name, auto& params) {
    Section section(root, name, source);
    visit_fields(params, [&](const FieldInfo& f, auto& value) { section.read(f.key, value); });
    if constexpr (std::is_same_v<std::decay_t<decltype(params)>, evo::MutationParams>)
      section.read_plugin_section(c.experiment.mutation, params.plugin);
    section.finish();
  });
  with_source(source, [&] {
    validate(c.experiment);
    // Operator names are checked here too, so the message names the file and no trial folder
    // is made for a config that cannot run.
    evo::make_selection(c.experiment.selection);
    evo::make_mutation(c.experiment.mutation, c.mutation);
    check_learner_name(c.experiment.learner);
    sim::validate(c.sim);
    env::validate(c.env);
    rl::validate(c.ppo);
    rl::validate(c.es);
    validate(c.design);
    // A section that only one choice reads is refused when set without it: it would do nothing.
    if (!(c.es == rl::EsParams{}) && c.experiment.learner != "es")
      throw InputError(fmt::format("config section [es] sets keys, but experiment.learner is '{}'; [es] is read only "
                                   "with learner = \"es\"",
                                   c.experiment.learner));
    if (!(c.design == DesignParams{}) && c.experiment.design_learning == DesignLearning::kNone)
      throw InputError("config section [design] sets keys, but experiment.design_learning is \"none\"; [design] is "
                       "read only with design_learning = \"reinforce\"");
    if (c.experiment.learner == "es" && c.experiment.controllers_per_body > 1) {
      // A survivor's K copies get noise keys of their own after each generation (controller_copy):
      // only at an iteration's boundary, or a copy's iteration would mix two keys' returns.
      const int per_iteration = 2 * c.es.pairs + (c.es.evaluate_mean ? 1 : 0);
      require_config(c.experiment.episodes_per_generation % per_iteration == 0, "experiment.controllers_per_body",
                     fmt::format("several ES controllers per body need experiment.episodes_per_generation to be a "
                                 "multiple of an ES iteration's {} rollouts (2 x es.pairs{})",
                                 per_iteration, c.es.evaluate_mean ? " + 1" : ""));
    }
    validate(c.snapshots);
    evo::validate(c.mutation);
    // The policy's Gaussian handles up to 256 action dimensions; a body has fewer motors than segments.
    require_config(c.morph.max_segments >= 1 && c.morph.max_segments <= 256, "morph.max_segments",
                   "must be in [1, 256]; default 64");
    require_config(c.morph.max_file_bytes >= 1 && c.morph.max_file_bytes <= kMaxMorphologyFileBytes,
                   "morph.max_file_bytes", fmt::format("must be in [1, {}] bytes; default 4194304", kMaxMorphologyFileBytes));
    check_snapshot_fits(c);
  });
  return c;
}

Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_config(read_file(path, kMaxConfigBytes, "config file", "the limit is fixed (a config is a few hundred bytes)"),
                      path, overrides);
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

// One section as the resolved config writes it: "[name]" and a line per key; empty when it states no key.
template <class P>
std::string section_toml(const char* name, const P& params) {
  std::vector<std::string> defaults;  // each key's default, as text, in visit order
  const P fresh;
  visit_fields(fresh, [&](const FieldInfo&, const auto& value) { defaults.push_back(toml_value(value)); });
  std::string keys;
  std::size_t i = 0;
  visit_fields(params, [&](const FieldInfo& f, const auto& value) {
    const std::string text = toml_value(value);
    if (!(f.omit_when_default && text == defaults[i])) keys += fmt::format("{} = {}\n", f.key, text);
    ++i;
  });
  // A section with nothing to say (one whose keys all came after published configs, at their
  // defaults) is left out, header and all, so those configs keep their text and hash.
  return keys.empty() ? std::string() : fmt::format("[{}]\n", name) + keys;
}

// [mutation.NAME] of a plug-in mutation: the keys set to other than their defaults, in the
// plug-in's order ("" when none is, so a config that sets none keeps its text and hash).
std::string plugin_section_toml(const std::string& mutation, const std::map<std::string, double>& values) {
  std::string keys;
  for (const evo::PluginKey& k : evo::mutation_section_keys(mutation))
    if (const auto it = values.find(k.name); it != values.end() && num(it->second) != num(k.fallback))
      keys += fmt::format("{} = {}\n", k.name, num(it->second));
  return keys.empty() ? std::string() : fmt::format("[mutation.{}]\n", mutation) + keys;
}

// Every section, a blank line between them; `results_only` leaves out [snapshots] (the hash's text).
std::string config_toml(const Config& c, bool results_only) {
  std::string out;
  visit_sections(c, [&](const char* name, const auto& params) {
    if (results_only && std::string_view(name) == "snapshots") return;
    std::string text = section_toml(name, params);
    if constexpr (std::is_same_v<std::decay_t<decltype(params)>, evo::MutationParams>) {
      const std::string plugin = plugin_section_toml(c.experiment.mutation, params.plugin);
      if (!plugin.empty()) text += (text.empty() ? "" : "\n") + plugin;
    }
    if (text.empty()) return;
    if (!out.empty()) out += '\n';
    out += text;
  });
  return out;
}

}  // namespace

std::string toml_value(int v) { return fmt::format("{}", v); }
std::string toml_value(std::size_t v) { return fmt::format("{}", v); }
std::string toml_value(float v) { return num(v); }
std::string toml_value(double v) { return num(v); }
std::string toml_value(bool v) { return v ? "true" : "false"; }
std::string toml_value(const std::string& v) { return quoted(v); }
std::string toml_value(const std::vector<int>& v) { return fmt::format("[{}]", fmt::join(v, ", ")); }
std::string toml_value(const ValueRange& v) { return fmt::format("[{}, {}]", num(v.lo), num(v.hi)); }

std::string to_toml(const Config& c) { return config_toml(c, false); }

std::uint64_t config_hash(const Config& c) {
  Hasher h;
  h.str(config_toml(c, true));
  return h.value();
}

}  // namespace erl2d::exp
