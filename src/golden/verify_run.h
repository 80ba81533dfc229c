#pragma once
// `erl2d verify RUN_DIR --golden FILE`: a run's results against a trial golden, exactly.
#include <optional>
#include <string>
#include <vector>

#include "golden/divergence.h"

namespace erl2d::golden {

struct VerifyReport {
  int trials = 0;                        // trials compared
  std::vector<std::string> notes;        // config, seed or build differences (they explain divergences)
  std::optional<Divergence> divergence;  // the first one; none = identical
};

// Compares RUN_DIR (a trial folder: only its trial of the golden; a run folder: every trial of
// the golden) with GOLDEN. The first divergence is the earliest in the trial's life: trials in
// golden order, then generation by generation, within a generation the episodes (population
// order, then episode) before the generation's rows. InputError for a missing or malformed file
// and for a trial folder whose trial the golden does not hold.
VerifyReport verify_run(const std::string& run_dir, const std::string& golden_file);

// The report as printed: "identical: ..." or "DIVERGES: first divergence: ...", notes first.
std::string describe(const VerifyReport& r, const std::string& run_dir, const std::string& golden_file);

// Reads RUN_DIR and writes its trial golden to FILE, recording `command`.
void write_trial_golden(const std::string& run_dir, const std::string& golden_file, const std::string& command);

}  // namespace erl2d::golden
