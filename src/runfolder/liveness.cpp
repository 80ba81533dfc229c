#include "runfolder/liveness.h"

#include <fmt/format.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/file_io.h"
#include "core/json.h"

namespace erl2d::runfolder {
namespace {

// A record is a few hundred bytes (an error message at most a few kB).
constexpr std::size_t kMaxLivenessBytes = 64 << 10;

const Json& field(const JsonDocument& d, const char* key) {
  const auto it = d.value.find(key);
  if (it == d.value.end()) throw InputError(located(d.file, 0, fmt::format("missing key \"{}\"", key)));
  return *it;
}

std::string string_field(const JsonDocument& d, const char* key) {
  const Json& v = field(d, key);
  if (!v.is_string()) throw InputError(d.at(std::string("/") + key, fmt::format("key \"{}\" must be a string", key)));
  return v.get<std::string>();
}

std::int64_t integer_field(const JsonDocument& d, const char* key, std::int64_t min) {
  const Json& v = field(d, key);
  const bool integer = v.is_number_integer() && (!v.is_number_unsigned() || v.get<std::uint64_t>() <= INT64_MAX);
  if (!integer || v.get<std::int64_t>() < min)
    throw InputError(d.at(std::string("/") + key,
                          fmt::format("key \"{}\" must be an integer >= {}, not {}", key, min, v.dump())));
  return v.get<std::int64_t>();
}

}  // namespace

std::string this_host() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "unknown";
  return name;
}

bool heartbeat_stale(const Liveness& l, std::int64_t now_unix_ms) {
  return static_cast<double>(now_unix_ms - l.heartbeat_unix_ms) > kStaleIntervals * l.interval_s * 1000.0;
}

std::string liveness_json(const Liveness& l) {
  const Json j = {{"format", "erl2d liveness"}, {"version", 1},
                  {"host", l.host}, {"pid", l.pid},
                  {"started_utc", l.started_utc}, {"heartbeat_utc", l.heartbeat_utc},
                  {"heartbeat_unix_ms", l.heartbeat_unix_ms}, {"interval_s", l.interval_s},
                  {"failed", l.failed}};
  return json_text(j, {.expanded_levels = 1}) + "\n";
}

Liveness parse_liveness(std::string_view text, const std::string& path) {
  const JsonDocument d = parse_json(text, path);
  if (!d.value.is_object())
    throw InputError(d.at("", fmt::format("a liveness record is one JSON object, not {}", d.value.type_name())));
  if (string_field(d, "format") != "erl2d liveness")
    throw InputError(d.at("/format", "key \"format\" must be \"erl2d liveness\""));
  if (integer_field(d, "version", 1) > 1)
    throw InputError(d.at("/version", "a newer liveness record than this erl2d reads (version 1)"));
  Liveness l;
  l.host = string_field(d, "host");
  l.pid = integer_field(d, "pid", 1);
  l.started_utc = string_field(d, "started_utc");
  l.heartbeat_utc = string_field(d, "heartbeat_utc");
  l.heartbeat_unix_ms = integer_field(d, "heartbeat_unix_ms", 0);
  const Json& interval = field(d, "interval_s");
  if (!interval.is_number() || !(interval.get<double>() > 0) || !std::isfinite(interval.get<double>()))
    throw InputError(d.at("/interval_s", fmt::format("key \"interval_s\" must be a number of seconds > 0, not {}",
                                                     interval.dump())));
  l.interval_s = interval.get<double>();
  l.failed = string_field(d, "failed");
  return l;
}

std::optional<Liveness> read_liveness(const std::string& trial_dir) {
  const std::string path = (std::filesystem::path(trial_dir) / kLivenessFile).string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  return parse_liveness(read_file(path, kMaxLivenessBytes, "liveness record"), path);
}

}  // namespace erl2d::runfolder
