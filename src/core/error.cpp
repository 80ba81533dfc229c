#include "core/error.h"

namespace erl2d {

std::string located(const std::string& file, int line, const std::string& message) {
  if (line > 0) return file + ":" + std::to_string(line) + ": " + message;
  return file + ": " + message;
}

void require_config(bool ok, const char* key, const std::string& what) {
  if (!ok) throw InputError(std::string("config key ") + key + ": " + what);
}

}  // namespace erl2d
