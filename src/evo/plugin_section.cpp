#include "evo/plugin_section.h"

#include <stdexcept>

namespace erl2d::evo {

double PluginSection::operator[](std::string_view key) const {
  for (const PluginKey& k : keys_) {
    if (key != k.name) continue;
    const auto it = values_.find(std::string(key));
    return it == values_.end() ? k.fallback : it->second;
  }
  throw std::logic_error("evo: a plug-in read key '" + std::string(key) + "', which it does not declare");
}

}  // namespace erl2d::evo
