#pragma once
// The run folder's plan, RUN_DIR/run.json: which config and which trials (with their seeds) a
// run is made of. `erl2d run` writes it before its trials start, so that `erl2d resume RUN_DIR`
// can continue every unfinished planned trial, those never started included (a scheduler may
// stop a job before it reaches them), and `erl2d report` can say how many are present.
//
//   {"format": "erl2d run plan", "version": 1, "erl2d_version": "...",
//    "config": "/abs/configs/course.toml", "config_hash": "16 hex digits",
//    "method": "erl", "generations": 20,
//    "trials": [{"trial": 0, "seed": "16 hex digits"}, ...]}
#include <cstdint>
#include <string>
#include <vector>


namespace erl2d::runfolder {

inline constexpr const char* kRunPlanFile = "run.json";

struct PlannedTrial {
  int trial = 0;           // index into the config's seed list
  std::uint64_t seed = 0;  // that seed, as `erl2d run` read it
};

struct RunPlan {
  std::string config;                // absolute path of the config file: resume starts unstarted trials from it
  std::uint64_t config_hash = 0;     // config_hash of the file with the overrides: a config edited since is refused
  std::vector<std::string> overrides;  // `erl2d run --set` overrides, in order ("SECTION.KEY=VALUE"; key omitted when none)
  std::string method;                // for people: the config's experiment.method
  int generations = 0;               // for people: the config's experiment.generations
  std::vector<PlannedTrial> trials;  // ascending trial index, each once
};

// RUN_DIR/run.json.
std::string run_plan_path(const std::string& run_dir);
bool has_run_plan(const std::string& run_dir);

// Reads and checks RUN_DIR/run.json (size-capped); InputError "FILE:LINE: ..." naming the key
// that is missing or wrong, a repeated trial, a newer format version, or malformed JSON.
RunPlan read_run_plan(const std::string& run_dir);
// The text of run.json (parse_run_plan(run_plan_text(p)) == p).
std::string run_plan_text(const RunPlan& plan);
RunPlan parse_run_plan(const std::string& text, const std::string& file);

// The plan of `erl2d run CONFIG --trials ...` for `trials` (seeds[t] each): config_file the
// file the config was loaded from (made absolute), the other fields the config's.
RunPlan make_run_plan(const std::string& config_file, std::uint64_t config_hash, const std::string& method,
                      int generations, const std::vector<int>& trials, const std::vector<std::uint64_t>& seeds,
                      const std::vector<std::string>& overrides = {});

// Records `plan` in RUN_DIR/run.json (created with the folder when absent): an existing plan
// of the same config gains the new trials (runs of other trials into one folder add up); one of
// another config is an InputError naming both, unless `replace` (run --force) replaces it.
// Holds an exclusive lock on the folder while it reads and writes, so concurrent runs into
// one folder (a job array) never lose each other's trials. Returns the plan written.
// `remedy` ends that message: what the caller's user can do, in the caller's spelling.
RunPlan record_run_plan(const std::string& run_dir, const RunPlan& plan, bool replace,
                        const std::string& remedy = "choose another --out, or pass --force to plan the run anew");

}  // namespace erl2d::runfolder
