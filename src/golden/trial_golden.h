#pragma once
// Trial goldens: what `erl2d run` wrote for one or more trials (generations.csv, episodes.csv and
// the manifest's seed and config hash), as one golden file with sections [trials],
// [generations] and [episodes], each row led by its trial index.
#include <string>

#include "golden/table.h"

namespace erl2d::golden {

// The sections and columns of a trial golden (no rows).
GoldenFile trial_golden_shape();

// Reads RUN_DIR: a trial folder (it holds generations.csv) or a run folder (its trial_*
// subfolders, in name order). InputError "FILE:LINE: ..." for a missing file, a wrong header,
// a row of the wrong width or a bad number; `command` is recorded as the golden's command.
GoldenFile read_run(const std::string& run_dir, const std::string& command = "");

// True when RUN_DIR is a single trial folder (holds generations.csv).
bool is_trial_folder(const std::string& run_dir);

}  // namespace erl2d::golden
