#pragma once
// The config section of a mutation plug-in: [mutation.NAME] for the plug-in NAME (when it is
// experiment.mutation). The plug-in declares its keys with its registration line
// (plugins/plugins.def: ERL2D_MUTATION_WITH_SECTION), each with its default, range, unit and
// meaning, as a built-in section's key list does. exp's config reader fills the values (a key
// not declared, a value that is not a number or out of range is refused naming the key and
// line), the resolved config writes the keys that differ from their defaults (a config setting
// none keeps its text and hash), and the factory reads them by name.
#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <string_view>

namespace erl2d::evo {

struct PluginKey {
  const char* name;     // "stronger"
  double fallback;      // the default, e.g. 1.25
  double min, max;      // the valid range, inclusive
  const char* unit;     // "" when none
  const char* meaning;  // one line for the docs and messages
};

class PluginSection {
 public:
  PluginSection() = default;
  // `values`: the keys the config set (each one of `keys`, in range: the reader checked).
  PluginSection(std::span<const PluginKey> keys, std::map<std::string, double> values)
      : keys_(keys), values_(std::move(values)) {}

  // The key's value: the config's, else its default. std::logic_error for a key not declared (a
  // plug-in asking for a key it did not list is a bug in the plug-in).
  double operator[](std::string_view key) const;

 private:
  std::span<const PluginKey> keys_;
  std::map<std::string, double> values_;
};

}  // namespace erl2d::evo
