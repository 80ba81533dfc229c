#pragma once
// Selection and mutation operators by name. Each operator lives in its own .cpp file and has one
// registration line: built-ins in registry.cpp, plug-ins (plugins/*.cpp) in plugins/plugins.def
// (docs/course/extending.md).
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "evo/mutation.h"
#include "evo/mutation_params.h"
#include "evo/plugin_section.h"
#include "evo/selection.h"

namespace erl2d::evo {

// The selection registered as name; an unknown name throws erl2d::InputError naming the config
// key experiment.selection and listing the known names.
std::unique_ptr<Selection> make_selection(const std::string& name);
// The mutation registered as name; unknown -> InputError naming experiment.mutation. The shape
// operators (reshape, grow-limb, body-edit) take their settings from `params` (config section
// [mutation]); add-remove-segment ignores it; a plug-in with a section of its own gets
// params.plugin, its [mutation.NAME] keys.
std::unique_ptr<Mutation> make_mutation(const std::string& name, const MutationParams& params = {});

// A scoped stand-in for a registered selection: while it lives, make_selection(name) returns
// make()'s operator instead of the registered one (everywhere in the process: config validation,
// every trial), so a config naming it runs unchanged. The Python module's survivors functions
// use it (erl2d.run(..., selection_override=...), src/python/course.cpp). `name` must be
// registered (InputError otherwise) and have no other override alive (RuntimeError).
class SelectionOverride {
 public:
  // label: what stands in, in words for messages and the trial folder's record, e.g.
  // "survivors() (tournament.py:3)".
  SelectionOverride(std::string name, std::function<std::unique_ptr<Selection>()> make,
                    std::string label = "a stand-in operator");
  ~SelectionOverride();
  SelectionOverride(const SelectionOverride&) = delete;
  SelectionOverride& operator=(const SelectionOverride&) = delete;

 private:
  std::string name_;
};

// The label of the live override of selection `name`; empty when it has none.
std::string selection_override_label(const std::string& name);

// The keys of mutation `name`'s own config section [mutation.NAME] (plugin_section.h); empty
// when it has none (the built-ins, and plug-ins registered without one).
std::span<const PluginKey> mutation_section_keys(const std::string& name);

// The registered names, in registration order.
std::vector<std::string> selection_names();
std::vector<std::string> mutation_names();

}  // namespace erl2d::evo
