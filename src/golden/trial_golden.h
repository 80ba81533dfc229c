#pragma once
// Trial goldens: what `erl2d run` wrote for one or more trials (generations.csv, episodes.csv and
// the manifest's seed and config hash), as one golden file with sections [trials],
// [generations] and [episodes], each row led by its trial index.
#include <string>

#include "golden/table.h"
#include "runfolder/csv_table.h"
#include "runfolder/generation_row.h"

namespace erl2d::golden {

// The sections and columns of a trial golden (no rows).
GoldenFile trial_golden_shape();

// Reads RUN_DIR: a trial folder (runfolder::is_trial_folder) or a run folder (its trial_KK
// subfolders, in trial order). InputError "FILE:LINE: ..." for a missing file, a wrong header,
// a row of the wrong width or a bad number; `command` is recorded as the golden's command.
GoldenFile read_run(const std::string& run_dir, const std::string& command = "");

// A trial's generations.csv read through the run-folder schema (size-capped; InputError
// FILE:LINE on a bad header or row), and its rows appended to a [generations] section of
// trial_golden_shape() with `trial` in the first column and each row's file line.
runfolder::ParsedTable<runfolder::GenerationRow> read_generations_table(const std::string& file);
void add_generation_rows(Section& generations, int trial, const runfolder::ParsedTable<runfolder::GenerationRow>& t);

}  // namespace erl2d::golden
