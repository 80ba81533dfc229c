#include "runfolder/manifest.h"

#include <fmt/format.h>

#include <climits>
#include <optional>

#include "core/error.h"
#include "core/file_io.h"
#include "core/json.h"
#include "runfolder/csv_cell.h"

namespace erl2d::runfolder {
namespace {

// A manifest is a few hundred bytes; anything near this is not a manifest.
constexpr std::size_t kMaxManifestBytes = 1 << 20;

const Json& field(const JsonDocument& d, const char* key, bool (Json::*is_kind)() const noexcept,
                  const char* kind_name) {
  const auto it = d.value.find(key);
  if (it == d.value.end()) throw InputError(located(d.file, 0, fmt::format("missing key \"{}\"", key)));
  if (!((*it).*is_kind)())
    throw InputError(d.at(std::string("/") + key, fmt::format("key \"{}\" must be {}", key, kind_name)));
  return *it;
}

int int_field(const JsonDocument& d, const char* key, int min) {
  const Json& v = field(d, key, &Json::is_number, "an integer");
  long long n = 0;
  bool in_range = false;  // an integer that fits an int
  if (v.is_number_unsigned()) {
    in_range = v.get<std::uint64_t>() <= INT_MAX;
    if (in_range) n = static_cast<long long>(v.get<std::uint64_t>());
  } else if (v.is_number_integer()) {
    n = v.get<std::int64_t>();
    in_range = n <= INT_MAX;
  }
  if (!in_range || n < min)
    throw InputError(d.at(std::string("/") + key,
                          fmt::format("key \"{}\" must be an integer >= {}, not {}", key, min, v.dump())));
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

std::string manifest_json(const Manifest& m) {
  const Json j = {{"erl2d_version", m.erl2d_version}, {"git_commit", m.git_commit},
                  {"compiler", m.compiler.value_or("")}, {"build_type", m.build_type}, {"flags", m.flags.value_or("")},
                  {"box2d", m.box2d}, {"eigen", m.eigen}, {"sleef", m.sleef}, {"isa", m.isa},
                  {"method", m.method}, {"trial", m.trial}, {"seed", m.seed}, {"config_hash", m.config_hash},
                  {"terrain", m.terrain}, {"generations", m.planned_generations}, {"population", m.population},
                  {"generations_done", m.generations_done}, {"complete", m.complete}};
  return json_text(j, {.expanded_levels = 1}) + "\n";
}

Manifest read_manifest(const std::string& path) {
  return parse_manifest(read_file(path, kMaxManifestBytes, "manifest"), path);
}

Manifest parse_manifest(std::string_view json, const std::string& path) {
  const JsonDocument d = parse_json(json, path);
  if (!d.value.is_object())
    throw InputError(d.at("", fmt::format("a manifest is one JSON object, not {}", d.value.type_name())));
  Manifest m;
  m.method = field(d, "method", &Json::is_string, "a string").get<std::string>();
  if (!valid_method(m.method))
    throw InputError(d.at("/method", fmt::format("method \"{}\" is not a method name (letters, digits, '-', '_', '.')",
                                                 m.method)));
  m.trial = int_field(d, "trial", 0);
  m.seed = field(d, "seed", &Json::is_string, "a string of 16 hex digits").get<std::string>();
  if (!is_hex16(m.seed)) throw InputError(d.at("/seed", fmt::format("seed \"{}\" is not 16 hex digits", m.seed)));
  m.planned_generations = int_field(d, "generations", 0);
  m.population = int_field(d, "population", 1);
  m.complete = field(d, "complete", &Json::is_boolean, "true or false").get<bool>();
  // Optional keys: their text (a string's value, anything else as JSON).
  auto text = [&](const char* key) -> std::optional<std::string> {
    const auto it = d.value.find(key);
    if (it == d.value.end()) return std::nullopt;
    return it->is_string() ? it->get<std::string>() : it->dump();
  };
  m.config_hash = text("config_hash").value_or("");
  m.compiler = text("compiler");
  m.flags = text("flags");
  m.erl2d_version = text("erl2d_version").value_or("");
  m.git_commit = text("git_commit").value_or("");
  m.build_type = text("build_type").value_or("");
  m.box2d = text("box2d").value_or("");
  m.eigen = text("eigen").value_or("");
  m.sleef = text("sleef").value_or("");
  m.isa = text("isa").value_or("");
  m.terrain = text("terrain").value_or("");
  if (d.value.contains("generations_done")) m.generations_done = int_field(d, "generations_done", 0);
  for (const auto& part : {m.compiler, m.flags})
    if (part) m.build += (m.build.empty() ? "" : " ") + *part;
  return m;
}

}  // namespace erl2d::runfolder
