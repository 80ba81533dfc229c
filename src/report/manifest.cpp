#include "report/manifest.h"

#include <fmt/format.h>

#include <charconv>
#include <climits>

#include "core/error.h"
#include "core/file_io.h"
#include "report/flat_json.h"
#include "report/hex16.h"

namespace erl2d::report {
namespace {

// A manifest is a few hundred bytes; anything near this is not a manifest.
constexpr std::size_t kMaxManifestBytes = 1 << 20;

using Fields = std::map<std::string, JsonValue>;

const JsonValue& field(const Fields& f, const std::string& path, const char* key, JsonValue::Kind kind,
                       const char* kind_name) {
  const auto it = f.find(key);
  if (it == f.end()) throw InputError(located(path, 0, fmt::format("missing key \"{}\"", key)));
  if (it->second.kind != kind)
    throw InputError(located(path, it->second.line, fmt::format("key \"{}\" must be {}", key, kind_name)));
  return it->second;
}

int int_field(const Fields& f, const std::string& path, const char* key, int min) {
  const JsonValue& v = field(f, path, key, JsonValue::Kind::kNumber, "an integer");
  long long n = 0;
  const auto [p, ec] = std::from_chars(v.text.data(), v.text.data() + v.text.size(), n);
  if (ec != std::errc() || p != v.text.data() + v.text.size() || n < min || n > INT_MAX)
    throw InputError(
        located(path, v.line, fmt::format("key \"{}\" must be an integer >= {}, not {}", key, min, v.text)));
  return static_cast<int>(n);
}

bool valid_method(const std::string& m) {
  if (m.empty()) return false;
  for (const char c : m)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
          c == '.'))
      return false;
  return true;
}

}  // namespace

Manifest read_manifest(const std::string& path) {
  const Fields f = parse_flat_json(read_file(path, kMaxManifestBytes, "manifest"), path);
  Manifest m;
  const JsonValue& method = field(f, path, "method", JsonValue::Kind::kString, "a string");
  m.method = method.text;
  if (!valid_method(m.method))
    throw InputError(
        located(path, method.line,
                fmt::format("method \"{}\" is not a method name (letters, digits, '-', '_', '.')", m.method)));
  m.trial = int_field(f, path, "trial", 0);
  const JsonValue& seed = field(f, path, "seed", JsonValue::Kind::kString, "a string of 16 hex digits");
  if (!is_hex16(seed.text))
    throw InputError(located(path, seed.line, fmt::format("seed \"{}\" is not 16 hex digits", seed.text)));
  m.seed = seed.text;
  m.planned_generations = int_field(f, path, "generations", 0);
  m.population = int_field(f, path, "population", 1);
  m.complete = field(f, path, "complete", JsonValue::Kind::kBool, "true or false").text == "true";
  if (auto it = f.find("config_hash"); it != f.end()) m.config_hash = it->second.text;
  for (const char* key : {"compiler", "flags"})
    if (auto it = f.find(key); it != f.end()) m.build += (m.build.empty() ? "" : " ") + it->second.text;
  return m;
}

}  // namespace erl2d::report
