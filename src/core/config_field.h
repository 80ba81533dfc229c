#pragma once
// One key of a config section as its params struct declares it. Each params struct has a
// `visit_fields(params, visitor)` beside it that calls `visitor(FieldInfo, member)` for every
// key, in the order the resolved config writes them. That list is the only place a key is
// spelled: exp's config reader, the resolved-config writer, the config hash and the test that
// docs/configuration.md documents every key (with its default and unit) all walk it.
#include <array>
#include <string_view>
#include <utility>

namespace erl2d {

struct FieldInfo {
  const char* key;                 // the TOML key within its section, e.g. "dt"
  const char* unit = "";           // unit of the value ("s", "m", "rad/s"; "" for none), as the docs give it
  bool omit_when_default = false;  // the resolved config states the key only when it differs from the
                                   // default: for keys added after configs were published, so their text
                                   // and config hash (and so their goldens and snapshots) stay as they were
};

// The names an enumerated key takes in config files: specialise `ConfigNames<E>` with
// `static constexpr std::array<std::pair<E, const char*>, N> values`, in file order. The config
// reader refuses any other name (FILE:LINE, listing these), and the writer writes the name, so
// an enum key's text (and hash) is that of the string it replaced.
template <class E>
struct ConfigNames;

template <class E>
constexpr const char* config_name(E value) {
  for (const auto& [v, n] : ConfigNames<E>::values)
    if (v == value) return n;
  return "?";
}

}  // namespace erl2d
