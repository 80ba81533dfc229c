#pragma once
// A trial's manifest.json: what made the trial (build, config, seed) and how far it got. exp
// writes it after every generation; report, golden and cli read it.
#include <optional>
#include <string>
#include <string_view>

namespace erl2d::runfolder {

struct Manifest {
  // The build that ran the trial (core/build_info.h); optional when read: older manifests or
  // other tools may lack them.
  std::string erl2d_version;              // erl2d's version
  std::string git_commit;                 // the commit erl2d was built from, "-dirty" when its tree differed ("unknown" outside git)
  std::optional<std::string> compiler;    // "GNU 12.2.0"
  std::string build_type;                 // "Release"
  std::optional<std::string> flags;       // the compiler flags results depend on
  std::string box2d, eigen, sleef;        // library versions
  std::string isa;                        // nn's vector path ("sse2", "avx2", ...): speed only, in no hash or golden
  // The trial.
  std::string method;           // "erl", "rl-only" or another method name ([A-Za-z0-9_.-]+)
  int trial = 0;                // trial index within the method (>= 0)
  std::string seed;             // the trial's seed, 16 hex digits as written
  std::string config_hash;      // hash of the resolved config, 16 hex digits ("" when the manifest has none)
  std::string terrain;          // the ground, in words (sim::describe_terrain: "flat", "rough amplitude 0.05 m ...");
                                // optional when read ("" in manifests written before terrains)
  int planned_generations = 0;  // generations the run was asked for (key "generations", >= 0)
  int population = 0;           // individuals per generation (>= 1)
  int generations_done = 0;     // generations finished so far
  bool complete = false;        // the run wrote its last generation and closed the trial
  std::string build;            // read only: "COMPILER FLAGS" ("" when absent): trials of one build compare
};

// The file's text (one key per line, then a line break). Every field is written.
std::string manifest_json(const Manifest& m);

// Reads and checks `path` (size-capped, core/json.h); InputError "FILE:LINE: ..." naming the
// missing or wrong key, or what is malformed. Required: method, trial, seed, generations,
// population, complete; the others are read when present, unknown keys are ignored.
Manifest read_manifest(const std::string& path);
// The same checks on a manifest's text (`path` names it in messages).
Manifest parse_manifest(std::string_view text, const std::string& path);

}  // namespace erl2d::runfolder
