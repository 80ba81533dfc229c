#pragma once
// The few fields of a trial's manifest.json that a report needs.
#include <optional>
#include <string>

namespace erl2d::report {

struct Manifest {
  std::string method;           // "erl", "rl-only" or another method name ([A-Za-z0-9_.-]+)
  int trial = 0;                // trial index within the method (>= 0)
  std::string seed;             // the trial's seed, 16 lower- or upper-case hex digits as written
  int planned_generations = 0;  // generations the run was asked for ("generations", >= 0)
  int population = 0;           // individuals per generation (>= 1)
  bool complete = false;        // the run wrote its last generation and closed the trial
  std::string config_hash;      // hash of the resolved config ("" when the manifest has none)
  std::string build;            // compiler and flags ("" when absent): trials of one build compare
  std::optional<std::string> compiler, flags;  // as written, when the manifest has them
};

// Reads and checks `path` (size-capped, core/json.h); InputError "FILE:LINE: ..." naming the
// missing or wrong key, or what is malformed. Keys not listed above (build info, ...) are accepted and ignored.
Manifest read_manifest(const std::string& path);

}  // namespace erl2d::report
