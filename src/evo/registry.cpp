#include "evo/registry.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <map>
#include <mutex>

#include "core/error.h"
#include "evo/add_remove_segment.h"
#include "evo/afpo_selection.h"
#include "evo/body_edit.h"
#include "evo/grow_limb.h"
#include "evo/keep_best_half_selection.h"
#include "evo/reshape.h"

namespace erl2d::evo {

// The plug-ins' factories, declared from their registration lines (plugins/plugins.def).
#define ERL2D_SELECTION(name, factory) std::unique_ptr<Selection> factory();
#define ERL2D_MUTATION(name, factory) std::unique_ptr<Mutation> factory();
#define ERL2D_MUTATION_WITH_SECTION(name, factory, keys) \
  std::unique_ptr<Mutation> factory(const PluginSection&); \
  std::span<const PluginKey> keys();
#include "evo/plugins/plugins.def"
#undef ERL2D_SELECTION
#undef ERL2D_MUTATION
#undef ERL2D_MUTATION_WITH_SECTION

namespace {

struct SelectionEntry {
  const char* name;                       // value of experiment.selection
  std::unique_ptr<Selection> (*make)();   // factory, defined in the operator's own file
};

struct MutationEntry {
  const char* name;                       // value of experiment.mutation
  std::unique_ptr<Mutation> (*make)();    // factory, defined in the operator's own file (or null)
  std::unique_ptr<Mutation> (*make_with)(const MutationParams&) = nullptr;  // a factory reading [mutation] (or null)
  std::unique_ptr<Mutation> (*make_plugin)(const PluginSection&) = nullptr;  // a plug-in reading [mutation.NAME]
  std::span<const PluginKey> (*keys)() = nullptr;                             // that section's keys
};

// One line per operator, in the order names are listed: the built-ins, then the plug-ins in
// plugins/plugins.def order. Never rename one: configs name them.
#define ERL2D_SELECTION(name, factory) {name, factory},
#define ERL2D_MUTATION(name, factory)
#define ERL2D_MUTATION_WITH_SECTION(name, factory, keys)
constexpr SelectionEntry kSelections[] = {
    {"afpo", make_afpo_selection},
    {"keep-best-half", make_keep_best_half_selection},
#include "evo/plugins/plugins.def"
};
#undef ERL2D_SELECTION
#undef ERL2D_MUTATION
#undef ERL2D_MUTATION_WITH_SECTION

#define ERL2D_SELECTION(name, factory)
#define ERL2D_MUTATION(name, factory) {name, factory, nullptr},
#define ERL2D_MUTATION_WITH_SECTION(name, factory, keys) {name, nullptr, nullptr, factory, keys},
constexpr MutationEntry kMutations[] = {
    {"add-remove-segment", make_add_remove_segment, nullptr},
    {"reshape", nullptr, make_reshape},
    {"grow-limb", nullptr, make_grow_limb},
    {"body-edit", nullptr, make_body_edit},
#include "evo/plugins/plugins.def"
};
#undef ERL2D_SELECTION
#undef ERL2D_MUTATION
#undef ERL2D_MUTATION_WITH_SECTION

template <class Entry, std::size_t N>
std::vector<std::string> names(const Entry (&table)[N]) {
  std::vector<std::string> out;
  for (const Entry& e : table) out.emplace_back(e.name);
  return out;
}

template <class Entry, std::size_t N>
auto make(const Entry (&table)[N], const std::string& name, const char* key, const char* kind) {
  for (const Entry& e : table)
    if (name == e.name) return e.make();
  require_config(false, key, fmt::format("unknown {} '{}'; known {}s: {}", kind, name, kind,
                                         fmt::join(names(table), ", ")));
  return decltype(table[0].make()){};  // not reached: require_config(false, ...) throws
}

// The live SelectionOverrides by name (make_selection runs on trial threads: under a lock).
struct LiveOverride {
  std::function<std::unique_ptr<Selection>()> make;  // the stand-in's factory
  std::string label;                                 // what it is, in words
};
std::mutex overrides_mutex;
std::map<std::string, LiveOverride>& overrides() {
  static std::map<std::string, LiveOverride> m;
  return m;
}

}  // namespace

SelectionOverride::SelectionOverride(std::string name, std::function<std::unique_ptr<Selection>()> make,
                                     std::string label)
    : name_(std::move(name)) {
  make_selection(name_);  // InputError naming the known selections when it is not registered
  const std::lock_guard lock(overrides_mutex);
  if (!overrides().emplace(name_, LiveOverride{std::move(make), std::move(label)}).second)
    throw RuntimeError(fmt::format("selection '{}' is already overridden (one override per name at a time)", name_));
}

SelectionOverride::~SelectionOverride() {
  const std::lock_guard lock(overrides_mutex);
  overrides().erase(name_);
}

std::unique_ptr<Selection> make_selection(const std::string& name) {
  std::function<std::unique_ptr<Selection>()> stand_in;
  {
    const std::lock_guard lock(overrides_mutex);
    if (const auto it = overrides().find(name); it != overrides().end()) stand_in = it->second.make;
  }
  if (stand_in) return stand_in();
  return make(kSelections, name, "experiment.selection", "selection");
}

std::unique_ptr<Mutation> make_mutation(const std::string& name, const MutationParams& params) {
  for (const MutationEntry& e : kMutations) {
    if (name != e.name) continue;
    if (e.make_plugin) return e.make_plugin(PluginSection(e.keys(), params.plugin));
    return e.make_with ? e.make_with(params) : e.make();
  }
  require_config(false, "experiment.mutation", fmt::format("unknown mutation '{}'; known mutations: {}", name,
                                                           fmt::join(names(kMutations), ", ")));
  return nullptr;  // not reached: require_config(false, ...) throws
}

std::string selection_override_label(const std::string& name) {
  const std::lock_guard lock(overrides_mutex);
  const auto it = overrides().find(name);
  return it == overrides().end() ? std::string() : it->second.label;
}

std::vector<std::string> selection_names() { return names(kSelections); }
std::vector<std::string> mutation_names() { return names(kMutations); }

std::span<const PluginKey> mutation_section_keys(const std::string& name) {
  for (const MutationEntry& e : kMutations)
    if (name == e.name && e.keys) return e.keys();
  return {};
}

}  // namespace erl2d::evo
